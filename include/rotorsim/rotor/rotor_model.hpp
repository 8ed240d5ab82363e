// The assembled rotor: one call per frame (docs/rotor.md, "The frame step"). Model / State / Workspace
// (../shared/STYLE.md): RotorModel is constant after set-up, RotorState a plain copyable value (save and
// restore it to replay a frame bit for bit), RotorWorkspace the scratch, allocated once. rotor_step
// allocates nothing.
//
// The stages of rotor_step, in the order of docs/rotor.md, at the instant t_n of the state:
//  1. hub motion (eqs 54-56) once; per blade i at psi_i = psi + 2 pi i / N_b the root frame (eqs 57-59),
//     root pitch theta0 + theta1c cos psi_i + theta1s sin psi_i with its rates (eq 64);
//  2. elastic deflections and rates at the stations from the modal q, q_dot (shape tables sampled at
//     set-up). The elastic ACCELERATION is not put into the kinematics: its part along each mode is the
//     M q'' of the modal equation's left side (elastic_rates.hpp, "not counted twice"); the rest, the
//     cross-coupling of q'' through large deflections, is left out (second order: q'' times a
//     deflection angle). Every rigid-body and rotational acceleration is kept;
//  3. element kinematics (eqs 60-74);
//  4. local flow in b = wind + inflow (Peters-He at (r, psi), or the prescribed uniform ratio) + the
//     fuselage-induced velocity - the element's velocity;
//     and (Peters-He) the angle change of this frame's inflow change, shifted into L-B's angle history so the
//     impulsive loads see the blade's motion only (RotorOptions::impulsive_excludes_wake_rate);
//  5. section loads (one LbBatch step for all elements of all blades), D'Alembert (eqs 77-78), the
//     generalised forces (loads resolved in A_i) and the root loads (eq 80). The lag modes' in-plane
//     centrifugal softening -Omega^2 m w_L is in their frequencies (blade/modal_analysis.hpp) and in the
//     exact centripetal acceleration of the deflected element: its projection (the same quadrature) is
//     taken out of Q_lag so it counts once (without this a 0.7P lag mode has omega^2 - Omega^2 < 0 and
//     diverges). The blade between eR and the cut-out adds its inertia-only points' D'Alembert loads to the
//     generalised forces and the root loads (root_inertia.hpp: eq 80 from eR; stages 2-3 for them as well);
//  6. one exact FOH step of every mode, the end load extrapolated 2 Q(t_n) - Q(t_n - h) (docs/rotor.md) for
//     the modes with omega h <= 1 and held at Q(t_n) for the stiffer ones: with full L-B the extrapolation
//     made the Bo105 torsion modes 5-6 (omega h = 2.4-3.3 at 2 ms) grow (18 /s) in the explicit loop, the
//     hold keeps them bounded (rotor_step_tests, Bo105 6/6/6); a mode with omega h > 1 sees the load's
//     variation within a step unresolved anyway, so the extrapolation buys it no accuracy;
//  7. inflow: blade lift (the aerodynamic force's component along z_O, per unit span) -> Peters-He forcing
//     (by default the lift extrapolated to mid-frame for the wake states j <= 5, the lift of t_n for the faster
//     ones; both projected at the mid-frame azimuth) -> one step of the wake states, with the body's pitch and
//     roll rates and the multi-blade flap rates (the tip-path plane's rotation) in the wake distortion (eqs 17-18);
//  8. hub loads from the root loads (eq 80 summed, the root offset's r_A x F), on the body about the CG
//     (eqs 81-82), thrust, torque, power, multi-blade flap/lag coordinates (eqs 48-50).
// Then the azimuth advances by Omega dt. The outputs are those at t_n (the loads from the state given).
//
// Fuselage-induced velocity (paper §2.4.3, DESIGN.md "Fuselage flow"): with RotorOptions::fuselage set, stage 4
// looks up the precomputed rotor-plane operator at every element's radius and blade azimuth, with the
// onset of this frame: the air velocity relative to the body (wind - body velocity), the body rates, and
// the wake's mean downwash lambda_m Omega R on the panels the wake column covers at the wake's skew
// chi = 2 atan X (the wake-distortion skew state, so the fuselage sees the same delayed skew as the wake;
// the prescribed ratio and chi = atan2(mu, lambda_f + lambda) for prescribed inflow). lambda_m is the
// Peters-He disc mean, itself a first-order lag of the loading (the paper's "time-averaged" profile; its
// small 4/rev ripple reaches the fuselage term as a ripple of a perturbation). The lookup is on the
// operator's grid in the hub plane: the element's elastic deflection and precone are left out of the
// position (centimetres against the body's distance). The result, body axes, m/s, is left in
// RotorWorkspace::fuselage_induced_body_m_s (blade-major, n_blades x n_elements); without a fuselage it
// stays zero.
//
// Controls: theta(psi) = theta0 + theta1c cos psi + theta1s sin psi at the root (psi from x_O, aft, in the
// direction of rotation), all in rad; held constant over the frame.
// Rotor speed: constant (the modes and their transition coefficients are for options.omega_rad_s and
// options.dt_s; rotor_step throws InputError for another dt).
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/lb_batch.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"
#include "rotorsim/blade/blade_description.hpp"
#include "rotorsim/blade/blade_modes.hpp"
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"
#include "rotorsim/rotor/element_arrays.hpp"
#include "rotorsim/rotor/element_kinematics.hpp"
#include "rotorsim/rotor/hub_loads.hpp"
#include "rotorsim/rotor/modal_forcing.hpp"
#include "rotorsim/rotor/modal_response.hpp"
#include "rotorsim/rotor/root_inertia.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/section_loads.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace rotorsim::rotor {

