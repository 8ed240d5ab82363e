// Rigid-body fuselage, paper eqs 39-47 (rigid_body.hpp for the D form of eqs 29-38).
#include "rotorsim/aircraft/rigid_body.hpp"

#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <string>

namespace rotorsim::aircraft {
namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InputError("rigid body: " + what + " (got " + std::to_string(value) + ")");
}

}  // namespace

RigidBodyModel make_rigid_body_model(const MassProperties& m, double gravity_m_s2) {
  require(std::isfinite(m.mass_kg) && m.mass_kg > 0.0, "mass_kg must be finite and > 0", m.mass_kg);
  require(std::isfinite(gravity_m_s2) && gravity_m_s2 > 0.0 && gravity_m_s2 < 30.0, "gravity_m_s2 must be in (0, 30)",
          gravity_m_s2);
  require(std::isfinite(m.Ixx_kg_m2) && m.Ixx_kg_m2 > 0.0, "Ixx_kg_m2 must be finite and > 0", m.Ixx_kg_m2);
  require(std::isfinite(m.Iyy_kg_m2) && m.Iyy_kg_m2 > 0.0, "Iyy_kg_m2 must be finite and > 0", m.Iyy_kg_m2);
  require(std::isfinite(m.Izz_kg_m2) && m.Izz_kg_m2 > 0.0, "Izz_kg_m2 must be finite and > 0", m.Izz_kg_m2);
  require(std::isfinite(m.Ixz_kg_m2), "Ixz_kg_m2 must be finite", m.Ixz_kg_m2);
  const double Ixx = m.Ixx_kg_m2, Iyy = m.Iyy_kg_m2, Izz = m.Izz_kg_m2, Ixz = m.Ixz_kg_m2;
  const double D = Ixx * Izz - Ixz * Ixz;
  require(D > 0.0, "Ixx Izz - Ixz^2 must be > 0 (a positive-definite inertia)", D);
  // The x-z block's principal moments and Iyy must satisfy the triangle inequality of a real mass distribution.
  const double mean = 0.5 * (Ixx + Izz), half = std::hypot(0.5 * (Ixx - Izz), Ixz);
  const double I1 = mean + half, I3 = mean - half;
  require(I1 <= Iyy + I3 + 1e-9 * I1 && Iyy <= I1 + I3 + 1e-9 * I1,
          "the inertias must satisfy the triangle inequality of a real body (principal moments, kg m^2)", Iyy);
  RigidBodyModel b;
  b.mass = m;
  b.gravity_m_s2 = gravity_m_s2;
  // Eqs 35-38 and 31-34, multiplied out over D (rigid_body.hpp).
  b.f1 = Ixz * (Ixx - Iyy + Izz) / D;
  b.f2 = (Izz * (Iyy - Izz) - Ixz * Ixz) / D;
  b.f3 = Ixz / D;
  b.f4 = Izz / D;
  b.k1 = (Ixx * (Ixx - Iyy) + Ixz * Ixz) / D;
  b.k2 = Ixz * (Iyy - Izz - Ixx) / D;
  b.k3 = Ixx / D;
  b.k4 = Ixz / D;
  return b;
}

Eigen::Matrix3d body_from_earth(const Eigen::Vector3d& e) {
  const double cf = std::cos(e.x()), sf = std::sin(e.x()), ct = std::cos(e.y()), st = std::sin(e.y());
  const double cp = std::cos(e.z()), sp = std::sin(e.z());
  Eigen::Matrix3d R;
  R << ct * cp, ct * sp, -st,
       sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,
       cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  return R;
}

