// The free-flight trim of the aircraft (issue 15 item 7; docs/analysis.md "Free-flight trim"), the paper's
// procedure: the four pilot controls (% of travel) and the attitudes Theta, Phi such that the six body
// accelerations vanish, with the rotor marched to a 1P-periodic state at the frozen flight condition and the
// loads averaged over whole revolutions. SUNDIALS KINSOL, Newton with line search (the plumbing shared with
// rotor_trim.hpp).
//
// The flight condition: airspeed V (still air), flight-path angle gamma (climb positive), sideslip beta, turn rate
// (the heading rate, positive to starboard; 0 = straight flight); the altitude is the aircraft's air density
// (AircraftOptions.main_rotor.density_kg_m3). The heading is free: the trim is flown at Psi = 0 (gravity does not
// depend on Psi).
//
// Body velocity (trim_body_state): u, v, w = V (cos alpha cos beta, sin beta, sin alpha cos beta), beta =
// asin(v / V) given, the incidence alpha such that the earth-axes velocity R^T (u, v, w) climbs at gamma:
// its down component (the third row of R^T = body_from_earth^T at Psi = 0)
//   -V sin gamma = -u sin Theta + v sin Phi cos Theta + w cos Phi cos Theta
// i.e. A cos alpha + B sin alpha = -sin gamma - C, A = -cos beta sin Theta, B = cos beta cos Phi cos Theta,
// C = sin beta sin Phi cos Theta: alpha = delta -+ acos((-sin gamma - C) / sqrt(A^2 + B^2)), delta = atan2(B, A),
// the root of the smaller |alpha| (level flight at Phi = 0: alpha = Theta - gamma). When the attitudes admit no
// such alpha (|argument| > 1: far from any trim, e.g. Phi near 90 deg), the argument is clamped to +-1 (the
// closest flight path, continuous in the attitudes); the result's flight_path_error_rad reports it.
// Body rates of a steady turn (Euler kinematics with Phi_dot = Theta_dot = 0, Psi_dot = turn rate):
//   p = -Psi_dot sin Theta, q = Psi_dot sin Phi cos Theta, r = Psi_dot cos Phi cos Theta.
//
// A residual evaluation sets the body state from the condition and the trial attitudes, sets the one-frame-lag
// body accelerations (AircraftState.last_rates) to ZERO (a steady trim has zero accelerations: the rotor sees
// the motion of the trimmed aircraft, not the residual of a trial point), and marches aircraft_loads_frame with
// the trial controls FROM THE CURRENT STATE (warm start: the rotor's modes, wake and L-B states and the tail
// rotor's inflow continue from the previous evaluation) until 1P-periodic (rotor_march.hpp's criterion and
// trapezoidal window), averaging the rigid-body accelerations over whole revolutions. Residuals (scaled):
//   r0..2 = (u_dot, v_dot, w_dot) / g,   r3..5 = (p_dot, q_dot, r_dot) / a_ref,   a_ref = g / R by default
// (R the main-rotor radius: 9.81 / 4.91 = 2.0 rad/s^2 for the Bo105). relative_tolerance 1e-3 then means
// translational accelerations below 1e-3 g (9.8 mm/s^2) and angular ones below 2.0e-3 rad/s^2 (0.11 deg/s^2):
// an aircraft left at the trim drifts by less than 0.11 deg/s of rate in the first second, a fifth of the
// issue's 0.5 deg/s bound, and 1 cm/s of speed.
// Converged when max |r_i| < relative_tolerance at the returned point AND its march was periodic; KINSOL is asked
// for half of it (as the rotor trim: a second march differs by the discrete rotor's scatter). Jacobian: forward
// differences (jacobian_step_pct, jacobian_step_rad; backward at the end of a control's travel), each column
// marched from the current iterate's state to the looser jacobian_periodicity_tolerance_rad. Bounded: max_iterations Newton iterations, max_residual_evaluations
// marches of at most march.max_revolutions each; the Newton step at most max_step_pct / max_step_rad (scaled).
// A trial point with a control outside [0, 100] % is refused without a march (recoverable for KINSOL, which then
// stops if it cannot avoid it: the error names the control).
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/rotor_march.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace rotorsim::analysis {

struct FlightCondition {
  double airspeed_m_s = 0.0;     // V >= 0, relative to still air
  double flight_path_rad = 0.0;  // gamma, climb positive, |gamma| < 90 deg
  double sideslip_rad = 0.0;     // beta = asin(v / V), |beta| < 90 deg
  double turn_rate_rad_s = 0.0;  // heading rate, positive to starboard
};

// The six unknowns.
struct AircraftTrimPoint {
  aircraft::PilotControls controls{35.0, 50.0, 50.0, 50.0};  // collective 7.7 deg: near the hover trim
  double pitch_rad = 0.0, roll_rad = 0.0;  // Theta, Phi
};

struct AircraftTrimOptions {
  // Periodicity 1e-5 rad, ten times the rotor trim's: the hingeless hub turns flapping into moment, and a march
  // stopped at 1e-4 rad left the Bo105's roll acceleration 7e-4 a_ref away from its settled value (measured).
  MarchOptions march{4, 80, 1e-5, 2};
  // The Jacobian columns' periodicity (their march otherwise as `march`): a column needs ~1 % accuracy, not the
  // residual's; 0 = march.periodicity_tolerance_rad. 3e-4 rad cut the hover-40-80 kt sweep from 160023 frames (at
  // 1e-5) to 94636 (1e-4: 114476; 1e-3: 78159 but one more hover iteration), same trims (docs/analysis.md).
  double jacobian_periodicity_tolerance_rad = 3e-4;
  int max_iterations = 30;
  double relative_tolerance = 1e-3;
  int max_residual_evaluations = 120;     // marches, the Jacobian's included
  double jacobian_step_pct = 1.0;         // forward-difference step of a control (collective 0.22 deg)
  double jacobian_step_rad = 0.004;       // of an attitude (0.23 deg)
  double max_step_pct = 10.0;             // largest Newton step of a control ...
  double max_step_rad = 0.1;              // ... and of an attitude (5.7 deg), together in KINSOL's scaled L2 norm
  int max_setup_calls = 1;                // Jacobian re-formed every this many iterations (1: full Newton)
  double angular_reference_rad_s2 = 0.0;  // a_ref; 0 = g / R
};

// A march of the aircraft at a frozen body state: the means over the averaging window.
struct AircraftMarchResult {
  MarchResult rotor;  // periodicity, frame counts and the main rotor's revolution averages (rotor_march.hpp)
  Eigen::Vector3d uvw_dot_m_s2 = Eigen::Vector3d::Zero(), pqr_dot_rad_s2 = Eigen::Vector3d::Zero();
  aircraft::BodyForces main_rotor, tail_rotor, horizontal_stabiliser, vertical_fin, fuselage, total;  // about the CG
  double tail_rotor_thrust_N = 0.0, tail_rotor_power_W = 0.0;
};

struct AircraftTrimResult {
  FlightCondition condition;
  AircraftTrimPoint point;  // the trimmed controls and attitudes
  double theta0_rad = 0, theta1s_rad = 0, theta1c_rad = 0, tail_collective_rad = 0;  // by the rigging
  aircraft::RigidBodyState body;       // the frozen body state of the trim (velocity, rates, attitude; Psi = 0)
  double flight_path_error_rad = 0.0;  // of body (0 unless the velocity direction had to be clamped)
  AircraftMarchResult march;           // of the returned point
  Eigen::Matrix<double, 6, 1> residual = Eigen::Matrix<double, 6, 1>::Zero();  // scaled as above
  double angular_reference_rad_s2 = 0.0;  // the a_ref used
  int iterations = 0;
  int residual_evaluations = 0;  // marches, the Jacobian's included
  long frames = 0;               // aircraft frames of the whole trim
  bool converged = false;
};

// The frozen body state of the condition at the attitudes (above); position zero, Psi = 0. flight_path_error_rad
// (optional) receives the actual flight path's difference from gamma. InputError for a bad condition.
aircraft::RigidBodyState trim_body_state(const FlightCondition& condition, double pitch_rad, double roll_rad,
                                         double* flight_path_error_rad = nullptr);

// Marches aircraft_loads_frame with the controls from `state` (its body frozen, its last_rates as the caller set
// them) to a 1P-periodic rotor and averages over whole revolutions (rotor_march.hpp). DivergenceError as the
// frame's; InputError for bad options or controls.
AircraftMarchResult march_aircraft_to_periodic(const aircraft::AircraftModel& model, const aircraft::PilotControls& controls,
                                               const MarchOptions& options, aircraft::AircraftState& state,
                                               aircraft::AircraftWorkspace& ws);

// Trims from the guess, marching from `state` (its rotor and tail-rotor states continue; left at the trimmed
// state with the trim's body and zero last_rates, ready for aircraft_step). Throws InputError for bad input
// (naming the field) and when the trim is not reached (the condition, the last iterate in % and deg, the
// residuals, the periodicity error, the solver's reason); DivergenceError (the same message) when the aircraft diverged
// at every point tried, so that no residual could be evaluated; never hangs (bounded as above).
AircraftTrimResult trim_aircraft(const aircraft::AircraftModel& model, const FlightCondition& condition,
                                 const AircraftTrimOptions& options, const AircraftTrimPoint& guess,
                                 aircraft::AircraftState& state, aircraft::AircraftWorkspace& ws);

// The scaled residual of a march's accelerations (as above).
Eigen::Matrix<double, 6, 1> aircraft_trim_residual(const aircraft::AircraftModel& model, const AircraftMarchResult& march,
                                                   const AircraftTrimOptions& options);

// Told after each point of a sweep (the physics does not print; a CLI draws its progress bar here), with the
// trimmed state of that point (e.g. to start a time simulation from it).
class TrimProgress {
 public:
  virtual ~TrimProgress() = default;
  virtual void trimmed(std::size_t index, std::size_t count, const AircraftTrimResult& result,
                       const aircraft::AircraftState& state) = 0;
};

// Trims at each airspeed in order (the other fields of `condition` kept), each from the previous solution and
// the state it left (the first from `guess`). InputError and DivergenceError as trim_aircraft's, naming the point
// (index, speed); the points trimmed before it are lost with the exception, but the progress callback has seen them.
std::vector<AircraftTrimResult> trim_aircraft_sweep(const aircraft::AircraftModel& model, const FlightCondition& condition,
                                                    const std::vector<double>& airspeeds_m_s,
                                                    const AircraftTrimOptions& options, const AircraftTrimPoint& guess,
                                                    aircraft::AircraftState& state, aircraft::AircraftWorkspace& ws,
                                                    TrimProgress* progress = nullptr);

}  // namespace rotorsim::analysis
