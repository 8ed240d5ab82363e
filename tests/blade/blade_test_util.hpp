// Test helpers for the blade module: a uniform blade description and a one-line comparison printer.
#pragma once

#include "rotorsim/blade/blade_description.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::blade::test {

// Uniform blade of span L from root offset e: every table constant.
inline BladeDescription uniform_blade(double e_m, double L_m, double m_kg_per_m, double EI_N_m2, double omega_rad_s,
                                      double GJ_N_m2 = 1.0e4, double I_theta_kg_m = 0.03,
                                      double I_thick_kg_m = 0.0) {
  BladeDescription b;
  b.radius_m = e_m + L_m;
  b.root_offset_m = e_m;
  b.omega_rad_s = omega_rad_s;
  BladeStations& s = b.stations;
  s.r_m = {e_m, e_m + L_m};
  s.mass_kg_per_m = {m_kg_per_m, m_kg_per_m};
  s.flap_EI_N_m2 = {EI_N_m2, EI_N_m2};
  s.lag_EI_N_m2 = {EI_N_m2, EI_N_m2};
  s.torsion_GJ_N_m2 = {GJ_N_m2, GJ_N_m2};
  s.polar_inertia_kg_m = {I_theta_kg_m, I_theta_kg_m};
  s.thickness_inertia_kg_m = {I_thick_kg_m, I_thick_kg_m};
  s.cg_offset_m = {0.0, 0.0};
  s.pretwist_rad = {0.0, 0.0};
  return b;
}

// Prints "what: got X, expected Y, rel. error E (tolerance T)" and returns the relative error.
inline double report(const std::string& what, double got, double expected, double tolerance) {
  const double err = std::abs(got - expected) / std::abs(expected);
  std::printf("  %-44s got %-12.6g expected %-12.6g rel.err %.2e (tol %.1e)\n", what.c_str(), got, expected, err,
              tolerance);
  return err;
}

}  // namespace rotorsim::blade::test
