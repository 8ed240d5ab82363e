// The isolated rotor trimmed in a wind tunnel (issue 14 item 2; docs/analysis.md): theta0, theta1s, theta1c
// such that the rotor's averaged thrust coefficient and either its hub moments or its first-harmonic
// flapping meet targets. SUNDIALS KINSOL, Newton with line search (KIN_LINESEARCH), dense linear solver.
//
// A residual evaluation marches the rotor (rotor_march.hpp) with the trial controls FROM THE CURRENT STATE
// (warm start: the wake, the modes and the L-B states continue from the previous evaluation; the wake is
// never restarted from zero), then takes the averages. Residuals, each a fraction of the thrust target (so
// relative_tolerance 1e-3 means "below 0.1 % of the targets"; a zero moment or flapping target is measured
// against the thrust):
//   r0 = (C_T - C_T*) / C_T*                              (the thrust error, fraction of the target)
//   HubMoments: r1,2 = (C_roll, C_pitch - targets) / s_M,  s_M = max(|target|, moment_reference), default
//                 moment_reference = C_T*: the moment error over T* R, i.e. 0.1 % is the moment of the
//                 target thrust displaced by 0.001 R;
//   Flapping:   r1,2 = (beta1c, beta1s - targets) / s_b,   s_b = max(|target|, flapping_reference_rad), default
//                 1 rad: the error of the tip-path-plane tilt in rad, i.e. the in-plane component of the
//                 thrust it makes as a fraction of the thrust.
// Converged when max |r_i| < relative_tolerance at the returned controls AND their march was periodic; KINSOL
// is asked for half that (fnormtol, the max norm of the scaled residuals) so that a second evaluation, which
// differs by the discrete rotor's revolution-to-revolution scatter, still meets the tolerance. Jacobian: forward differences of jacobian_step_rad in each control, each column marched from
// the state of the current iterate (copied; restored afterwards), re-formed every max_setup_calls iterations
// (KINSetMaxSetupCalls; default 1, full Newton: at mu = 0.2 dC_T/dtheta0 grew 4x from a stalled first guess to
// the trim, and the modified Newton's old Jacobian then cost twice the marches) or when the line search fails.
// Bounded: at most max_iterations Newton iterations and max_residual_evaluations marches (each bounded by
// march.max_revolutions); the Newton step at most max_step_rad (scaled max norm, rad).
#pragma once

#include "rotorsim/analysis/rotor_march.hpp"
#include "rotorsim/analysis/wind_tunnel.hpp"

#include <Eigen/Core>

namespace rotorsim::analysis {

enum class MomentTarget { HubMoments, Flapping };

struct RotorTrimTarget {
  double thrust_coefficient = 0.005;  // C_T* > 0
  MomentTarget kind = MomentTarget::Flapping;
  double first = 0, second = 0;  // HubMoments: roll, pitch moment coefficients; Flapping: beta1c, beta1s rad
};

struct RotorTrimOptions {
  MarchOptions march;
  int max_iterations = 30;
  double relative_tolerance = 1e-3;
  // Added (defaults documented above).
  int max_residual_evaluations = 120;   // marches, the Jacobian's included
  double jacobian_step_rad = 0.004;     // forward-difference step (0.23 deg): well above the march's noise
  double max_step_rad = 0.1;            // largest Newton step (5.7 deg) in any control
  int max_setup_calls = 1;              // Jacobian re-formed every this many iterations (1: full Newton)
  double moment_reference = 0.0;        // s_M floor; 0 = the thrust coefficient target
  double flapping_reference_rad = 1.0;  // s_b floor
};

struct RotorTrimResult {
  RotorControls controls;
  MarchResult march;        // of the last residual evaluation (at the returned controls)
  int iterations = 0;
  int residual_evaluations = 0;  // marches, the Jacobian's included
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();  // scaled as above, at the returned controls
  bool converged = false;
  long frames = 0;          // rotor_step calls of the whole trim
};

// Trims from the initial guess, marching from `state` (left at the trimmed state). Throws InputError for
// bad input (naming the field) and when the target is not reached (message: the target, the last iterate in
// deg, the residuals, the periodicity error, the solver's reason); never hangs (bounded as above).
RotorTrimResult trim_rotor(const rotor::RotorModel& model, const WindTunnelCondition& condition,
                           const RotorTrimTarget& target, const RotorTrimOptions& options,
                           const RotorControls& initial_guess, rotor::RotorState& state, rotor::RotorWorkspace& ws);

// The first guess of a trim to C_T: the blade-element hover collective theta_75 = 6 C_T / (sigma a) + (3/2)
// sqrt(C_T / 2) (Johnson, Helicopter Theory §2.4; sigma = N_b c / (pi R), a the section lift slope), no cyclic.
RotorControls hover_collective_guess(const rotor::RotorOptions& options, double thrust_coefficient, double lift_slope_per_rad);

// rho pi R^2 (Omega R)^2 R of the options (N m): a hub moment over it is the trim's moment coefficient.
double hub_moment_reference_N_m(const rotor::RotorOptions& options);

// The scaled residual of averages against a target (as above): the one the trim drives to zero, for a
// second evaluation by the caller.
Eigen::Vector3d trim_residual(const RevolutionAverages& averages, const RotorTrimTarget& target,
                              const RotorTrimOptions& options);

}  // namespace rotorsim::analysis
