// The free-flight trim (analysis/aircraft_trim.hpp) of the Bo105 of tests/support/bo105_aircraft.hpp (6-state
// inflow, 4 x 20 elements, 6 modes per DOF, NACA 0012 full L-B, 2 ms).
//  - The body velocity and rates of a condition, checked through the rigid body's own rotation matrix and Euler
//    kinematics (aircraft/rigid_body.hpp), not the trim's closed form.
//  - Hover, 40 and 80 kt level flight (a sweep, each point from the previous one): converged, and two checks the
//    trim does not make itself: (a) the test's own march at the trimmed point (aircraft_loads_frame in a plain
//    loop, the rates averaged over whole revolutions) gives accelerations near zero; (b) the aircraft flown freely
//    by aircraft_step for 1 s from the trim keeps its body rates within the 0.5 deg/s and its velocity.
//  - The hover trim beside NASA CR-3144 case 29 (a model output of another program: REPORTED, not asserted).
//  - An unreachable condition is an InputError in bounded time; bad input names the field.
#include "bo105_aircraft.hpp"
#include "input_error_of.hpp"

#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <cstdlib>
#include <string>
#include <vector>

namespace rotorsim::analysis {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;
constexpr double kKnot = 0.514444;  // m/s

// The earth-axes velocity of a body state through the rigid body's rotation matrix (not the trim's closed form).
Eigen::Vector3d earth_velocity(const aircraft::RigidBodyState& s) {
  return aircraft::body_from_earth(s.euler_rad).transpose() * s.uvw_m_s;
}

TEST(AircraftTrimCondition, BodyVelocityAndRatesFromTheCondition) {
  // Level flight, wings level, no sideslip, Theta = 0: the velocity is all along x (u = V), exactly.
  const aircraft::RigidBodyState level = trim_body_state({30.0, 0.0, 0.0, 0.0}, 0.0, 0.0);
  std::printf("level, Theta = Phi = 0: uvw (%.15g, %.3g, %.3g) m/s against (30, 0, 0)\n", level.uvw_m_s.x(),
              level.uvw_m_s.y(), level.uvw_m_s.z());
  EXPECT_NEAR(level.uvw_m_s.x(), 30.0, 1e-14);
  EXPECT_NEAR(level.uvw_m_s.y(), 0.0, 1e-14);
  EXPECT_NEAR(level.uvw_m_s.z(), 0.0, 1e-14);
  // Level flight nose-down 5 deg: alpha = Theta - gamma = -5 deg, w = V sin(-5 deg) < 0 (by hand).
  const aircraft::RigidBodyState nose_down = trim_body_state({30.0, 0.0, 0.0, 0.0}, deg_to_rad(-5.0), 0.0);
  std::printf("level, Theta = -5 deg: w %.12f m/s against 30 sin(-5 deg) = %.12f\n", nose_down.uvw_m_s.z(),
              30.0 * std::sin(deg_to_rad(-5.0)));
  EXPECT_NEAR(nose_down.uvw_m_s.z(), 30.0 * std::sin(deg_to_rad(-5.0)), 1e-12);
  // A 5 deg climb at Theta = 0: the air comes from above the nose, w = -V sin(gamma) < 0 (z down); u = V cos gamma.
  const aircraft::RigidBodyState climb = trim_body_state({30.0, deg_to_rad(5.0), 0.0, 0.0}, 0.0, 0.0);
  std::printf("climb 5 deg, Theta = 0: u %.12f w %.12f m/s against %.12f, %.12f; earth down velocity %.12f (climbing: < 0)\n",
              climb.uvw_m_s.x(), climb.uvw_m_s.z(), 30.0 * std::cos(deg_to_rad(5.0)), -30.0 * std::sin(deg_to_rad(5.0)),
              earth_velocity(climb).z());
  EXPECT_NEAR(climb.uvw_m_s.x(), 30.0 * std::cos(deg_to_rad(5.0)), 1e-12);
  EXPECT_NEAR(climb.uvw_m_s.z(), -30.0 * std::sin(deg_to_rad(5.0)), 1e-12);
  EXPECT_LT(earth_velocity(climb).z(), 0.0);

  // Random conditions and attitudes: through R^T (rigid_body.hpp) the earth velocity has the speed V, the down
  // component -V sin(gamma), and the body velocity the sideslip sin(beta) = v / V; the steady-turn rates put
  // through the Euler kinematics of eqs 45-47 (rigid_body_rates) give Phi_dot = Theta_dot = 0, Psi_dot = turn rate.
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> angle(-0.35, 0.35), speed(1.0, 80.0), rate(-0.3, 0.3);
  double worst_speed = 0, worst_down = 0, worst_beta = 0, worst_rates = 0;
  const aircraft::RigidBodyModel body = aircraft::make_rigid_body_model({2200.0, 1433.0, 4973.0, 4099.0, 660.0});
  for (int i = 0; i < 200; ++i) {
    const FlightCondition c{speed(rng), angle(rng), angle(rng), rate(rng)};
    const aircraft::RigidBodyState s = trim_body_state(c, angle(rng), angle(rng));
    const Eigen::Vector3d ve = earth_velocity(s);
    worst_speed = std::max(worst_speed, std::abs(ve.norm() - c.airspeed_m_s) / c.airspeed_m_s);
    worst_down = std::max(worst_down, std::abs(ve.z() + c.airspeed_m_s * std::sin(c.flight_path_rad)) / c.airspeed_m_s);
    worst_beta = std::max(worst_beta, std::abs(s.uvw_m_s.y() / c.airspeed_m_s - std::sin(c.sideslip_rad)));
    const aircraft::RigidBodyRates d = aircraft::rigid_body_rates(body, s, {});
    worst_rates = std::max({worst_rates, std::abs(d.euler_dot_rad_s.x()), std::abs(d.euler_dot_rad_s.y()),
                            std::abs(d.euler_dot_rad_s.z() - c.turn_rate_rad_s)});
  }
  std::printf("200 random conditions (|gamma|, |beta|, |Theta|, |Phi| < 20 deg): worst |V_earth| / V - 1 %.1e, down "
              "velocity error / V %.1e, sin beta error %.1e, Euler-rate error %.1e rad/s (tol 1e-12 each, round-off)\n",
              worst_speed, worst_down, worst_beta, worst_rates);
  EXPECT_LT(worst_speed, 1e-12);
  EXPECT_LT(worst_down, 1e-12);
  EXPECT_LT(worst_beta, 1e-12);
  EXPECT_LT(worst_rates, 1e-12);
}

// The Bo105 with a whole number of frames per revolution, 71 (dt = 2 pi / (71 Omega) = 1.9931 ms instead of
// 2 ms): at 70.76 frames the discrete rotor is only quasi-periodic (docs/analysis.md, the march) and at 40 kt its
// per-revolution flapping sample never settled below 1e-4 rad, which scattered the roll acceleration by 5e-3
// a_ref from march to march (measured); at 71 frames it settles below 1e-5 rad and the scatter is 1e-4.
aircraft::AircraftOptions trim_options() {
  aircraft::AircraftOptions o = test::bo105_aircraft_options();
  o.main_rotor.dt_s = 2.0 * M_PI / (o.main_rotor.omega_rad_s * 71.0);
  return o;
}

// Records the sweep's progress calls and the trimmed state of each point.
struct Recorder final : TrimProgress {
  std::vector<std::size_t> seen;
  std::vector<aircraft::AircraftState> states;
  void trimmed(std::size_t index, std::size_t count, const AircraftTrimResult& r, const aircraft::AircraftState& st) override {
    seen.push_back(index);
    states.push_back(st);
    std::printf("  progress %zu/%zu: V = %.2f m/s, %d iterations\n", index + 1, count, r.condition.airspeed_m_s,
                r.iterations);
  }
};

// The test's own march at a trimmed point: aircraft_loads_frame in a plain loop at the trim's frozen body state,
// settled over `settle` revolutions, then the rates averaged over `average` revolutions of whole frames (the
// simple mean; its ripple error is up to half a frame of the N_b/rev ripple over the window, rotor_march.hpp).
struct OwnMarch {
  Eigen::Vector3d uvw_dot = Eigen::Vector3d::Zero(), pqr_dot = Eigen::Vector3d::Zero();
};
OwnMarch own_march(const aircraft::AircraftModel& m, const AircraftTrimResult& r, aircraft::AircraftState st,
                   int settle, int average) {
  aircraft::AircraftWorkspace ws(m);
  st.body = r.body;
  st.last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const double frames_per_rev = 2.0 * M_PI / (m.rotor->options().omega_rad_s * m.dt_s());
  const long n_settle = std::lround(settle * frames_per_rev), n_average = std::lround(average * frames_per_rev);
  OwnMarch o;
  for (long n = 0; n < n_settle + n_average; ++n) {
    const aircraft::AircraftOutputs out = aircraft::aircraft_loads_frame(m, r.point.controls, Eigen::Vector3d::Zero(),
                                                                         m.dt_s(), st, ws);
    if (n >= n_settle) {
      o.uvw_dot += out.rates.uvw_dot_m_s2 / static_cast<double>(n_average);
      o.pqr_dot += out.rates.pqr_dot_rad_s2 / static_cast<double>(n_average);
    }
  }
  return o;
}

Eigen::Matrix<double, 6, 1> vector_of(const AircraftTrimPoint& p) {
  Eigen::Matrix<double, 6, 1> v;
  v << p.controls.collective_pct, p.controls.longitudinal_pct, p.controls.lateral_pct, p.controls.pedal_pct, p.pitch_rad,
      p.roll_rad;
  return v;
}

void print_trim(const char* label, const AircraftTrimResult& r) {
  const aircraft::PilotControls& k = r.point.controls;
  std::printf("%s: V %.2f m/s (%.0f kt): converged %s in %d iterations, %d marches, %ld frames\n", label,
              r.condition.airspeed_m_s, r.condition.airspeed_m_s / kKnot, r.converged ? "yes" : "NO", r.iterations,
              r.residual_evaluations, r.frames);
  std::printf("  controls: collective %.2f %% (theta0 %.3f deg), longitudinal %.2f %% (theta1s %.3f deg), lateral %.2f %% "
              "(theta1c %.3f deg), pedal %.2f %% (tail collective %.3f deg); pitch %.3f deg, roll %.3f deg\n",
              k.collective_pct, rad_to_deg(r.theta0_rad), k.longitudinal_pct, rad_to_deg(r.theta1s_rad), k.lateral_pct,
              rad_to_deg(r.theta1c_rad), k.pedal_pct, rad_to_deg(r.tail_collective_rad), rad_to_deg(r.point.pitch_rad),
              rad_to_deg(r.point.roll_rad));
  const RevolutionAverages& a = r.march.rotor.averages;
  std::printf("  residuals (u,v,w_dot / g; p,q,r_dot / %.3f rad/s^2) %.1e %.1e %.1e %.1e %.1e %.1e (tol 1e-3); periodicity "
              "%.1e rad after %d revolutions; thrust %.0f N (weight %.0f N), power %.1f kW, tail thrust %.0f N, beta1c "
              "%.3f beta1s %.3f deg\n",
              r.angular_reference_rad_s2, r.residual(0), r.residual(1), r.residual(2), r.residual(3), r.residual(4),
              r.residual(5), r.march.rotor.periodicity_error_rad, r.march.rotor.revolutions, a.thrust_N,
              2200.0 * 9.80665, 1e-3 * a.power_W, r.march.tail_rotor_thrust_N, rad_to_deg(a.flap.cos1),
              rad_to_deg(a.flap.sin1));
}

// The test's own residuals at the trimmed point: the plain march above, not the trim's (rotor_march.hpp's window).
// Tolerance 2e-3: the trim's 1e-3 (which its own march meets) plus the plain mean's ripple and the march-to-march
// scatter at 71 frames per revolution (1e-4, measured; trim_options).
void check_own_march(const aircraft::AircraftModel& m, const AircraftTrimResult& r, const aircraft::AircraftState& trimmed) {
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.residual.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_TRUE(r.march.rotor.periodic);
  const OwnMarch own = own_march(m, r, trimmed, 4, 8);
  const double g = 9.80665, a_ref = r.angular_reference_rad_s2;
  const double e_trans = own.uvw_dot.cwiseAbs().maxCoeff() / g, e_ang = own.pqr_dot.cwiseAbs().maxCoeff() / a_ref;
  std::printf("  own march (4 + 8 revolutions, plain mean): u,v,w_dot %.5f %.5f %.5f m/s^2 (max %.1e g), p,q,r_dot "
              "%.5f %.5f %.5f rad/s^2 (max %.1e a_ref); tol 2e-3 each\n",
              own.uvw_dot.x(), own.uvw_dot.y(), own.uvw_dot.z(), e_trans, own.pqr_dot.x(), own.pqr_dot.y(), own.pqr_dot.z(),
              e_ang);
  EXPECT_LT(e_trans, 2e-3);
  EXPECT_LT(e_ang, 2e-3);
}

// NASA CR-3144 case 29 (shared/reference/bo105_helisim.yaml cr3144_hover_trim_case29: 2096 kg, sea level): a
// model output of another program (Boeing-Vertol Y-92) for a heavier-bladed real Bo105, compared only in print.
void report_cr3144(const AircraftTrimResult& h) {
  struct Row {
    const char* name;
    double ours_deg, cr3144_deg;
  };
  const Row rows[] = {{"collective theta0", rad_to_deg(h.theta0_rad), 14.32},
                      {"longitudinal cyclic theta1s (CR-3144 B1S)", rad_to_deg(h.theta1s_rad), -0.42},
                      {"lateral cyclic theta1c (CR-3144 A1S)", rad_to_deg(h.theta1c_rad), -0.33},
                      {"tail collective", rad_to_deg(h.tail_collective_rad), 10.17},
                      {"pitch attitude", rad_to_deg(h.point.pitch_rad), 2.64},
                      {"roll attitude", rad_to_deg(h.point.roll_rad), -2.97}};
  std::printf("hover trim beside NASA CR-3144 case 29 (2096 kg; ours 2200 kg; reported, not asserted: another "
              "program's output, our blade an estimate):\n");
  for (const Row& r : rows)
    std::printf("  %-42s ours %8.3f deg  CR-3144 %8.3f deg  difference %+8.3f deg\n", r.name, r.ours_deg, r.cr3144_deg,
                r.ours_deg - r.cr3144_deg);
}

// Hover, 40 and 80 kt level flight in one sweep (each from the previous trim, its state continued), each point
// converged and checked by the test's own march; the hover point beside CR-3144; the trimmed longitudinal cyclic
// against speed (printed for the rigging question of docs/aircraft.md); then the warm start: trimming 80 kt again
// from its own trimmed state is one march (KINSOL accepts the initial guess) with the point unchanged.
TEST(AircraftTrim, HoverFortyAndEightyKnotsSweep) {
  const aircraft::AircraftModel m(trim_options());
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, {});
  aircraft::AircraftWorkspace ws(m);
  const AircraftTrimOptions opt;
  Recorder progress;
  const std::vector<double> speeds = {0.0, 40.0 * kKnot, 80.0 * kKnot};
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<AircraftTrimResult> sweep = trim_aircraft_sweep(m, {}, speeds, opt, {}, st, ws, &progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(sweep.size(), 3u);
  ASSERT_EQ(progress.states.size(), 3u);
  EXPECT_EQ(progress.seen, (std::vector<std::size_t>{0, 1, 2}));
  std::printf("sweep of 3 points from a cold rotor: %.2f s wall, %ld frames\n", seconds,
              sweep[0].frames + sweep[1].frames + sweep[2].frames);
  const char* labels[3] = {"hover", "40 kt", "80 kt"};
  for (int i = 0; i < 3; ++i) {
    print_trim(labels[i], sweep[i]);
    check_own_march(m, sweep[i], progress.states[static_cast<std::size_t>(i)]);
  }
  report_cr3144(sweep[0]);
  std::printf("trimmed longitudinal cyclic vs speed (forward flight needs the disc tilted forward):");
  for (int i = 0; i < 3; ++i)
    std::printf(" %.0f kt: %.2f %% (theta1s %.3f deg);", speeds[i] / kKnot, sweep[i].point.controls.longitudinal_pct,
                rad_to_deg(sweep[i].theta1s_rad));
  std::printf("\n");

  const AircraftTrimResult again = trim_aircraft(m, sweep[2].condition, opt, sweep[2].point, st, ws);
  const Eigen::Matrix<double, 6, 1> moved = (vector_of(again.point) - vector_of(sweep[2].point)).cwiseAbs();
  const double moved_pct = moved.head<4>().maxCoeff(), moved_deg = rad_to_deg(moved.tail<2>().maxCoeff());
  std::printf("warm start: 80 kt again from its trimmed state: %d iterations, %d marches, %ld frames (the first trim: %ld; "
              "its last march %d revolutions); the point moved by %g %% and %g deg (expected 0: the guess "
              "accepted)\n",
              again.iterations, again.residual_evaluations, again.frames, sweep[2].frames, again.march.rotor.revolutions,
              moved_pct, moved_deg);
  // The trim accepts a guess whose first march meets half the tolerance: one march, of min_revolutions (the
  // state continued: no wake restarted), and the point unchanged.
  EXPECT_TRUE(again.converged);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(again.residual_evaluations, 1);
  EXPECT_EQ(again.march.rotor.revolutions, opt.march.min_revolutions);
  EXPECT_EQ(moved_pct, 0.0);
  EXPECT_EQ(moved_deg, 0.0);
}

// A climbing, sideslipping turn at 60 kt (gamma 3 deg, beta 2 deg, 0.05 rad/s to starboard) from a cold rotor:
// the condition's velocity and rates enter the residual (the turn's p, q, r and the gravity of the attitudes);
// converged, and the test's own march at the trimmed point is near zero. The roll attitude is printed beside the
// coordinated-turn bank atan(V Psi_dot / g) (not asserted: the level-flight roll of the tail rotor, sideslip and the
// rotor's own trim roll enter too).
TEST(AircraftTrim, ClimbingSideslippingTurnAtSixtyKnots) {
  const aircraft::AircraftModel m(trim_options());
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, {});
  aircraft::AircraftWorkspace ws(m);
  const FlightCondition c{60.0 * kKnot, deg_to_rad(3.0), deg_to_rad(2.0), 0.05};
  const auto t0 = std::chrono::steady_clock::now();
  const AircraftTrimResult r = trim_aircraft(m, c, {}, {}, st, ws);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_trim("climbing turn", r);
  std::printf("  %.2f s wall; roll %.2f deg, the coordinated-turn bank atan(V Psi_dot / g) = %.2f deg; body rates p q r "
              "%.4f %.4f %.4f rad/s\n", seconds, rad_to_deg(r.point.roll_rad),
              rad_to_deg(std::atan(c.airspeed_m_s * c.turn_rate_rad_s / 9.80665)), r.body.pqr_rad_s.x(),
              r.body.pqr_rad_s.y(), r.body.pqr_rad_s.z());
  check_own_march(m, r, st);
  const Eigen::Vector3d ve = earth_velocity(r.body);
  std::printf("  trimmed body state through R^T: climb angle %.6f deg (3), sideslip %.6f deg (2)\n",
              rad_to_deg(std::asin(-ve.z() / ve.norm())), rad_to_deg(std::asin(r.body.uvw_m_s.y() / r.body.uvw_m_s.norm())));
  EXPECT_NEAR(std::asin(-ve.z() / ve.norm()), c.flight_path_rad, 1e-12);
  EXPECT_NEAR(std::asin(r.body.uvw_m_s.y() / r.body.uvw_m_s.norm()), c.sideslip_rad, 1e-12);
}

