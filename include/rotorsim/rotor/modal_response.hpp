// Modal response of the elastic blades (issue 14, "Modal response"; paper §2.2 and Appendix A): the flap,
// lag and torsion modal coordinates of every blade, each advanced over one step by the exact discrete
// propagator of its damped modal equation under first-order-hold forcing.
//
// Each mode j of each blade obeys (uncoupled modes, paper §2.2: the coupling comes in through the loads)
//     q_j'' + 2 zeta_j w_j q_j' + w_j^2 q_j = Q_j(t) / M_j,
// w_j the rotating natural frequency and M_j the generalised mass of the mode (blade/blade_modes.hpp:
// kg for flap and lag with q the tip deflection in m and Q in N; kg m^2 for torsion with q the tip twist in
// rad and Q in N m), zeta_j the structural damping ratio of its degree of freedom (options). Q_j is the
// projection of the aerodynamic minus inertial element loads on the mode shape (eqs 77-78 projected; not
// done here): this file takes Q at the two ends of the step.
//
// Scheme: first-order hold (FOH). Over a step [t_n, t_n + h] the forcing is the straight line through
// Q(t_n) and Q(t_n + h) and the state x = (q, q') is propagated exactly (Duhamel's integral in closed form):
//     x_{n+1} = Phi x_n + G0 Q(t_n) + G1 Q(t_n + h),
//     Phi = e^{A h},  G0 = (1/M) int_0^h e^{A tau} b (tau/h) dtau,  G1 = (1/M) int_0^h e^{A tau} b (1 - tau/h) dtau,
// A = [0 1; -w^2 -2 zeta w], b = (0, 1). The eight numbers (Phi, G0, G1) of each mode are computed once at
// set-up (ModeTransition); a step is then four multiplications and adds per output, two outputs per mode,
// no transcendental function, no allocation. Underdamped, critically damped, overdamped and w = 0 (a free,
// rigid-body-like mode: q'' = Q/M; the damping 2 zeta w q' then vanishes whatever zeta) all use one set of
// formulas (src/rotor/modal_response.cpp), with a Taylor series of the impulse response where the closed
// form would cancel (w h <= 1 and 2 zeta w h <= 2).
// The zero-order hold (Q held at Q(t_n)) is the same formula with G0 + G1 in place of G0 and no G1; it is
// not offered: for a harmonic Q at nu it lags the forcing by nu h / 2 (2.8 deg at 1.12P at 2 ms, 11 deg at
// 20 deg steps), the FOH has no phase error at all (its interpolation kernel, the hat function, is symmetric).
//
// Why this and not the paper's fifth-order convolution integral (the paper names it in §2.4, without details).
// The exact FOH propagator is Duhamel's integral evaluated without truncation error whenever Q is piecewise
// linear between the frames. Where it is at least as good:
//   - free response and stability are exact at any step: Phi is the true transition matrix, so the computed
//     free vibration has the exact frequency and decay rate at 2 ms and at 20 deg of azimuth (7.86 ms) for
//     every mode, also those with w h > 1 (the Bo105 modes reach w h = 22 at 20 deg), where a quadrature that
//     samples the kernel e^{-zeta w t} sin(w_d t) at the frames would have no small parameter left;
//   - it needs Q only at the two ends of the step; a fifth-order rule needs Q at more instants (past samples,
//     i.e. an extrapolating polynomial of degree 4 or 5 inside an explicit frame, which overshoots at load
//     jumps such as stall onset; or future ones, which the frame has not computed);
//   - cost: 8 coefficients per mode, 8 multiply-adds per mode per step, no history of past loads (a
//     convolution over the load history costs O(history) per step unless made recursive, which this is).
// Where it is not: for a smooth Q its only step-size error, the linear interpolation of Q between samples, is
// second order. For a harmonic Q at nu the interpolant's fundamental is Q sinc^2(nu h / 2): an amplitude error
// ~(nu h)^2/12 and no phase error (1 - sinc^2 at 2 ms: 0.07 % at 1P, 1.0 % at 4P, 4.1 % at 8P; at 20 deg:
// 1.0 % at 1P, 15 % at 4P, 50 % at 8P, which is 2.25 samples per cycle and beyond any scheme). A fifth-order
// rule fed with exact samples of a smooth Q would do better on the 4P-8P forcing at 2 ms; but the element loads
// come once per frame from L-B deficiency recursions that are themselves exact only for an input linear
// within the step (aero/leishman_beddoes.cpp), the same assumption as this hold.
//
// Causality in the rotor frame. The end value Q(t_n + h) depends on the state at t_n + h, which the explicit
// frame has not computed. The rotor step supplies Q(t_n) from the loads it just computed and for the end
// either the linear extrapolation 2 Q(t_n) - Q(t_n - h) (second order) or Q(t_n) again (zero-order hold,
// first order). That choice, not this propagator, decides the stability and accuracy of the coupled loop.
// Measured (tests/rotor/test_modal_coupling.cpp: flap aerodynamic damping c/M = gamma Omega/8, gamma = 5, fed
// back explicitly): both are stable at 2 ms and at 20 deg; the error of the coupled root |s - s_exact|/w of a
// 1.12P flap mode is 1.5e-2 (hold) vs 1.2e-3 (extrapolated) at 2 ms, 6.2e-2 vs 1.9e-2 at 20 deg (the hold's
// error is mostly a frequency shift, +c h/(4M)); the extrapolation's parasitic root stays at |lambda| <= 0.13.
#pragma once

#include "rotorsim/blade/blade_modes.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace rotorsim::rotor {