enum class ElementSpacing {
  EqualAnnuli,  // edges at r_k^2 = r_0^2 + k (R^2 - r_0^2) / n: every element sweeps the same disc area
  EqualWidth,
};

enum class InflowChoice {
  PetersHe,          // options.peters_he (its stations, blade count and radius are set from the rotor's)
  PrescribedUniform, // lambda = options.prescribed_inflow_ratio everywhere (validation)
};

// Plain options (config maps its keys onto them). SI units, radians.
struct RotorOptions {
  int n_blades = 4;
  double radius_m = 4.91;
  double root_offset_m = 0.0;    // eR: blade root (A_i origin, the flexible blade's start) from the shaft
  double root_cutout_m = 1.0;    // first aerodynamic station edge (>= root_offset_m, < radius)
  double chord_m = 0.27;
  double linear_twist_rad = 0.0;  // pretwist theta_tw (r/R - 0.75): zero at 0.75 R, nose up positive
  double omega_rad_s = 44.4;      // > 0; the direction is hub.rotation
  HubGeometry hub;                // hub position from the CG (body), shaft tilt, rotation direction
  double precone_rad = 0.0;
  int n_elements = 20;
  ElementSpacing spacing = ElementSpacing::EqualAnnuli;
  // Inertia-only points between root_offset_m and root_cutout_m (root_inertia.hpp; 0..50): the blade's mass there
  // enters eq 80 and the modal forcing as the modes hold it. 0 leaves it out (the element loads from the cut-out
  // only, as before 2026-12-18). A midpoint rule: with 4 points its error on a coned segment's centrifugal root
  // moment is 1.0 % of that moment (tests/rotor/test_root_inertia.cpp), 0.1 % of the Bo105's hover root flap moment.
  int root_inertia_points = 4;
  // Section inertia (uniform; replaced by the description's tables when blade_description is given).
  double mass_per_length_kg_m = 0.0;
  double polar_inertia_per_length_kg_m = 0.0;
  double cg_ahead_of_ea_m = 0.0;
  double quarter_chord_ahead_of_ea_m = 0.0;
  // Blade structure: the modes, or a description to solve (at omega_rad_s with 20 assumed functions),
  // or neither: rigid blades (modes_per_dof must then be all 0).
  std::optional<blade::BladeModes> blade_modes;
  std::optional<blade::BladeDescription> blade_description;
  std::array<int, 3> modes_per_dof = {6, 6, 6};  // indexed by blade::Dof; 0 drops the DOF
  std::array<double, 3> damping_ratio = {0.01, 0.01, 0.01};
  // Aerodynamics.
  aero::AirfoilData airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  // Shed-wake lags of L-B OFF by default: Peters-He (the default inflow) carries the shed wake, and the L-B
  // lags would count it a second time (paper section 2.4.3; docs/rotor.md "Decisions", the collective-ramp test
  // in tests/rotor/test_shed_wake_power.cpp). With InflowChoice::PrescribedUniform there is no wake model: set
  // lb.shed_wake_lag = true there to keep the 2-D shed wake.
  aero::LbOptions lb{aero::LbMode::Full, false};
  SectionLoadOptions section{};
  // Inflow.
  InflowChoice inflow = InflowChoice::PetersHe;
  inflow::PetersHeOptions peters_he{};
  // L-B's impulsive (non-circulatory) loads driven by the blade's motion only, not by the change of the wake's
  // induced flow (docs/rotor.md "Decisions"): in the finite-state airloads Peters-He rests on, the induced
  // inflow enters the circulatory lift alone (Peters, Karunamoorthy & Cao 1995: L = pi rho b^2 (h'' + U a' - b a
  // a'') + 2 pi rho U b (h' + U a + b (1/2 - a) a' - lambda_0)), the wake's own apparent mass being in the
  // Peters-He M. Stage 5 shifts each element's L-B angle history by the angle change the inflow change of this
  // frame makes. With the change in the impulsive terms instead (false), the 62- and 96-state wakes diverge
  // with the Bo105's elastic blades: an explicit added-mass loop between the high radial inflow states and
  // the impulsive lift.
  bool impulsive_excludes_wake_rate = true;
  double prescribed_inflow_ratio = 0.0;  // positive down through the disc, over Omega R
  // Where the frame's held blade lift is projected on the Peters-He harmonics: at the mid-frame azimuths
  // psi_i + Omega dt / 2 (true, the default), which is the held lift's time average over the frame while the blades
  // turn (up to sinc(m Omega dt / 2)), or at the blades' azimuths of t_n (false), where the m-th harmonic lags by
  // m Omega dt / 2 (10 deg for the 4th at 2 ms). Measured 2026-12-17 (tests/rotor/test_step_size.cpp), 2 ms against
  // 0.5 ms over a revolution at mu 0.3: rigid, quasi-steady, Peters-He Fz 53 -> 1.8 % of its range; the elastic
  // Bo105 Fz 95 -> 11 %, My 15 -> 4 %, Mx 9 -> 4 %, Mz 6 -> 2 %. The default since the seventh session, once its
  // three blockers were cleared: the 96-state wake takes two rotor steps per frame (steps_per_frame), the derivatives
  // refresh the wake's skew matrix every frame (analysis/derivatives.hpp: the moved trim put a u march across the
  // skew refresh tolerance), and the divergence tests' tumble is +37 % (the 150 kt trim's stick moved to 62.2 %).
  // docs/rotor.md, "Step size".
  bool inflow_forcing_mid_frame = true;
  // The blade lift that drives the wake over the frame, extrapolated to mid-frame: L_n + (L_n - L_{n-1}) / 2 per
  // element (in the rotating frame, before its projection at the mid-frame azimuth), in place of the lift of t_n held
  // over the frame. Holding it delays the lift-wake loop by half a frame, a first-order error that over-amplifies the
  // N_b/rev loads (docs/rotor.md, "Step size, decomposed by harmonic"); the extrapolation (Adams-Bashforth 2 on the
  // forcing) makes it second order. Explicit coupling only (the long-step scheme's implicit coupling ignores it).
  // Measured 2026-12-18, Bo105 elastic, theta1c 1.5, theta1s -5 deg, 2 ms against 0.5 ms (both with the option), max
  // over a revolution in % of the range, off -> on: mu 0.1 Fz 6.8 -> 2.0, Mx 18.7 -> 1.9, My 16.2 -> 2.2; mu 0.3 Fz
  // 9.4 -> 5.6, Mx 4.9 -> 3.1, My 4.9 -> 3.8, Fx 7.9 -> 8.5, Fy 13.6 -> 12.3 (tests/rotor/test_step_size.cpp, 1e).
  // On by default since the thirteenth session (2026-12-18), with the fast wake states held (next option): all
  // states extrapolated, the 62- and 96-state wakes diverged at 2 ms (docs/rotor.md, "The lift extrapolated to
  // mid-frame: the fast wake states held, on by default"). Config rotor_model.inflow_forcing_extrapolated; its state,
  // RotorState::lift_previous_N_m, is in the flight's state vector (flight/aircraft_frame_model.hpp).
  bool inflow_forcing_extrapolated = true;
  // With inflow_forcing_extrapolated: the wake states (r, j) with radial index j at most this one take the
  // extrapolated lift; the others keep the lift of t_n (projected at mid-frame as without the option). Why: the
  // fast high-j states of the 62- and 96-state wakes leave Adams-Bashforth 2's stability interval at 2 ms (all
  // states extrapolated: 62 states diverge in hover from rest at 0.51 s, at mu 0.3 at 0.12 s; j <= 7: 62 states at
  // mu 0.3 at 1.5 s; j <= 5: bounded at 33, 62 and 96 states, hover to mu 0.3; thirteenth session, docs/rotor.md).
  // 5 keeps radial shapes up to the fourth power of rbar; a value >= every j of the wake extrapolates them all.
  int inflow_forcing_extrapolated_max_radial_index = 5;
  // The blade lift's response to the wake's inflow taken implicitly over the step (inflow/implicit_lift_coupling.hpp;
  // Peters-He only): the per-element lift slope g = 1/2 rho c a Omega R |u_chordwise|, a = 2 pi / sqrt(1 - M^2) (M
  // capped at 0.9), the attached-flow estimate of -dL/dlambda. Off by default: at 2 ms the explicit loop is stable
  // (except the 96-state wake, which takes two steps) and this costs O(N_b N_e n^2) a step; for long steps (the paper's
  // 20 deg of azimuth) the explicit loop diverges (docs/rotor.md, "The 20 deg step").
  bool implicit_wake_coupling = false;
  // Rotor steps of more azimuth than this (Omega h, rad; h = dt_s / steps_per_frame, the rotor's own step) take the
  // long-step scheme whatever the two flags above say: RotorModel turns quasi_static_beyond_nyquist and
  // implicit_wake_coupling on in its options. Why 5.5 deg: on the Bo105 rotor the explicit scheme is bounded to 5.75
  // deg and diverges at 6 deg (docs/rotor.md, "Step size: two more measurements"); the long-step scheme is bounded from
  // 5 to 20 deg (docs/rotor.md, "The 20 deg step"). The 2 ms frame of the Bo105 (5.09 deg) stays explicit.
  // +infinity: never (the flags alone decide). Must be > 0.
  double long_step_threshold_rad = math::deg_to_rad(5.5);
  // The tension of the loads' radial components (centrifugal at the deflected positions, Coriolis of the elastic
  // velocities, aerodynamic), less the nominal centrifugal tension the modes hold, acts on the flap and lag modes
  // through the foreshortening (rotor/tension_stiffening.hpp): the modal equations then balance the radial loads
  // eq 80 sums with the deflected arms. Measured (Bo105 elastic, 6 modes per DOF, eq 79 against eq 80, max over a
  // revolution in % of the amplitude): hover flap 3.52 -> 0.44 %, mu 0.3 flap 10.0 -> 6.7 %, lag 4.13 -> 3.24 %;
  // hover lag 0.99 -> 1.47 % (docs/rotor.md, "The tension of the loads"). false: the nominal tension only.
  bool tension_from_loads = true;
  // Fuselage: the rotor-plane operator of the body under the rotor (null: an isolated rotor). Its grid must
  // be this rotor's (radius, hub position, shaft tilt, rotation direction; checked at set-up).
  std::shared_ptr<const panel::RotorPlaneOperator> fuselage;
  // Air and step.
  double density_kg_m3 = 1.225;
  double speed_of_sound_m_s = 340.3;
  double dt_s = 0.002;
  // The rotor's own steps per frame (1 to 16): rotor_step advances dt_s in this many equal steps, the modes' exact
  // transitions, L-B and Peters-He all built for and run at dt_s / steps_per_frame, and returns the loads of the
  // first (at t_n), as with one step. The body motion of step k is the frame's advanced by k h along its given
  // accelerations. Why more than one: the blade loads drive Peters-He explicitly, one step late, and with the
  // (M, P) = (8, 14) wake (96 states) that loop diverges at 2 ms in forward flight (mu 0.05-0.3, in 2-4 s; bounded
  // for 10 s at 1 ms; docs/rotor.md, "96 states: the rotor's own step"). 1 keeps the frame's arithmetic exactly.
  int steps_per_frame = 1;
  // Modes too fast for the rotor step (w h > 2) respond quasi-statically (ModalResponseOptions::
  // quasi_static_beyond_nyquist; off by default). The step holds such a mode's end load (w h > 1), so it gets the
  // static response to the loads of t_n, with a zero rate. With implicit_wake_coupling below, this makes every step
  // from 5 to 20 deg of azimuth bounded with the default shed-wake decision (docs/rotor.md, "The 20 deg step").
  bool quasi_static_beyond_nyquist = false;
};

