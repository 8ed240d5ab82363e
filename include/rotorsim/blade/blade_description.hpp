// What a blade is, for the modal analysis (paper §2.1): span, root offset e·R, root conditions and
// the radial tables of mass and stiffness (linear between rows). SI units, radians; a plain value type.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace rotorsim::blade {

enum class Dof { Flap, Lag, Torsion };
const char* to_string(Dof dof);

// Bending root at r = root_offset_m: a cantilever, or a hinge (zero displacement) with a rotational
// spring of stiffness spring_N_m_per_rad about the hinge axis (0 = free hinge).
struct BendingRoot {
  bool clamped = true;
  double spring_N_m_per_rad = 0.0;  // used only when !clamped

  static BendingRoot cantilever() { return {true, 0.0}; }
  static BendingRoot hinge(double spring_N_m_per_rad) { return {false, spring_N_m_per_rad}; }
};

struct BladeRoot {
  BendingRoot flap;
  BendingRoot lag;
  // Pitch-control stiffness in series with the blade at its root; +inf is a rigid control system.
  double torsion_spring_N_m_per_rad = std::numeric_limits<double>::infinity();
};

// Radial tables; r_m is measured from the rotor centre, r_m.front() == root_offset_m and
// r_m.back() == radius_m. Every column has one entry per row.
struct BladeStations {
  std::vector<double> r_m;
  std::vector<double> mass_kg_per_m;
  std::vector<double> flap_EI_N_m2;
  std::vector<double> lag_EI_N_m2;
  std::vector<double> torsion_GJ_N_m2;
  // Mass polar moment of inertia per length about the elastic axis: ∫(η² + ζ²) dm per metre, with η
  // chordwise and ζ normal to the chord (includes the c.g.-offset parallel-axis part).
  std::vector<double> polar_inertia_kg_m;
  // ∫ζ² dm per metre (mass spread across the section thickness). 0 = thin section: all mass in the
  // chord plane, so the propeller moment uses the whole polar inertia. At most half the polar inertia
  // (a section wider than thick), which keeps the propeller moment restoring.
  std::vector<double> thickness_inertia_kg_m;
  std::vector<double> cg_offset_m;  // section c.g. ahead of the elastic axis (kept for the rotor model)
  std::vector<double> pretwist_rad;  // built-in twist (kept for the rotor model; see modal_analysis.hpp)
};

struct BladeDescription {
  double radius_m = 0.0;
  double root_offset_m = 0.0;  // e·R: where the flexible blade starts
  double omega_rad_s = 0.0;    // nominal rotor speed
  BladeRoot root;
  BladeStations stations;

  double span_m() const { return radius_m - root_offset_m; }
};

// Throws std::invalid_argument naming the column and row when the description is not a physical
// blade (programmatic use; files are checked with located messages in config/blade_config.cpp).
void validate(const BladeDescription& blade);

}  // namespace rotorsim::blade