// Structural damping and the retained modes (plain options; config maps its keys onto them).
struct ModalResponseOptions {
  int n_blades = 4;
  double dt_s = 0.002;  // the frame period: the coefficients are exact for this step only
  // Modes retained per degree of freedom (indexed by blade::Dof), the lowest first; 0 drops the DOF.
  std::array<int, 3> modes_per_dof = {6, 6, 6};
  // Structural damping ratio zeta of every mode of a DOF (fraction of critical, >= 0), indexed by blade::Dof.
  // The defaults are an estimate [E] of typical hingeless-blade structural damping (about 1 % of
  // critical), not measured Bo105 values; a blade config sets its own.
  std::array<double, 3> damping_ratio = {0.01, 0.01, 0.01};
  // Modes too fast for the step (w h > kQuasiStaticOmegaStep = 2, fewer than pi samples a cycle) respond
  // quasi-statically: q = Q/(M w^2) at the end of the step (Q the end load the step is given) and q' = (Q_end -
  // Q_start)/(M w^2 h), q'' = 0. Beyond Nyquist (w h > pi) no sampled scheme can follow such a mode (the exact
  // propagator's free vibration aliases below Nyquist); between 2 and pi the exact propagator would, but the loads
  // it is given are held over the step, one step late, and that explicit loop grew (measured 2026-12-18 on the Bo105
  // rotor at 10 deg steps: lag 3, flap 6, torsion 3 at w h 2.5-2.9; with the threshold at 2 every step from 5 to 20
  // deg stayed bounded, docs/rotor.md "The 20 deg step"). Their response to the loads the step resolves (nu << w) is
  // the static one within (nu/w)^2. Off by default (the exact propagator for every mode); at 2 ms it would concern the
  // Bo105 lag modes 4-6 and torsion 4-6, at a 20 deg step every mode above 5.7P.
  bool quasi_static_beyond_nyquist = false;
};

// The quasi-static threshold of ModalResponseOptions::quasi_static_beyond_nyquist on w h (see there).
inline constexpr double kQuasiStaticOmegaStep = 2.0;

// One retained mode, as the propagator sees it.
struct ModalParameters {
  blade::Dof dof = blade::Dof::Flap;
  int number = 1;               // 1 = lowest of its DOF
  double omega_rad_s = 0.0;     // rotating natural frequency w >= 0
  double damping_ratio = 0.0;   // zeta >= 0
  double generalised_mass = 1.0;  // M > 0: kg (flap, lag) or kg m^2 (torsion)
};

// The exact one-step map of one mode (see the top of the file): q, q' at t_n + h from q, q' at t_n and the
// generalised force Q at both ends. The 1/M is folded into the forcing coefficients.
struct ModeTransition {
  double q_from_q, q_from_qdot, qdot_from_q, qdot_from_qdot;  // Phi
  double q_from_Q0, q_from_Q1, qdot_from_Q0, qdot_from_Q1;    // G0 (Q at t_n), G1 (Q at t_n + h)
};

// Exact FOH transition for one mode and one step dt_s > 0. Throws rotorsim::InputError for omega < 0,
// zeta < 0, M <= 0, dt <= 0 or a non-finite value.
ModeTransition exact_transition(const ModalParameters& mode, double dt_s);

// Constant model: the retained modes of one blade (every blade identical) and their transitions.
// Mode order in every per-blade vector: the flap modes, then lag, then torsion, lowest first.
struct ModalResponseModel {
  int n_blades = 0;
  double dt_s = 0.0;
  std::vector<ModalParameters> modes;
  std::vector<ModeTransition> transition;  // one per mode, for dt_s
  std::vector<char> quasi_static;          // per mode: 1 = w h > kQuasiStaticOmegaStep, responds quasi-statically (options)
  std::array<int, 3> first = {0, 0, 0};    // index of the first mode of each DOF
  std::array<int, 3> count = {0, 0, 0};    // modes of each DOF
  int n_modes() const { return static_cast<int>(modes.size()); }
};

// From an explicit mode list (tests, tools). Throws rotorsim::InputError on n_blades < 1 or a bad mode.
ModalResponseModel make_modal_response_model(std::vector<ModalParameters> modes, int n_blades, double dt_s,
                                             bool quasi_static_beyond_nyquist = false);
// The quasi-static transition of a mode (ModalResponseOptions::quasi_static_beyond_nyquist).
ModeTransition quasi_static_transition(const ModalParameters& mode, double dt_s);
// From the blade modal analysis at the rotor speed (frequencies and generalised masses of its lowest
// modes_per_dof modes). Throws rotorsim::InputError when a DOF has fewer modes than asked for.
ModalResponseModel make_modal_response_model(const blade::BladeModes& blade_modes,
                                             const ModalResponseOptions& options);

// A flight's modal state, a plain value: column i is blade i, row j mode j (model order).
struct ModalState {
  Eigen::MatrixXd q;      // modal coordinates: m (flap, lag), rad (torsion)
  Eigen::MatrixXd q_dot;  // their rates, per s
};

// Undeflected blades at rest, sized for the model (the only allocation).
ModalState make_modal_state(const ModalResponseModel& model);

// Advances every mode of every blade by model.dt_s under the FOH forcing between Q_start (at t_n) and
// Q_end (at t_n + dt): n_modes x n_blades generalised forces (N or N m). Allocation-free for a MatrixXd or a
// contiguous block of one (any other expression would be copied into a temporary by Eigen::Ref).
void advance_modes(const ModalResponseModel& model, const Eigen::Ref<const Eigen::MatrixXd>& Q_start,
                   const Eigen::Ref<const Eigen::MatrixXd>& Q_end, ModalState& state);

}  // namespace rotorsim::rotor