// Constant data of the rotor, built once (allocates; throws InputError naming a bad number).
class RotorModel {
 public:
  explicit RotorModel(const RotorOptions& options);
  RotorModel(const RotorModel&) = delete;  // the LbBatch of a state points at lb_model
  RotorModel& operator=(const RotorModel&) = delete;

  // The options as the model runs them: those given, with the long-step scheme's two flags on when the rotor's step is
  // longer than long_step_threshold_rad of azimuth.
  const RotorOptions& options() const noexcept { return options_; }
  int n_blades() const noexcept { return options_.n_blades; }
  int n_elements() const noexcept { return options_.n_elements; }
  std::size_t size() const noexcept { return static_cast<std::size_t>(n_blades() * n_elements()); }

  RotorOptions options_;
  HubModel hub;
  BladeRootModel root;
  std::vector<ElementStation> stations;   // n_elements
  std::vector<double> r_m, width_m;       // element centres and widths (the quadrature)
  RootInertiaPoints root_inertia;         // the blade inboard of the cut-out: inertia only (eq 80 from eR)
  blade::ShapeTable flap, lag, torsion;   // sampled at r_m once (0 columns for a dropped DOF)
  Eigen::RowVectorXd tip_flap, tip_lag;   // shapes at R (multi-blade coordinates)
  ModalResponseModel modal;
  // Omega^2 sum_j w_j m_j phi_k(r_j) phi_l(r_j) of the lag modes: the in-plane centrifugal softening that the
  // modal frequencies already hold (blade/modal_analysis.hpp) and the exact kinematics' centripetal
  // acceleration brings into the projected inertial loads again; subtracted from Q_lag (stage 5).
  Eigen::MatrixXd lag_softening;
  // Per mode: 1 where the end load of the FOH step is extrapolated, 2 Q(t_n) - Q(t_n - h) (omega h <= 1), 0 where
  // it is held at Q(t_n) (omega h > 1). See stage 6 at the top of the file.
  Eigen::VectorXd end_load_extrapolation;
  // Per mode, the blade-root load (in the blade's pitched root frame C_i, about the root) of the elastic terms the
  // element loads leave out (stage 6, eq 80 complete): the D'Alembert load of the elastic acceleration per unit
  // modal acceleration (force and moment: flap along z, lag along -y, torsion about x) and the torsion propeller
  // moment per unit modal coordinate, -Omega^2 (I_theta - 2 I_zeta) theta_el, which the torsion frequencies hold
  // and eq 78's D'Alembert moment does not. Undeflected arms r - eR (the deflected arm changes them at second order).
  Eigen::VectorXd root_force_per_qddot, root_moment_per_qddot, root_moment_per_q;
  // Per element and per root inertia point: the nominal radial load m Omega^2 r w (N) whose sums are the tension the
  // modes hold (rotor/tension_stiffening.hpp; the same on every blade).
  std::vector<double> nominal_radial_load_N, root_nominal_radial_load_N;
  SectionModel sections;
  std::unique_ptr<ModalForcing> forcing;
  aero::LbModel lb_model;
  std::optional<inflow::PetersHeModel> peters_he;
  // Per wake state (cosine, sine sets): 1 where the extrapolated lift drives it, 0 where the held lift does
  // (RotorOptions::inflow_forcing_extrapolated_max_radial_index); all_wake_states_extrapolated when no state is held.
  Eigen::VectorXd wake_forcing_extrapolated_c, wake_forcing_extrapolated_s;
  bool all_wake_states_extrapolated = true;
  // Per element: the operator's radial station at the element's radius (exact grid lookup), or -1 where
  // the element lies between stations (radial interpolation). Empty without a fuselage.
  std::vector<int> fuselage_radial_index;
  bool fuselage_row_lookup = false;  // index j == j for every element: a blade's lookups in one call (induced_velocity_row)
};

