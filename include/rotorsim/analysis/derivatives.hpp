// Stability and control derivatives of the trimmed aircraft (issue 16 item 1, paper §2.5.2; docs/derivs_cli.md):
// from the trim, each of u, v, w, p, q, r (body axes) and each pilot control (% of travel) is perturbed by
// +- a step, the rotor is marched to 1P periodicity at the frozen perturbed body state
// (aircraft_trim.hpp: march_aircraft_to_periodic, the last_rates zero as in the trim: a quasi-steady
// perturbation has no acceleration), the loads about the CG are averaged over whole revolutions, and the
// derivatives are second-order central differences (f(+h) - f(-h)) / 2h.
//
// Normalisation (the paper's Table 1 units): force derivatives per unit mass, X_u = (1/m) dX/du (1/s),
// X_p = (1/m) dX/dp (m/(s rad)); the pitching moment per I_yy, M_u = (1/I_yy) dM/du (rad/(s m)), M_q (1/s);
// the rolling and yawing moments PRIMED, i.e. with the I_xz roll-yaw coupling solved as the rigid body does
// (rigid_body.hpp, eqs 42 and 44: p_dot = ... + f4 L + f3 N, r_dot = ... + k4 L + k3 N):
//   L'_x = (I_zz dL/dx + I_xz dN/dx) / D,   N'_x = (I_xz dL/dx + I_xx dN/dx) / D,   D = I_xx I_zz - I_xz^2,
// so that p_dot and r_dot of the linear model are L' and N' rows directly (Table 1 does not say; the
// identification models of its Ref. 56 are written with the coupling solved, as here). The unprimed
// (1/I_xx) dL/dx and (1/I_zz) dN/dx are given too. Control derivatives per % of travel of PilotControls
// (collective, longitudinal, lateral, pedal), in m/(s^2 %) and rad/(s^2 %).
//
// The linear system: x = (u, v, w, p, q, r, Phi, Theta), x_dot = A8 x + B8 c. Its 6x6 block A is the
// derivatives plus the rigid body's own kinematic terms linearised at the trim (eqs 39-44 with the loads
// held: X_q gets -w0, Z_q +u0, ..., and the p q, q r inertia terms); the columns Phi, Theta hold gravity
// (X_Theta = -g cos Theta0, ...); the rows Phi_dot, Theta_dot the linearised Euler kinematics (eqs 45-46).
// Heading Psi enters nothing (gravity and the still air do not depend on it): its row (eq 47) is given
// for a 9x9 system, whose extra eigenvalue is 0. A_check is the same 6x6 block from a plain second
// method: the central differences of the rigid body's accelerations themselves (rigid_body_rates of the
// perturbed state with its averaged loads); it equals A to round-off, as the kinematic terms are at most
// bilinear.
//
// Modes: the eigenvalues of A8 (Eigen's EigenSolver), each named by its dominant states (mode_name):
// states made comparable as angles, u/V, v/V, w/V (V = max(trim speed, 10 m/s)), p/|lambda|, q/|lambda|,
// r/|lambda|, Phi, Theta; longitudinal (u, w, q, Theta) or lateral (v, p, r, Phi) by the larger share.
// Oscillatory longitudinal: u dominant (over w) -> phugoid, else short period; lateral: Dutch roll when
// the sideslip takes part (v share >= 0.1), else roll-yaw oscillation (e.g. a phugoid the lateral
// states have taken over through L_u, N_u). A mode whose larger share is below 0.65 is marked (coupled). Real longitudinal: heave subsidence (w), pitch subsidence (q, Theta),
// speed mode (u); real lateral: roll subsidence (p, Phi, |lambda| >= 0.5 /s), spiral (Phi or r slow),
// yaw subsidence (r), sideslip subsidence (v); "divergence" for Re > 0.
//
// Bounded: 20 marches of at most march.max_revolutions revolutions each. InputError for bad options or a
// perturbed control outside [0, 100] %, DivergenceError as the march's (naming the perturbation). The
// perturbations are independent, each marched from a copy of the trimmed state: with threads > 1 they run on
// that many threads with the same results bit for bit (each result depends only on its own perturbation).
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/rotor_march.hpp"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace rotorsim::analysis {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix64d = Eigen::Matrix<double, 6, 4>;
using Matrix8d = Eigen::Matrix<double, 8, 8>;
using Matrix84d = Eigen::Matrix<double, 8, 4>;