RigidBodyRates rigid_body_rates(const RigidBodyModel& b, const RigidBodyState& s, const BodyForces& loads) {
  const double u = s.uvw_m_s.x(), v = s.uvw_m_s.y(), w = s.uvw_m_s.z();
  const double p = s.pqr_rad_s.x(), q = s.pqr_rad_s.y(), r = s.pqr_rad_s.z();
  const double phi = s.euler_rad.x(), theta = s.euler_rad.y();
  const double sf = std::sin(phi), cf = std::cos(phi), st = std::sin(theta), ct = std::cos(theta);
  if (!(std::abs(ct) >= 1e-6))
    throw DivergenceError("rigid body: pitch attitude at +-90 deg (Theta = " + std::to_string(theta) +
                          " rad): the Euler kinematics of eqs 45-47 are singular");
  const double m = b.mass.mass_kg, g = b.gravity_m_s2;
  const double Ixx = b.mass.Ixx_kg_m2, Iyy = b.mass.Iyy_kg_m2, Izz = b.mass.Izz_kg_m2, Ixz = b.mass.Ixz_kg_m2;
  const double L = loads.moment_N_m.x(), M = loads.moment_N_m.y(), N = loads.moment_N_m.z();
  RigidBodyRates d;
  d.uvw_dot_m_s2 = {-(w * q - v * r) + loads.force_N.x() / m - g * st,        // eq 39
                    -(u * r - w * p) + loads.force_N.y() / m + g * ct * sf,   // eq 40
                    -(v * p - u * q) + loads.force_N.z() / m + g * ct * cf};  // eq 41
  d.pqr_dot_rad_s2 = {b.f1 * p * q + b.f2 * q * r + b.f3 * N + b.f4 * L,                              // eq 42
                      ((Izz - Ixx) * r * p + Ixz * (r * r - p * p) + M) / Iyy,                        // eq 43
                      b.k1 * p * q + b.k2 * q * r + b.k3 * N + b.k4 * L};                             // eq 44
  const double tt = st / ct;
  d.euler_dot_rad_s = {p + q * sf * tt + r * cf * tt,  // eq 45
                       q * cf - r * sf,                // eq 46
                       (q * sf + r * cf) / ct};        // eq 47
  d.position_dot_ned_m_s = body_from_earth(s.euler_rad).transpose() * s.uvw_m_s;
  return d;
}

namespace {
RigidBodyState add(const RigidBodyState& s, const RigidBodyRates& d, double h) {
  RigidBodyState o;
  o.uvw_m_s = s.uvw_m_s + h * d.uvw_dot_m_s2;
  o.pqr_rad_s = s.pqr_rad_s + h * d.pqr_dot_rad_s2;
  o.euler_rad = s.euler_rad + h * d.euler_dot_rad_s;
  o.position_ned_m = s.position_ned_m + h * d.position_dot_ned_m_s;
  return o;
}
}  // namespace

void rigid_body_rk4_step(const RigidBodyModel& b, const BodyForces& loads, double dt_s, RigidBodyState& s) {
  const RigidBodyRates k1 = rigid_body_rates(b, s, loads);
  const RigidBodyRates k2 = rigid_body_rates(b, add(s, k1, 0.5 * dt_s), loads);
  const RigidBodyRates k3 = rigid_body_rates(b, add(s, k2, 0.5 * dt_s), loads);
  const RigidBodyRates k4 = rigid_body_rates(b, add(s, k3, dt_s), loads);
  const double h6 = dt_s / 6.0;
  s.uvw_m_s += h6 * (k1.uvw_dot_m_s2 + 2.0 * (k2.uvw_dot_m_s2 + k3.uvw_dot_m_s2) + k4.uvw_dot_m_s2);
  s.pqr_rad_s += h6 * (k1.pqr_dot_rad_s2 + 2.0 * (k2.pqr_dot_rad_s2 + k3.pqr_dot_rad_s2) + k4.pqr_dot_rad_s2);
  s.euler_rad += h6 * (k1.euler_dot_rad_s + 2.0 * (k2.euler_dot_rad_s + k3.euler_dot_rad_s) + k4.euler_dot_rad_s);
  s.position_ned_m += h6 * (k1.position_dot_ned_m_s + 2.0 * (k2.position_dot_ned_m_s + k3.position_dot_ned_m_s) +
                            k4.position_dot_ned_m_s);
  if (!(s.uvw_m_s.allFinite() && s.pqr_rad_s.allFinite() && s.euler_rad.allFinite() && s.position_ned_m.allFinite()))
    throw DivergenceError("rigid body: non-finite state after an RK4 step");
}

}  // namespace rotorsim::aircraft