// A flight's rotor state: a plain value (copy to save, assign to restore: same continuation bit for bit).
struct RotorState {
  double psi_rad = 0.0;            // azimuth of blade 0 from x_O, in the direction of rotation
  ModalState modal;                // q, q_dot: n_modes x n_blades
  Eigen::MatrixXd Q_previous;      // generalised forces of the last step (the FOH end-load extrapolation)
  bool has_Q_previous = false;
  aero::LbBatch lb;                // the L-B state of every element (a value by its copy contract)
  inflow::PetersHeState peters_he; // empty for the prescribed inflow
  Eigen::MatrixXd lambda_previous; // the wake's inflow ratio at every element last frame (n_elements x n_blades)
  bool has_lambda_previous = false;
  Eigen::MatrixXd lift_previous_N_m;  // the elements' lift per span of the last frame (n_elements x n_blades)
  bool has_lift_previous = false;
};

// Undeflected blades at rest at psi = 0, L-B at zero state, Peters-He with no circulation.
RotorState make_rotor_state(const RotorModel& model);

// Scratch of a step (allocated once), and the caller's fuselage input.
struct RotorWorkspace {
  explicit RotorWorkspace(const RotorModel& model);
  // Velocity induced by the fuselage at every element, body axes, m/s (see the top of the file).
  ElementVectorStore fuselage_induced_body_m_s;
  panel::FuselageOnset fuselage_onset;  // the operator's onset of the last step
  std::vector<double> tension_scratch;  // 2 (elements + root points): the tension term's dT and weights
  // Diagnostics of the last step (also scratch).
  ElementVectorStore r_p_O_m;  // element positions from the hub centre, computational O
  std::vector<double> psi_blade_rad;
  std::vector<BladeFrame> frames;
  std::vector<Eigen::Matrix3d> R_A_from_O;  // per blade (A_i of eq 57, with the collective)
  std::vector<Eigen::Matrix3d> R_b_from_A;
  Eigen::MatrixXd deflection;  // n_elements x 6: one blade's elastic deflections and rates (stage 2)
  Eigen::MatrixXd kinematics;  // n_elements x 20: one blade's element kinematics (stage 3), by columns
  ElementVectorStore u_air_b, a_p_b, r_p_A, df_A, dm_A;
  std::vector<double> pitch_rate_rad_s, theta_ddot_rad_s2;
  SectionWorkspace sections;
  Eigen::MatrixXd Q, Q_end;           // n_modes x n_blades
  Eigen::MatrixXd q_ddot;             // modal accelerations at t_n (stage 6)
  Eigen::MatrixXd lift_N_m;           // n_elements x n_blades
  Eigen::MatrixXd lift_extrapolated_N_m;  // the same at mid-frame (RotorOptions::inflow_forcing_extrapolated)
  Eigen::VectorXd tau_held_c, tau_held_s;  // the wake's forcing from the held lift (the states it still drives)
  Eigen::MatrixXd lambda_elements;    // n_elements x n_blades
  std::vector<double> alpha_wake_shift_rad;  // per element: the angle change of this frame's inflow change
  Eigen::VectorXd azimuth_rad;        // n_blades
  std::vector<BladeRootLoads> root_A;
  std::vector<double> flap_rad, lag_rad;  // equivalent tip angles per blade at t_n (eq 61 at R)
  std::vector<double> flap_rate_rad_s;    // their flap rates (from the modal rates)
  std::optional<inflow::PetersHeWorkspace> peters_he;
  RootInertiaWorkspace root_inertia;      // the inertia-only points' scratch (stages 2-5)
};