struct DerivativeOptions {
  // The trim's march, a hundred times tighter: a derivative is a difference of two marches, and the 1e-5 rad of the
  // trim left ~1e-3 rad/s^2 of scatter in the angular accelerations (aircraft_trim.hpp). Measured at 80 kt (33 states,
  // fuselage off): 1e-6 rad moved X_p by 0.66 % and X_v by 2.4 % between the default steps and half of them, 1e-7
  // by 0.03 % and 0.09 %, for 4.0 s instead of 3.3 s. 120 revolutions bound a march (5.4 s of flight).
  MarchOptions march{4, 120, 1e-7, 2};
  // u, v: +-1 m/s (2.4 % of 80 kt). The model should refresh the wake's skew matrix every frame
  // (inflow::PetersHeOptions::skew_refresh_tolerance = 0, as rotorsim derivs builds it). With the real-time tolerance
  // (5e-3 in X), a perturbation that moves X by less keeps the trim's L(X), and one that moves it by more does not:
  // the derivative then depends on the step and misses the skew's effect. Measured at 80 kt (33 states, fuselage
  // off), steps 1 and 0.5 m/s: with the tolerance, M_u -0.0020 and -0.0039 rad/(m s), L_u -0.094 and -0.103; with 0,
  // M_u -0.00140 and -0.00139, L_u -0.0914 and -0.0914 (and L_w 0.154 where the tolerance gave 0.098-0.132).
  double velocity_step_m_s = 1.0;
  // w: +-0.1 m/s. The w dependence is not smooth at a larger scale: measured at 80 kt (33 states, fuselage off,
  // periodicity 1e-7) M_w = -0.025, +0.010, +0.156, +0.1480, +0.1480, +0.1480 rad/(m s) at w steps 1, 0.5, 0.25, 0.125,
  // 0.0625, 0.025 m/s (L_w 0.150, 0.140, 0.141, 0.1038, 0.1037, 0.1039): the main rotor's moments leave their
  // line between 0.2 and 0.3 m/s from the trim's w (by ~25 N m), the tailplane's between 0.3 and 0.4 (150 N m);
  // not the march's periodicity (1e-6 and 1e-7 agree). 0.1 m/s and its half lie in the linear range. The u, v columns moved by < 0.7 % between 1 and 0.5 m/s (M_u: at 4 m/s it is off tenfold).
  double vertical_velocity_step_m_s = 0.1;
  double rate_step_rad_s = 0.02;   // p, q, r: +-1.15 deg/s
  double control_step_pct = 0.5;   // each control: +-0.5 % of travel (collective 0.11 deg, cyclic 0.11 / 0.07 deg)
  int threads = 1;                 // perturbations marched at once, [1, 20]
};

// InputError naming the first bad field (steps, threads, the march's options).
void check_derivative_options(const DerivativeOptions& options);

// The 20 perturbations in order: u+, u-, v+, v-, ..., r-, collective+, collective-, ..., pedal-.
constexpr int kPerturbationCount = 20;
extern const std::array<const char*, 10> kPerturbedNames;  // "u", "v", "w", "p", "q", "r", "collective", ...

// One perturbed evaluation: the averaged loads about the CG (body axes) and, for the aircraft, its march.
struct PerturbationResult {
  int index = 0;        // 0..19 as above
  double step = 0.0;    // signed: +h or -h (m/s, rad/s or %)
  aircraft::BodyForces loads;
  Eigen::Matrix<double, 6, 1> rates = Eigen::Matrix<double, 6, 1>::Zero();  // rigid_body_rates at the perturbed state
  double periodicity_error_rad = 0.0;
  long frames = 0;
  bool periodic = true;
};

// Told after each perturbation (from the thread that marched it, one at a time: the calls are serialised).
class DerivativeProgress {
 public:
  virtual ~DerivativeProgress() = default;
  virtual void perturbed(int done, int count, const PerturbationResult& result) = 0;
};

struct FlightMode {
  std::complex<double> eigenvalue;  // 1/s (the upper one of a pair; a pair is listed once)
  bool oscillatory = false;
  std::string name;                 // phugoid, short period, Dutch roll, roll subsidence, spiral, ...
  std::string dominant;             // the dominant states, largest first ("u Theta", ...)
  double natural_frequency_rad_s = 0, damping_ratio = 0, damped_frequency_rad_s = 0, period_s = 0;
  double time_to_half_s = 0, time_to_double_s = 0;  // the one that applies (the other 0); both 0 when Re = 0
  Eigen::Matrix<double, 8, 1> share = Eigen::Matrix<double, 8, 1>::Zero();  // the comparable magnitudes, sum 1
};

