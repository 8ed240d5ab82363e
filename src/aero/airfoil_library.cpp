// The analytic flat plate aerofoil (the file loader of real aerofoils is config/lb_parameters_file).
#include "rotorsim/aero/airfoil_library.hpp"

#include "rotorsim/math/units.hpp"

#include <cmath>

namespace rotorsim::aero {

AirfoilData flat_plate_airfoil(IndicialForm form) {
  std::vector<double> mach;
  for (int i = 0; i <= 9; ++i) mach.push_back(0.1 * i);
  AirfoilTable t = AirfoilTable::flat_plate(0.0, mach, math::deg_to_rad(0.25));
  LbParameters p;
  p.airfoil = "flat plate (analytic)";
  p.table_file = "";
  p.form = form;
  if (form == IndicialForm::Compressible) {
    p.A1 = 0.3, p.A2 = 0.7, p.b1 = 0.14, p.b2 = 0.53;  // section 3
  } else {
    p.A1 = 0.165, p.A2 = 0.335, p.b1 = 0.0455, p.b2 = 0.3;  // R.T. Jones 1938, section 3
  }
  p.A5 = 1.0, p.b5 = 5.0;
  p.strouhal_shedding = 0.19;
  p.cp_travel_chord = 0.2;
  p.cutout_rad = math::deg_to_rad(45.0);
  p.min_speed_m_s = 1.0;
  for (double M : mach) {
    const double beta = std::sqrt(1.0 - M * M);
    p.by_mach.push_back({M, math::kTwoPi / beta, 0.0, 100.0, -100.0, 1.7, 3.0, 6.0, 11.0, 1.0, 0.0, 0.0, 0.0});
  }
  return {std::move(p), std::move(t)};
}

}  // namespace rotorsim::aero
