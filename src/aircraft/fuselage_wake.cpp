// The main-rotor wake on the fuselage (fuselage_wake.hpp for the model and its estimates).
#include "rotorsim/aircraft/fuselage_wake.hpp"

#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <string>

namespace rotorsim::aircraft {
namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InputError("fuselage wake: " + what + " (got " + std::to_string(value) + ")");
}

}  // namespace

double vortex_cylinder_axial_factor(double z, double R) {
  return z > 0.0 ? 1.0 + z / std::sqrt(z * z + R * R) : 1.0;
}

FuselageWakeModel make_fuselage_wake(const FuselageWakeOptions& o, const panel::RotorDiscGrid& disc) {
  FuselageWakeModel m;
  m.options = o;
  if (!o.enabled) return m;
  require(!o.points.empty(), "enabled needs at least one point", 0.0);
  require(std::isfinite(o.edge_half_width_m) && o.edge_half_width_m > 0.0 && o.edge_half_width_m <= 2.0,
          "edge_half_width_m must be in (0, 2] m", o.edge_half_width_m);
  double total = 0.0;
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const FuselageWakePoint& p = o.points[i];
    require(p.position_body_m.allFinite(), "point " + std::to_string(i) + ": position_m must be finite",
            p.position_body_m.norm());
    require(std::isfinite(p.weight) && p.weight > 0.0, "point " + std::to_string(i) + ": weight must be > 0",
            p.weight);
    total += p.weight;
  }
  const Eigen::Vector3d down = panel::shaft_down_body(disc);
  m.shaft_down_body = down;
  for (const FuselageWakePoint& p : o.points) {
    m.weight.push_back(p.weight / total);
    m.wake_factor.push_back(
        vortex_cylinder_axial_factor((p.position_body_m - disc.hub_position_m).dot(down), disc.rotor_radius_m));
    m.hub_point.push_back(panel::hub_axes_point(disc, p.position_body_m));
  }
  return m;
}

FuselageWakeAir fuselage_wake_air(const FuselageWakeModel& m, const RotorWakeAtTail& wake) {
  FuselageWakeAir out;
  if (!m.options.enabled || !wake.disc) return out;
  const double tan_chi = panel::wake_skew_tan(wake.skew_rad);
  double mean_factor = 0.0;  // sum of weight * fraction * k
  for (std::size_t i = 0; i < m.weight.size(); ++i) {
    // The points and the disc are the model's (set up on the aircraft's main disc); only the skew changes.
    const double inset = panel::wake_edge_inset_m(m.hub_point[i], wake.disc->rotor_radius_m, tan_chi);
    const double fraction = wake_edge_fraction(inset, m.options.edge_half_width_m);
    out.covered_fraction += m.weight[i] * fraction;
    mean_factor += m.weight[i] * fraction * m.wake_factor[i];
  }
  out.velocity_body_m_s = (mean_factor * wake.mean_induced_m_s) * m.shaft_down_body;
  return out;
}

}  // namespace rotorsim::aircraft
