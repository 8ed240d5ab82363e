// Empennage lifting surfaces (empennage.hpp for the model and the coefficients).
#include "rotorsim/aircraft/empennage.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotorsim::aircraft {
namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InputError("lifting surface: " + what + " (got " + std::to_string(value) + ")");
}

}  // namespace

LiftingSurfaceModel make_lifting_surface(const LiftingSurfaceOptions& o) {
  require(std::isfinite(o.area_m2) && o.area_m2 > 0.0 && o.area_m2 < 50.0, "area_m2 must be in (0, 50)", o.area_m2);
  require(std::isfinite(o.lift_slope_per_rad) && o.lift_slope_per_rad > 0.0 && o.lift_slope_per_rad < 7.0,
          "lift_slope_per_rad must be in (0, 7)", o.lift_slope_per_rad);
  require(std::isfinite(o.incidence_rad) && std::abs(o.incidence_rad) < 0.5, "incidence_rad must be |.| < 0.5",
          o.incidence_rad);
  require(o.position_body_m.allFinite(), "position_body_m must be finite", o.position_body_m.norm());
  require(o.normal_body.allFinite() && o.normal_body.norm() > 1e-9, "normal_body must be a finite non-zero vector",
          o.normal_body.norm());
  require(std::isfinite(o.stall_angle_rad) && o.stall_angle_rad > 0.05 && o.stall_angle_rad < 0.7,
          "stall_angle_rad must be in (0.05, 0.7)", o.stall_angle_rad);
  require(std::isfinite(o.cd0) && o.cd0 >= 0.0 && o.cd0 < 0.2, "cd0 must be in [0, 0.2)", o.cd0);
  require(std::isfinite(o.cd_90) && o.cd_90 >= 0.0 && o.cd_90 < 3.0, "cd_90 must be in [0, 3)", o.cd_90);
  require(std::isfinite(o.wake_factor) && o.wake_factor >= 0.0 && o.wake_factor <= 2.5, "wake_factor must be in [0, 2.5]",
          o.wake_factor);
  require(std::isfinite(o.wake_edge_half_width_m) && o.wake_edge_half_width_m > 0.0 && o.wake_edge_half_width_m < 5.0,
          "wake_edge_half_width_m must be in (0, 5)", o.wake_edge_half_width_m);
  LiftingSurfaceModel m;
  m.options = o;
  m.options.normal_body.normalize();
  const Eigen::Vector3d n = m.options.normal_body;
  m.x_body = Eigen::Vector3d::UnitX() - n.x() * n;  // the body x axis made orthogonal to the normal
  require(m.x_body.norm() > 1e-6, "normal_body must not be along the body x axis", n.x());
  m.x_body.normalize();
  return m;
}

double wake_edge_fraction(double inset_m, double h) {
  const double s = std::clamp((inset_m + h) / (2.0 * h), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

SurfaceLoads lifting_surface_loads(const LiftingSurfaceModel& m, const RigidBodyState& body,
                                   const Eigen::Vector3d& wind_body_m_s, const RotorWakeAtTail& wake,
                                   double density_kg_m3) {
  const LiftingSurfaceOptions& o = m.options;
  SurfaceLoads out;
  Eigen::Vector3d air = wind_body_m_s;  // air velocity at the surface, body axes
  if (wake.disc) {
    out.wake_fraction = wake_edge_fraction(panel::wake_edge_inset_m(*wake.disc, wake.skew_rad, o.position_body_m),
                                           o.wake_edge_half_width_m);
    out.in_wake = out.wake_fraction > 0.0;
    if (out.in_wake) air += (out.wake_fraction * o.wake_factor * wake.mean_induced_m_s) * panel::shaft_down_body(*wake.disc);
  }
  const Eigen::Vector3d u = body.uvw_m_s + body.pqr_rad_s.cross(o.position_body_m) - air;
  const Eigen::Vector3d& n = o.normal_body;
  const double ux = u.dot(m.x_body), un = u.dot(n), speed2 = ux * ux + un * un;
  if (speed2 <= 0.0) return out;
  const double alpha = std::atan2(un, ux), ae = std::remainder(alpha + o.incidence_rad, 2.0 * M_PI);
  const double a = o.lift_slope_per_rad, as = o.stall_angle_rad;
  const double cl = std::abs(ae) <= as ? a * ae : a * as * std::sin(2.0 * ae) / std::sin(2.0 * as);
  const double s = std::sin(ae), cd = o.cd0 + o.cd_90 * s * s;
  const double speed = std::sqrt(speed2);
  const Eigen::Vector3d e_u = (ux * m.x_body + un * n) / speed;
  const Eigen::Vector3d e_L = (un * m.x_body - ux * n) / speed;  // sin(alpha) x - cos(alpha) n
  out.alpha_effective_rad = ae;
  out.dynamic_pressure_Pa = 0.5 * density_kg_m3 * speed2;
  const double qS = out.dynamic_pressure_Pa * o.area_m2;
  out.on_body.force_N = qS * (cl * e_L - cd * e_u);
  out.on_body.moment_N_m = o.position_body_m.cross(out.on_body.force_N);
  return out;
}

}  // namespace rotorsim::aircraft
