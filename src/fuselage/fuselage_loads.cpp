// Fuselage aerodynamic loads (fuselage_loads.hpp for the model, its sources and its estimates).
#include "rotorsim/fuselage/fuselage_loads.hpp"

#include "rotorsim/core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rotorsim::fuselage {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InputError("fuselage loads: " + what + " (got " + std::to_string(value) + ")");
}

double poly(const std::vector<double>& c, double a) {  // c0 + c1 a + c2 a^2 + ... (Horner)
  double v = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * a + *it;
  return v;
}

AngleTable table_deg(std::vector<double> deg, std::vector<double> value) {
  for (double& d : deg) d *= kDeg;
  return {std::move(deg), std::move(value)};
}

// The side force opposes the sideslip motion; the body's Munk moment turns the nose away from the flow.
double cross_flow(double b) { return -std::sin(b) * std::abs(std::sin(b)); }
double munk(double b) { return -std::sin(2.0 * b); }

// Continuity scale at +-a0 (index 0: negative side, 1: positive): k = P(a) / (q_ref C(a)).
template <class Shape>
std::array<double, 2> scales(const std::vector<double>& p, const Shape& shape, double a0, double q_ref, const char* name) {
  std::array<double, 2> k{};
  for (int side = 0; side < 2; ++side) {
    const double a = side ? a0 : -a0, c = shape(a);
    require(std::abs(c) > 1e-9, std::string(name) + ": the large-angle shape vanishes at the blend angle", c);
    k[static_cast<std::size_t>(side)] = poly(p, a) / (q_ref * c);
    require(k[static_cast<std::size_t>(side)] >= 0.0,
            std::string(name) + ": the large-angle shape contradicts the polynomial's sign at the blend angle (scale)",
            k[static_cast<std::size_t>(side)]);
  }
  return k;
}

double blended(const std::vector<double>& p, const AngleTable* table, double (*shape)(double),
               const std::array<double, 2>& k, double a, double q, double q_ref, double a0, double a1) {
  const double x = std::clamp((std::abs(a) - a0) / (a1 - a0), 0.0, 1.0), s = x * x * (3.0 - 2.0 * x);
  const double small = s < 1.0 ? (q / q_ref) * poly(p, a) : 0.0;
  const double large = s > 0.0 ? q * k[a > 0.0 ? 1 : 0] * (table ? (*table)(a) : shape(a)) : 0.0;
  return (1.0 - s) * small + s * large;
}

}  // namespace

double AngleTable::operator()(double a) const {
  if (a <= angle_rad.front()) return value.front();
  if (a >= angle_rad.back()) return value.back();
  const auto it = std::upper_bound(angle_rad.begin(), angle_rad.end(), a);
  const std::size_t i = static_cast<std::size_t>(it - angle_rad.begin()) - 1;
  return value[i] + (value[i + 1] - value[i]) * (a - angle_rad[i]) / (angle_rad[i + 1] - angle_rad[i]);
}

FuselageLoadsModel make_fuselage_loads_model(const FuselageLoadsOptions& o) {
  const FuselagePolynomials& p = o.polynomials;
  require(std::isfinite(p.reference_speed_m_s) && p.reference_speed_m_s > 1.0, "reference_speed_m_s must be > 1 m/s",
          p.reference_speed_m_s);
  require(std::isfinite(o.density_reference_kg_m3) && o.density_reference_kg_m3 > 0.0,
          "density_reference_kg_m3 must be > 0", o.density_reference_kg_m3);
  require(std::isfinite(o.blend_start_rad) && o.blend_start_rad > 0.05 && o.blend_start_rad < o.blend_end_rad &&
              o.blend_end_rad < 1.2,
          "blend angles must satisfy 0.05 < start < end < 1.2 rad", o.blend_start_rad);
  for (const auto* c : {&p.X_N_vs_alpha, &p.Y_N_vs_beta, &p.Z_N_vs_alpha, &p.M_N_m_vs_alpha, &p.N_N_m_vs_beta}) {
    require(!c->empty() && c->size() <= 6, "each polynomial needs 1..6 coefficients", static_cast<double>(c->size()));
    for (const double v : *c) require(std::isfinite(v), "polynomial coefficients must be finite", v);
  }
  FuselageLoadsModel m;
  m.options = o;
  m.q_ref_Pa = 0.5 * o.density_reference_kg_m3 * p.reference_speed_m_s * p.reference_speed_m_s;
  // Padfield Table 4B.4 shapes (shared/reference/bo105.yaml, generalised_large_angle_table_4B4) [E].
  m.cx = table_deg({-180, -160, -90, -30, 0, 20, 90, 160, 180}, {0.1, 0.08, 0.0, -0.07, -0.08, -0.07, 0.0, 0.08, 0.1});
  m.cz = table_deg({-180, -160, -120, -60, -20, 0, 20, 60, 120, 160, 180},
                   {0.0, 0.15, 1.3, 1.3, 0.15, 0.0, -0.15, -1.3, -1.3, -0.15, 0.0});
  m.cm = table_deg({-205, -160, -130, -60, -25, 25, 60, 130, 155, 200},
                   {0.02, -0.03, 0.1, 0.1, -0.04, 0.02, -0.1, -0.1, 0.02, -0.03});
  const double a0 = o.blend_start_rad;
  m.kx = scales(p.X_N_vs_alpha, m.cx, a0, m.q_ref_Pa, "X");
  m.kz = scales(p.Z_N_vs_alpha, m.cz, a0, m.q_ref_Pa, "Z");
  m.km = scales(p.M_N_m_vs_alpha, m.cm, a0, m.q_ref_Pa, "M");
  m.ky = scales(p.Y_N_vs_beta, cross_flow, a0, m.q_ref_Pa, "Y");
  m.kn = scales(p.N_N_m_vs_beta, munk, a0, m.q_ref_Pa, "N");
  return m;
}

FuselageLoads fuselage_loads(const FuselageLoadsModel& m, const Eigen::Vector3d& v, double density_kg_m3) {
  FuselageLoads out;
  const double V2 = v.squaredNorm(), xz2 = v.x() * v.x() + v.z() * v.z();
  if (!(V2 > 0.0)) return out;
  out.alpha_rad = xz2 > 0.0 ? std::atan2(v.z(), v.x()) : 0.0;
  out.beta_rad = std::asin(std::clamp(v.y() / std::sqrt(V2), -1.0, 1.0));
  out.dynamic_pressure_Pa = 0.5 * density_kg_m3 * V2;
  const double q_xz = 0.5 * density_kg_m3 * xz2, q_ref = m.q_ref_Pa;
  const double a0 = m.options.blend_start_rad, a1 = m.options.blend_end_rad;
  const FuselagePolynomials& p = m.options.polynomials;
  const double a = out.alpha_rad, b = out.beta_rad, q = out.dynamic_pressure_Pa;
  out.force_N = {blended(p.X_N_vs_alpha, &m.cx, nullptr, m.kx, a, q_xz, q_ref, a0, a1),
                 blended(p.Y_N_vs_beta, nullptr, cross_flow, m.ky, b, q, q_ref, a0, a1),
                 blended(p.Z_N_vs_alpha, &m.cz, nullptr, m.kz, a, q_xz, q_ref, a0, a1)};
  out.moment_N_m = {0.0, blended(p.M_N_m_vs_alpha, &m.cm, nullptr, m.km, a, q_xz, q_ref, a0, a1),
                    blended(p.N_N_m_vs_beta, nullptr, munk, m.kn, b, q, q_ref, a0, a1)};
  return out;
}

}  // namespace rotorsim::fuselage
