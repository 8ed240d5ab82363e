// Paper §3.1 rotor-plane case: geometry, free stream and eqs 51-53 (see rotor_plane_case.hpp).
#include "rotorsim/panel/rotor_plane_case.hpp"

#include <cmath>
#include <stdexcept>

namespace rotorsim::panel {

namespace {
Eigen::Vector3d paper_from_body(const Eigen::Vector3d& b) { return {-b.x(), b.y(), -b.z()}; }
}  // namespace

double disc_tilt_on_body_rad(const RotorPlaneCase& c) { return c.tip_path_plane_incidence_rad - c.fuselage_incidence_rad; }

RotorDiscGrid case_disc_grid(const RotorPlaneCase& c) {
  RotorDiscGrid g;
  g.rotor_radius_m = c.rotor_radius_m;
  const double dr = (c.rotor_radius_m - c.root_m) / c.n_radial;
  for (int i = 0; i < c.n_radial; ++i) g.radial_stations_m.push_back(c.root_m + (i + 0.5) * dr);
  g.n_azimuth = c.n_azimuth;
  g.hub_position_m = paper_from_body(c.hub_paper_m);  // the same flip both ways
  // A nose-down disc (negative tilt) is a shaft tilted forward.
  g.shaft_tilt_forward_rad = -disc_tilt_on_body_rad(c);
  g.n_skew = 2;
  return g;
}

Eigen::Vector3d case_v_air_body(const RotorPlaneCase& c) {
  const double a = c.fuselage_incidence_rad;
  return paper_from_body(c.free_stream_m_s * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a)));
}

NormalisedPerturbation normalise(const RotorPlaneCase& c, const Eigen::Vector3d& p_body, const Eigen::Vector3d& v_body) {
  const Eigen::Vector3d P = paper_from_body(p_body), v = paper_from_body(v_body);
  const double a = disc_tilt_on_body_rad(c), V = c.free_stream_m_s;
  return {P.x(), P.y(), P.z(),
          (v.x() * std::cos(a) - v.z() * std::sin(a)) / V,   // (51)
          v.y() / V,                                          // (52)
          (v.z() * std::cos(a) + v.x() * std::sin(a)) / V};   // (53)
}

std::vector<Eigen::Vector3d> case_line_points(const RotorPlaneCase& c, char along, double at_m, int n) {
  if (n < 2) throw std::invalid_argument("case_line_points: n >= 2");
  const double a = disc_tilt_on_body_rad(c), R = c.rotor_radius_m;
  // Disc axes in the paper frame: t aft-in-plane (rises aft for a nose-down disc), Y starboard.
  const Eigen::Vector3d t(std::cos(a), 0.0, -std::sin(a));
  std::vector<Eigen::Vector3d> pts;
  if (along == 'x') {
    const double h = std::sqrt(std::max(0.0, R * R - at_m * at_m));
    for (int k = 0; k < n; ++k) {
      const double s = -h + 2.0 * h * k / (n - 1);
      pts.push_back(paper_from_body(c.hub_paper_m + s * t + Eigen::Vector3d(0, at_m, 0)));
    }
  } else {
    const double s = (at_m - c.hub_paper_m.x()) / t.x();
    const double h = std::sqrt(std::max(0.0, R * R - s * s));
    for (int k = 0; k < n; ++k) {
      const double y = -h + 2.0 * h * k / (n - 1);
      pts.push_back(paper_from_body(c.hub_paper_m + s * t + Eigen::Vector3d(0, y, 0)));
    }
  }
  return pts;
}

}  // namespace rotorsim::panel