struct RotorInputs {
  BodyMotion body;
  double theta0_rad = 0.0, theta1c_rad = 0.0, theta1s_rad = 0.0;
  Eigen::Vector3d wind_body_m_s = Eigen::Vector3d::Zero();  // air velocity over the ground, body axes
};

struct RotorOutputs {
  BodyLoads body;                 // force and moment on the body, body axes, about the CG
  Eigen::Vector3d force_on_hub_O_N = Eigen::Vector3d::Zero();   // true O (x aft, z up the shaft)
  Eigen::Vector3d moment_on_hub_O_N_m = Eigen::Vector3d::Zero();
  RotorPerformance performance{};  // thrust (up the shaft), torque, power
  MultiBlade flap{}, lag{};        // equivalent tip angles (eq 61 at R), rad, eqs 48-50
  double lambda_mean = 0.0;        // mean inflow ratio used this step (Peters-He lambda_m, or prescribed)
  // Time derivatives of the multi-blade flap coordinates beta1c, beta1s (rad/s) at t_n, from the modal
  // rates: what eqs 17-18 of the wake distortion take (over Omega).
  double flap_1c_rate_rad_s = 0.0, flap_1s_rate_rad_s = 0.0;
};

// One frame (see the top of the file). dt_s must equal options.dt_s. Allocates nothing.
RotorOutputs rotor_step(const RotorModel& model, const RotorInputs& in, double dt_s, RotorState& state,
                        RotorWorkspace& ws);

}  // namespace rotorsim::rotor
