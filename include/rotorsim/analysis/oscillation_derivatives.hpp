// Derivatives by forced oscillation (issue 16, Table 1's discussion; docs/derivs_cli.md, "Forced oscillation"): a
// second method for the quasi-static derivatives of derivatives.hpp, and how the loads' response depends on frequency.
//
// From the trim, one quantity x at a time (u, v, w, p, q, r, or a control, in derivatives.hpp's order) is made to
// oscillate, x(t) = x_trim + A sin(w t), with everything else held at the trim, as a model on a rig would be. For u,
// v, w, p, q, r the rotor is told the body acceleration A w cos(w t) as well (its inertial loads see it, as in flight);
// the attitude stays at the trim's. The rotor, its wake and the tail rotor are marched frame by frame
// (aircraft_loads_frame). After the settling cycles, the normalised loads y(t) (the rows of the derivatives:
// X/m, Y/m, Z/m, L', M/I_yy, N') are fitted over whole cycles by least squares with c + P sin(w t) + Q cos(w t):
//   in phase   P / A: the derivative at w; as w -> 0 the quasi-static derivative (derivatives.hpp);
//   quadrature Q / A: the part 90 deg ahead of x. For a load that lags x by tau, L(t) = D x(t - tau), the in-phase
//                     part is D cos(w tau) and the quadrature -D sin(w tau).
// Only the fundamental enters: the rotor's N_b/rev loads and the 2w of the nonlinear terms are orthogonal to sin and
// cos over whole cycles, up to the leakage of a window that is not a whole number of their periods.
// Amplitudes: DerivativeOptions' steps (u, v 1 m/s; w 0.1 m/s; p, q, r 0.02 rad/s; controls 0.5 % of travel).
// Each oscillation runs from its own copy of the trimmed state, so any thread count gives the same numbers.
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/derivatives.hpp"

#include <Eigen/Core>

namespace rotorsim::analysis {

struct OscillationOptions {
  double frequency_rad_s = 0.5;  // w, in [0.05, 20] rad/s
  int settle_cycles = 1;         // cycles before the fit, >= 1 (and at least min_settle_s)
  double min_settle_s = 2.0;     // >= 0: the wake's and the rotor's own transients die out first
  int integrate_cycles = 2;      // whole cycles fitted, >= 1
  DerivativeOptions steps;       // the amplitudes (its velocity, rate and control steps) and the threads
};

struct OscillationDerivatives {
  double frequency_rad_s = 0.0;
  Matrix6d stability_in_phase = Matrix6d::Zero(), stability_quadrature = Matrix6d::Zero();  // rows, columns as
  Matrix64d control_in_phase = Matrix64d::Zero(), control_quadrature = Matrix64d::Zero();   // FlightDerivatives'
  long frames = 0;  // aircraft frames of all ten oscillations
};

// Least squares of samples y(t) with c + P sin(w t) + Q cos(w t), one row at a time, accumulated sample by sample
// (three sums of products per sample: no storage, no allocation).
class FundamentalFit {
 public:
  explicit FundamentalFit(double frequency_rad_s) : w_(frequency_rad_s) {}
  void add(double t_s, const Eigen::Matrix<double, 6, 1>& y);
  // P (in phase with sin w t), Q (with cos w t) and c. InputError with fewer than three samples or a singular fit.
  struct Result {
    Eigen::Matrix<double, 6, 1> in_phase, quadrature, mean;
  };
  Result result() const;
  long samples() const { return n_; }

 private:
  double w_;
  long n_ = 0;
  Eigen::Matrix3d normal_ = Eigen::Matrix3d::Zero();          // sums of (1, s, c)^T (1, s, c)
  Eigen::Matrix<double, 3, 6> rhs_ = Eigen::Matrix<double, 3, 6>::Zero();  // sums of (1, s, c)^T y
};

// The ten oscillations of the trimmed aircraft (`trimmed`: the state trim_aircraft left, copied for each; `trim` its
// result). InputError for bad options or a control whose oscillation leaves [0, 100] %; DivergenceError as the frame's.
OscillationDerivatives oscillation_derivatives(const aircraft::AircraftModel& model, const AircraftTrimResult& trim,
                                               const aircraft::AircraftState& trimmed, const OscillationOptions& options);

}  // namespace rotorsim::analysis