// The equilibrium check (item 7, the paper's Fig. 17 remark): from the hover trim the free aircraft
// (aircraft_step) holds p, q, r within 0.5 deg/s for the first second, and its velocity within 0.1 m/s (the
// trim's 1e-3 g over 1 s is 1 cm/s; 0.5 deg/s of attitude drift over 1 s tilts gravity by 0.25 deg, 4 cm/s more).
// It failed (disabled) until the rotor's hub loads took the blades' elastic inertia and the loads were projected
// in C_i (2026-12-17): the hub moment then grew WITH the body's roll and pitch rates (+514 N m for 0.01 rad/s) and
// the rates e-folded in about 70 ms; since the fix it holds (0.003 deg/s over 1 s).
TEST(AircraftTrim, FreeFlightOneSecondFromTheHoverTrim) {
  const aircraft::AircraftModel m(trim_options());
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, {});
  aircraft::AircraftWorkspace ws(m);
  const AircraftTrimResult r = trim_aircraft(m, {}, {}, {}, st, ws);
  ASSERT_TRUE(r.converged);
  const aircraft::RigidBodyState start = st.body;
  double max_rate = 0.0, max_dv = 0.0, t_exceeded = -1.0;
  const int frames = static_cast<int>(std::lround(1.0 / m.dt_s()));
  for (int n = 0; n < frames; ++n) {
    aircraft::aircraft_step(m, r.point.controls, Eigen::Vector3d::Zero(), m.dt_s(), st, ws);
    max_rate = std::max(max_rate, (st.body.pqr_rad_s - start.pqr_rad_s).cwiseAbs().maxCoeff());
    max_dv = std::max(max_dv, (st.body.uvw_m_s - start.uvw_m_s).norm());
    if (t_exceeded < 0.0 && rad_to_deg(max_rate) > 0.5) t_exceeded = (n + 1) * m.dt_s();
  }
  std::printf("free flight 1 s from the hover trim: largest body-rate change %.3f deg/s (tol 0.5, the issue's; exceeded "
              "at t = %.3f s, -1 = never), largest velocity change %.4f m/s (tol 0.1)\n", rad_to_deg(max_rate),
              t_exceeded, max_dv);
  EXPECT_LT(rad_to_deg(max_rate), 0.5);
  EXPECT_LT(max_dv, 0.1);
}

