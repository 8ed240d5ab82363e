// Physical-validity checks of a BladeDescription built in code (files get located messages instead).
#include "rotorsim/blade/blade_description.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::blade {

const char* to_string(Dof dof) {
  switch (dof) {
    case Dof::Flap: return "flap";
    case Dof::Lag: return "lag";
    case Dof::Torsion: return "torsion";
  }
  return "?";
}

namespace {

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("blade description: " + what); }

void check_column(const std::vector<double>& column, std::size_t rows, const char* name, bool positive) {
  if (column.size() != rows)
    bad(std::string(name) + " has " + std::to_string(column.size()) + " rows, expected " + std::to_string(rows));
  for (std::size_t i = 0; i < rows; ++i) {
    if (!std::isfinite(column[i])) bad(std::string(name) + "[" + std::to_string(i) + "] is not finite");
    if (positive && !(column[i] > 0.0))
      bad(std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(column[i]) + ", expected > 0");
  }
}

}  // namespace

void validate(const BladeDescription& b) {
  if (!(b.radius_m > 0.0) || !std::isfinite(b.radius_m)) bad("radius_m must be positive and finite");
  if (!(b.root_offset_m >= 0.0) || !(b.root_offset_m < b.radius_m)) bad("root_offset_m must be in [0, radius_m)");
  if (!(b.omega_rad_s > 0.0) || !std::isfinite(b.omega_rad_s)) bad("omega_rad_s must be positive and finite");
  for (const BendingRoot* r : {&b.root.flap, &b.root.lag})
    if (!r->clamped && !(r->spring_N_m_per_rad >= 0.0 && std::isfinite(r->spring_N_m_per_rad)))
      bad("hinge spring stiffness must be finite and >= 0");
  if (!(b.root.torsion_spring_N_m_per_rad >= 0.0)) bad("torsion_spring_N_m_per_rad must be >= 0 (or +inf)");
  const BladeStations& s = b.stations;
  const std::size_t n = s.r_m.size();
  if (n < 2) bad("at least 2 radial stations are needed");
  check_column(s.r_m, n, "r_m", false);
  for (std::size_t i = 1; i < n; ++i)
    if (!(s.r_m[i] > s.r_m[i - 1])) bad("r_m is not strictly increasing at row " + std::to_string(i));
  const double tol = 1e-9 * b.radius_m;
  if (std::abs(s.r_m.front() - b.root_offset_m) > tol) bad("r_m must start at root_offset_m");
  if (std::abs(s.r_m.back() - b.radius_m) > tol) bad("r_m must end at radius_m");
  check_column(s.mass_kg_per_m, n, "mass_kg_per_m", true);
  check_column(s.flap_EI_N_m2, n, "flap_EI_N_m2", true);
  check_column(s.lag_EI_N_m2, n, "lag_EI_N_m2", true);
  check_column(s.torsion_GJ_N_m2, n, "torsion_GJ_N_m2", true);
  check_column(s.polar_inertia_kg_m, n, "polar_inertia_kg_m", true);
  check_column(s.thickness_inertia_kg_m, n, "thickness_inertia_kg_m", false);
  for (std::size_t i = 0; i < n; ++i)
    if (!(s.thickness_inertia_kg_m[i] >= 0.0 && s.thickness_inertia_kg_m[i] <= 0.5 * s.polar_inertia_kg_m[i]))
      bad("thickness_inertia_kg_m[" + std::to_string(i) + "] must be in [0, polar_inertia_kg_m / 2]");
  check_column(s.cg_offset_m, n, "cg_offset_m", false);
  check_column(s.pretwist_rad, n, "pretwist_rad", false);
}

}  // namespace rotorsim::blade
