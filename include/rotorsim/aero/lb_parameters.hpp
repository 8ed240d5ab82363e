// Leishman-Beddoes parameters of one aerofoil (constants and the set versus Mach). Values are
// SI/radians/semichords. The YAML reader with its range checks is config/lb_parameters_file.hpp.
#pragma once

#include <string>
#include <vector>

namespace rotorsim::aero {

// compressible: Leishman-Beddoes indicial function, A1 + A2 = 1 (circulatory part starts at 0, the
// impulsive part carries the initial response). incompressible_wagner: R.T. Jones' approximation of
// Wagner's function, A1 + A2 = 1/2 (Wagner's phi(0) = 1/2).
enum class IndicialForm { Compressible, IncompressibleWagner };

// One column of the set versus Mach (leishman_beddoes.md section 4 naming).
struct LbMachPoint {
  double mach;
  double cn_alpha_per_rad;  // attached normal-force slope at this Mach (already compressible)
  double alpha0_rad;        // zero-lift angle
  double cn1, cn2;          // critical normal force for leading-edge separation, + and - side
  double Tp, Tf, Tv, Tvl;   // pressure lag, boundary-layer lag, vortex decay, vortex transit (semichords)
  double eta;               // chord-force (leading-edge suction) recovery factor
  double K0, K1, K2;        // centre-of-pressure offset x_cp - 1/4 = -(K0 + K1 (1 - f) + K2 sin(pi f^2))
};

struct LbParameters {
  std::string airfoil;
  std::string table_file;  // resolved against the parameter file's directory
  IndicialForm form = IndicialForm::Compressible;
  double A1, A2, b1, b2;   // shed-wake indicial constants (b per semichord)
  double A5, b5;           // pitch-rate moment lag
  double strouhal_shedding;  // St_sh of the vortex-shedding period
  double cp_travel_chord;    // x_cp bar: aft travel of the vortex centre of pressure
  double cutout_rad;         // |alpha| beyond which the static table is used
  double min_speed_m_s;      // the unsteady terms use at least this speed (V -> 0 guard)
  std::vector<LbMachPoint> by_mach;  // strictly increasing Mach, >= 1 point

  // Linear in Mach between points, held outside (allocation-free).
  LbMachPoint at_mach(double mach) const noexcept;
};

}  // namespace rotorsim::aero