// 200 m/s (389 kt, mu 0.92) is beyond the aircraft: an InputError with the point of the sweep, the condition, the
// last iterate and the residuals, in bounded time (at most max_residual_evaluations marches of at most max_revolutions).
TEST(AircraftTrim, UnreachableSpeedIsAnInputErrorWithTheResiduals) {
  const aircraft::AircraftModel m(trim_options());
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, {});
  aircraft::AircraftWorkspace ws(m);
  AircraftTrimOptions opt;
  opt.max_residual_evaluations = 40;
  opt.march.max_revolutions = 40;
  const auto t0 = std::chrono::steady_clock::now();
  // Through the sweep helper, which prefixes the point to trim_aircraft's message.
  const std::string msg =
      test::input_error_message([&] { trim_aircraft_sweep(m, {}, {200.0}, opt, {}, st, ws); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("unreachable 200 m/s: InputError after %.2f s wall (bound: 40 marches of at most 40 + 3 revolutions)\n",
              seconds);
  ASSERT_FALSE(msg.empty());
  EXPECT_NE(msg.find("point 1 of 1 (V = 200 m/s)"), std::string::npos);
  EXPECT_NE(msg.find("not trimmed at V = 200 m/s"), std::string::npos);
  EXPECT_NE(msg.find("Last iterate: collective"), std::string::npos);
  EXPECT_NE(msg.find("residuals"), std::string::npos);
  EXPECT_NE(msg.find("Solver:"), std::string::npos);
}

TEST(AircraftTrim, BadInputNamesTheField) {
  const aircraft::AircraftModel m(trim_options());
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, {});
  aircraft::AircraftWorkspace ws(m);
  const auto expect_named = [&](const FlightCondition& c, const AircraftTrimOptions& o, const AircraftTrimPoint& g,
                                const char* field) {
    const std::string msg = test::input_error_message([&] { trim_aircraft(m, c, o, g, st, ws); });
    EXPECT_NE(msg.find(field), std::string::npos) << "expected the message to name " << field;
  };
  const AircraftTrimOptions o;
  const AircraftTrimPoint g;
  expect_named({-1.0, 0, 0, 0}, o, g, "airspeed_m_s");
  expect_named({std::nan(""), 0, 0, 0}, o, g, "airspeed_m_s");
  expect_named({10.0, deg_to_rad(90.0), 0, 0}, o, g, "flight_path_rad");
  expect_named({10.0, 0, deg_to_rad(-95.0), 0}, o, g, "sideslip_rad");
  expect_named({10.0, 0, 0, INFINITY}, o, g, "turn_rate_rad_s");
  AircraftTrimOptions bad = o;
  bad.relative_tolerance = 0.0;
  expect_named({}, bad, g, "relative_tolerance");
  bad = o;
  bad.max_iterations = 0;
  expect_named({}, bad, g, "max_iterations");
  bad = o;
  bad.jacobian_step_pct = -1.0;
  expect_named({}, bad, g, "jacobian_step_pct");
  bad = o;
  bad.angular_reference_rad_s2 = -2.0;
  expect_named({}, bad, g, "angular_reference_rad_s2");
  bad = o;
  bad.march.periodicity_tolerance_rad = 0.0;
  expect_named({}, bad, g, "periodicity_tolerance_rad");
  AircraftTrimPoint gb = g;
  gb.controls.pedal_pct = 101.0;
  expect_named({}, o, gb, "guess pedal");
  gb = g;
  gb.pitch_rad = std::nan("");
  expect_named({}, o, gb, "guess pitch_rad");
  const std::string sweep_msg =
      test::input_error_message([&] { trim_aircraft_sweep(m, {}, {0.0, -3.0}, o, g, st, ws); });
  EXPECT_NE(sweep_msg.find("airspeeds_m_s[1]"), std::string::npos);
  EXPECT_THROW(trim_body_state({10.0, 0, 0, 0}, std::nan(""), 0.0), InputError);
}

}  // namespace
}  // namespace rotorsim::analysis