struct FlightDerivatives {
  Matrix6d stability = Matrix6d::Zero();  // rows X/m, Y/m, Z/m, L', M/Iyy, N'; columns u v w p q r
  Matrix64d control = Matrix64d::Zero();  // same rows; columns collective, longitudinal, lateral, pedal (per %)
  Eigen::Matrix<double, 2, 6> unprimed_stability = Eigen::Matrix<double, 2, 6>::Zero();  // L/Ixx, N/Izz rows
  Eigen::Matrix<double, 2, 4> unprimed_control = Eigen::Matrix<double, 2, 4>::Zero();
  Matrix6d A = Matrix6d::Zero();          // stability + rigid-body kinematics (see the top)
  Matrix6d A_check = Matrix6d::Zero();    // A from the accelerations' own central differences
  Eigen::Matrix<double, 6, 2> A_attitude = Eigen::Matrix<double, 6, 2>::Zero();  // columns Phi, Theta (gravity)
  Matrix8d A8 = Matrix8d::Zero();
  Matrix84d B8 = Matrix84d::Zero();
  Eigen::Matrix<double, 9, 9> A9 = Eigen::Matrix<double, 9, 9>::Zero();  // with heading Psi (last)
  std::vector<FlightMode> modes;          // of A8, ordered as modes_of orders them
  std::array<PerturbationResult, kPerturbationCount> perturbations{};
  std::array<double, 10> steps{};         // the step h of each perturbed quantity
  double max_periodicity_error_rad = 0.0;
  long frames = 0;
  bool all_periodic = true;
};

// The step of perturbed quantity k (kPerturbedNames' order): m/s for u, v, w, rad/s for p, q, r, % for the controls.
double derivative_step(const DerivativeOptions& options, int k);

// Control k of derivatives.hpp's order (0 collective, 1 longitudinal, 2 lateral, 3 pedal), % of travel.
double& control_of(aircraft::PilotControls& controls, int k);

// The loads about the CG at a perturbed body state and controls; `worker` in [0, threads) tells which thread
// asks (one workspace each). Must not depend on anything but its arguments (the determinism above).
using LoadFunction = std::function<PerturbationResult(int worker, const aircraft::RigidBodyState& body,
                                                      const aircraft::PilotControls& controls)>;

// The machinery, on any load function (e.g. a synthetic linear one in the tests): the 20 perturbations of
// `trim_body` / `trim_controls`, the central differences, the normalisation and the linear system above.
FlightDerivatives derivatives_from_loads(const aircraft::RigidBodyModel& body, const aircraft::RigidBodyState& trim_body,
                                         const aircraft::PilotControls& trim_controls, const DerivativeOptions& options,
                                         const LoadFunction& loads, DerivativeProgress* progress = nullptr);

// The aircraft's derivatives at its trim: `trimmed` is the state trim_aircraft left (copied for every
// perturbation, not changed), `trim` its result (controls, body).
FlightDerivatives aircraft_derivatives(const aircraft::AircraftModel& model, const AircraftTrimResult& trim,
                                       const aircraft::AircraftState& trimmed, const DerivativeOptions& options,
                                       DerivativeProgress* progress = nullptr);

// Closed forms. d(u_dot, v_dot, w_dot, p_dot, q_dot, r_dot) / d(u, v, w, p, q, r, Phi, Theta) of eqs 39-44 with
// the loads held, at `state`.
Eigen::Matrix<double, 6, 8> rigid_body_jacobian(const aircraft::RigidBodyModel& body, const aircraft::RigidBodyState& state);
// d(Phi_dot, Theta_dot, Psi_dot) / d(u, v, w, p, q, r, Phi, Theta) of eqs 45-47 at `state`.
Eigen::Matrix<double, 3, 8> euler_kinematics_jacobian(const aircraft::RigidBodyState& state);
// Loads normalised as the derivatives' rows: (X/m, Y/m, Z/m, f4 L + f3 N, M/Iyy, k4 L + k3 N).
Eigen::Matrix<double, 6, 1> normalised_loads(const aircraft::RigidBodyModel& body, const aircraft::BodyForces& loads);

// The modes of an 8x8 system in (u, v, w, p, q, r, Phi, Theta), named as above; reference_speed_m_s the V of the
// scaling (max with 10 m/s). Ordered: oscillatory first, then real, each by increasing |lambda|.
std::vector<FlightMode> modes_of(const Matrix8d& A8, double reference_speed_m_s);

}  // namespace rotorsim::analysis
