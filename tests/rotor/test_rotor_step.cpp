// The assembled rotor step (rotor_model.hpp) against independent truth: the blade-element closed form of
// hover thrust (stiff blades, prescribed uniform inflow), momentum theory with Peters-He in the loop, the
// mirror image of the rotor, and the step's contract (no allocation, bit-identical reruns, state copies).
#include "bo105_rotor.hpp"
#include "alloc_counter.hpp"
#include "blade_element_reference.hpp"

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstring>

namespace rotorsim::rotor {
namespace {

using math::kPi;

// A Bo105-sized rigid rotor: flat-plate aerofoil (lift slope 2 pi, cd = 0), quasi-steady L-B, Mach ~ 0.
RotorOptions stiff_hover_options(double theta_tw_rad, double lambda) {
  RotorOptions o;
  o.n_blades = 4;
  o.radius_m = 4.9;
  o.root_offset_m = 0.3;  // a root offset, so the hub moment's r_A x F is exercised
  o.root_cutout_m = 0.2 * 4.9;
  o.chord_m = 0.27;
  o.linear_twist_rad = theta_tw_rad;
  o.omega_rad_s = 44.4;
  o.n_elements = 20;
  o.mass_per_length_kg_m = 6.0;  // inertia present: a rigid blade's centrifugal load is radial, no thrust
  o.polar_inertia_per_length_kg_m = 0.01;
  o.modes_per_dof = {0, 0, 0};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = {aero::LbMode::QuasiSteady, true};
  o.inflow = InflowChoice::PrescribedUniform;
  o.prescribed_inflow_ratio = lambda;
  o.speed_of_sound_m_s = 1e9;  // incompressible, as the closed form
  return o;
}

struct Mean {
  double thrust_N = 0.0, torque_N_m = 0.0;
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero(), moment_body = Eigen::Vector3d::Zero();
};

// Runs `settle` frames, then averages over `average` frames.
Mean run(const RotorModel& m, const RotorInputs& in, RotorState& st, RotorWorkspace& ws, int settle, int average) {
  for (int n = 0; n < settle; ++n) rotor_step(m, in, m.options().dt_s, st, ws);
  Mean mean;
  for (int n = 0; n < average; ++n) {
    const RotorOutputs out = rotor_step(m, in, m.options().dt_s, st, ws);
    mean.thrust_N += out.performance.thrust_N / average;
    mean.torque_N_m += out.performance.torque_N_m / average;
    mean.force_body += out.body.force_N / average;
    mean.moment_body += out.body.moment_about_cg_N_m / average;
  }
  return mean;
}

int frames_per_rev(const RotorModel& m) {
  return static_cast<int>(std::lround(2.0 * kPi / (m.options().omega_rad_s * m.options().dt_s)));
}

// The blade-element reference (blade_element_reference.hpp), evaluated at the rotor's stations: not the
// code path of the step.
double thrust_per_span(double x, double theta, double lambda, double rho, double chord, double omega_R) {
  return reference::hover_element_loads(x, theta, lambda, rho, chord, omega_R).thrust_N_per_m;
}
double drag_per_span(double x, double theta, double lambda, double rho, double chord, double omega_R) {
  return reference::hover_element_loads(x, theta, lambda, rho, chord, omega_R).drag_N_per_m;
}

// 1. Stiff blades, uniform inflow, hover. The blade-element closed form with root cut-out e = r0/R and
// linear twist theta = theta_75 + theta_tw (x - 0.75): dC_T = (sigma a / 2) (theta x^2 - lambda x) dx on
// [e, 1] (small angles, uniform inflow, no tip loss), so
//   C_T = (sigma a / 2) [theta_75 (1 - e^3)/3 + theta_tw ((1 - e^4)/4 - 0.75 (1 - e^3)/3) - lambda (1 - e^2)/2],
// a = 2 pi, sigma = N c / (pi R). lambda is hover's momentum value for that thrust, lambda = sqrt(C_T / 2),
// found by fixed-point iteration on the closed form (so the flow angles are those of a real hover).
// Checks: (a) the step's mean thrust against the exact blade-element integrand summed at the rotor's own
// stations and widths (tolerance 1e-5: the flat plate is tabulated on a 0.25 deg grid, the section
// test's 3e-6, with margin for the twist); (b) against the small-angle closed form, the 1 %.
TEST(RotorStepHover, StiffRotorMeanThrustMatchesTheBladeElementClosedForm) {
  for (const double theta_tw_deg : {0.0, -8.0})
    for (const double theta_deg : {4.0, 8.0}) {
      const double theta75 = math::deg_to_rad(theta_deg), theta_tw = math::deg_to_rad(theta_tw_deg);
      const double R = 4.9, e = 0.2, sigma = 4 * 0.27 / (kPi * R), a = 2.0 * kPi, omega_R = 44.4 * R;
      auto closed_form = [&](double lambda) {
        return 0.5 * sigma * a *
               (theta75 * (1 - e * e * e) / 3.0 + theta_tw * ((1 - e * e * e * e) / 4.0 - 0.75 * (1 - e * e * e) / 3.0) -
                lambda * (1 - e * e) / 2.0);
      };
      double lambda = 0.03;
      for (int it = 0; it < 200; ++it) lambda = 0.5 * lambda + 0.5 * std::sqrt(closed_form(lambda) / 2.0);
      const RotorModel m(stiff_hover_options(theta_tw, lambda));
      RotorState st = make_rotor_state(m);
      RotorWorkspace ws(m);
      RotorInputs in;
      in.theta0_rad = theta75;
      const int rev = frames_per_rev(m);
      const Mean mean = run(m, in, st, ws, rev, rev);
      double T_be = 0.0, Q_be = 0.0;  // (a) the plain integrands at the model's stations
      for (std::size_t j = 0; j < m.r_m.size(); ++j) {
        const double x = m.r_m[j] / R, th = theta75 + theta_tw * (x - 0.75);
        T_be += 4 * m.width_m[j] * thrust_per_span(x, th, lambda, 1.225, 0.27, omega_R);
        Q_be += 4 * m.width_m[j] * m.r_m[j] * drag_per_span(x, th, lambda, 1.225, 0.27, omega_R);
      }
      const double err_q = std::abs(mean.torque_N_m - Q_be) / Q_be;
      std::printf("  torque %.2f N m against the blade-element r dD at the stations %.2f N m: rel err %.1e (tol 1e-5); "
                  "power %.1f kW\n",
                  mean.torque_N_m, Q_be, err_q, 1e-3 * mean.torque_N_m * 44.4);
      EXPECT_LT(err_q, 1e-5);
      const double ct = mean.thrust_N / (1.225 * kPi * R * R * omega_R * omega_R);
      const double ct_closed = closed_form(lambda);
      const double err_be = std::abs(mean.thrust_N - T_be) / T_be, err = std::abs(ct - ct_closed) / ct_closed;
      std::printf("hover, stiff, theta_75 %.0f deg, twist %.0f deg, lambda %.4f: mean C_T over a revolution %.6f; "
                  "blade-element integrand at the stations: rel err %.1e (tol 1e-5); closed form %.6f: rel err %.2e "
                  "(tol 1e-2)\n",
                  theta_deg, theta_tw_deg, lambda, ct, err_be, ct_closed, err);
      EXPECT_LT(err_be, 1e-5);
      EXPECT_LT(err, 1e-2);
      // In hover the thrust is along the shaft: no in-plane force (the blades cancel), on the body -z.
      EXPECT_NEAR(mean.force_body.z(), -mean.thrust_N, 1e-9 * mean.thrust_N);
      EXPECT_LT(std::hypot(mean.force_body.x(), mean.force_body.y()), 1e-9 * mean.thrust_N);
    }
}

// 2. The step allocates nothing, two runs are bit-identical, a copied state continues bit for bit.
bool same_bits(const RotorOutputs& a, const RotorOutputs& b) {
  return std::memcmp(a.body.force_N.data(), b.body.force_N.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.body.moment_about_cg_N_m.data(), b.body.moment_about_cg_N_m.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(&a.performance, &b.performance, sizeof a.performance) == 0 &&
         std::memcmp(&a.flap, &b.flap, sizeof a.flap) == 0 && std::memcmp(&a.lag, &b.lag, sizeof a.lag) == 0;
}

RotorOptions peters_he_options() {
  RotorOptions o = stiff_hover_options(math::deg_to_rad(-8.0), 0.0);
  o.inflow = InflowChoice::PetersHe;
  o.peters_he.max_harmonic = 4;  // 33 states (inflow/state_set.hpp presets)
  o.peters_he.max_power = 8;
  o.lb = {aero::LbMode::Full, true};
  o.speed_of_sound_m_s = 340.3;
  return o;
}

TEST(RotorStepContract, NoAllocationBitIdenticalRerunsAndStateCopies) {
  const RotorModel m(peters_he_options());
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  in.theta1c_rad = math::deg_to_rad(1.0);
  in.theta1s_rad = math::deg_to_rad(-2.0);
  in.wind_body_m_s = {-20.0, 3.0, 1.0};
  in.body.pqr_body_rad_s = {0.05, -0.1, 0.02};
  RotorState a = make_rotor_state(m), b = make_rotor_state(m);
  RotorWorkspace wa(m), wb(m);
  for (int n = 0; n < 50; ++n) {
    rotor_step(m, in, 0.002, a, wa);
    rotor_step(m, in, 0.002, b, wb);
  }
  std::size_t allocations = 0;
  bool identical = true;
  {
    test::AllocationCounter c;
    for (int n = 0; n < 100; ++n) {
      const RotorOutputs oa = rotor_step(m, in, 0.002, a, wa);
      const RotorOutputs ob = rotor_step(m, in, 0.002, b, wb);
      identical = identical && same_bits(oa, ob);
    }
    allocations = c.count();
  }
  const RotorState saved = a;
  std::vector<RotorOutputs> first;
  for (int n = 0; n < 200; ++n) first.push_back(rotor_step(m, in, 0.002, a, wa));
  a = saved;  // restore
  bool replay = true;
  for (int n = 0; n < 200; ++n) replay = replay && same_bits(first[static_cast<std::size_t>(n)], rotor_step(m, in, 0.002, a, wa));
  std::printf("rotor_step, 33 Peters-He states, full L-B, forward flight with body rates: %zu allocations in 200 steps "
              "(expected 0); two runs bit-identical: %s; restored state replays 200 steps bit for bit: %s\n",
              allocations, identical ? "yes" : "NO", replay ? "yes" : "NO");
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(identical);
  EXPECT_TRUE(replay);
}

// The rotor's own step (RotorOptions::steps_per_frame): a 2 ms frame in 2 steps is exactly a 1 ms rotor stepped
// twice, the second step's body advanced by 1 ms along the frame's accelerations, and the frame returns the first
// step's outputs. Bit for bit (the same operations), elastic blades, full L-B, Peters-He, body rates and
// accelerations; no allocation.
TEST(RotorStepContract, StepsPerFrameIsTheRotorAtTheShorterStepBitForBit) {
  RotorOptions one = peters_he_options();
  test::use_bo105_blade(one);
  one.modes_per_dof = {4, 3, 3};
  one.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  RotorOptions framed = one;
  one.dt_s = 0.001;
  framed.dt_s = 0.002;
  framed.steps_per_frame = 2;
  const RotorModel m1(one), m2(framed);
  RotorInputs in = rotorsim::test::moving_body_inputs(8.0, -2.0, {-20.0, 3.0, 1.0}, {1.0, -0.5, 0.3}, {0.05, -0.1, 0.02});
  in.body.uvw_dot_body_m_s2 = {0.4, -0.2, 1.5};
  in.body.pqr_dot_body_rad_s2 = {0.3, 0.2, -0.1};
  RotorInputs second = in;
  second.body.uvw_body_m_s = in.body.uvw_body_m_s + 0.001 * in.body.uvw_dot_body_m_s2;
  second.body.pqr_body_rad_s = in.body.pqr_body_rad_s + 0.001 * in.body.pqr_dot_body_rad_s2;
  RotorState a = make_rotor_state(m1), b = make_rotor_state(m2);
  RotorWorkspace wa(m1), wb(m2);
  bool identical = true;
  std::size_t allocations = 0;
  for (int n = 0; n < 300; ++n) {
    const RotorOutputs oa = rotor_step(m1, in, 0.001, a, wa);
    rotor_step(m1, second, 0.001, a, wa);
    test::AllocationCounter c;
    const RotorOutputs ob = rotor_step(m2, in, 0.002, b, wb);
    allocations += c.count();
    identical = identical && same_bits(oa, ob) && a.psi_rad == b.psi_rad &&
                std::memcmp(a.modal.q.data(), b.modal.q.data(), sizeof(double) * a.modal.q.size()) == 0 &&
                std::memcmp(a.peters_he.alpha.data(), b.peters_he.alpha.data(), sizeof(double) * a.peters_he.alpha.size()) == 0;
  }
  std::printf("2 ms frame in 2 rotor steps vs a 1 ms rotor stepped twice, 300 frames: outputs, azimuth, modes and wake "
              "bit-identical: %s; %zu allocations (expected 0)\n", identical ? "yes" : "NO", allocations);
  EXPECT_TRUE(identical);
  EXPECT_EQ(allocations, 0u);
  RotorOptions bad = framed;
  bad.steps_per_frame = 0;
  EXPECT_THROW(RotorModel{bad}, InputError);
  bad.steps_per_frame = 17;
  EXPECT_THROW(RotorModel{bad}, InputError);
}

// RotorOptions::long_step_threshold_rad: a rotor step of more azimuth than the threshold (5.5 deg by default) runs
// with the long-step scheme's two flags on (quasi-static fast modes, implicit wake coupling), whatever the options
// say; at or below it the flags are as given. The rotor's own step counts (dt_s / steps_per_frame). Refused: a
// threshold that is not > 0. (That the scheme keeps a 20 deg step bounded: rotor_step_size_tests.)
TEST(RotorStepContract, StepsLongerThanTheThresholdTakeTheLongStepScheme) {
  RotorOptions o = peters_he_options();
  const double deg = kPi / 180.0;
  auto scheme = [](const RotorOptions& opt) {
    const RotorModel m(opt);
    return std::array<bool, 2>{m.options().quasi_static_beyond_nyquist, m.options().implicit_wake_coupling};
  };
  const std::array<bool, 2> off{false, false}, on{true, true};
  o.dt_s = 0.002;  // 5.09 deg at 44.4 rad/s
  EXPECT_EQ(scheme(o), off);
  o.dt_s = 5.6 * deg / o.omega_rad_s;
  EXPECT_EQ(scheme(o), on);
  o.dt_s = 5.4 * deg / o.omega_rad_s;
  EXPECT_EQ(scheme(o), off);
  o.dt_s = 2.0 * 5.6 * deg / o.omega_rad_s;  // a frame of 11.2 deg in two rotor steps of 5.6 deg
  o.steps_per_frame = 2;
  EXPECT_EQ(scheme(o), on);
  o.steps_per_frame = 3;  // 3.7 deg steps
  EXPECT_EQ(scheme(o), off);
  o.steps_per_frame = 1;
  o.dt_s = 20.0 * deg / o.omega_rad_s;
  o.long_step_threshold_rad = std::numeric_limits<double>::infinity();
  EXPECT_EQ(scheme(o), off);
  o.long_step_threshold_rad = 25.0 * deg;
  EXPECT_EQ(scheme(o), off);
  o.dt_s = 0.002;
  o.quasi_static_beyond_nyquist = o.implicit_wake_coupling = true;  // asked for: kept at a short step
  EXPECT_EQ(scheme(o), on);
  for (const double bad : {0.0, -0.1, std::numeric_limits<double>::quiet_NaN()}) {
    o.long_step_threshold_rad = bad;
    EXPECT_THROW(RotorModel{o}, InputError) << bad;
  }
  std::printf("long-step scheme: off at 5.09 and 5.4 deg, on at 5.6 deg and at 2 x 5.6 deg frames in two steps, off "
              "at 3 steps, off with the threshold at infinity or 25 deg at 20 deg; bad thresholds refused\n");
}

// 3. Peters-He in the loop, hover, stiff blades: the converged mean inflow lambda_m against momentum theory
// sqrt(C_T / 2) (issue 14's validation list) with C_T the step's mean thrust over the last revolution.
// Tolerance: the 1 %. Also printed: the disc-average of the element inflow (equal annuli: the plain
// mean over the elements is the area average), which momentum theory's uniform inflow also predicts
// (not asserted: Peters-He's radial distribution follows the loading).
TEST(RotorStepPetersHe, HoverMeanInflowMatchesMomentumTheory) {
  for (const double theta_deg : {5.0, 9.0}) {
    RotorOptions o = stiff_hover_options(math::deg_to_rad(-8.0), 0.0);
    o.inflow = InflowChoice::PetersHe;
    o.peters_he.max_harmonic = 4;  // 33 states
    o.peters_he.max_power = 8;
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    RotorInputs in;
    in.theta0_rad = math::deg_to_rad(theta_deg);
    const int rev = frames_per_rev(m);
    const Mean mean = run(m, in, st, ws, 25 * rev, rev);  // 25 revolutions (3.5 s) to converge
    const double R = 4.9, omega_R = 44.4 * R;
    const double ct = mean.thrust_N / (1.225 * kPi * R * R * omega_R * omega_R);
    const double lambda_momentum = std::sqrt(ct / 2.0);
    const double err = std::abs(st.peters_he.lambda_m - lambda_momentum) / lambda_momentum;
    const double disc_mean = ws.lambda_elements.mean();
    std::printf("hover, Peters-He 33 states in the loop, theta_75 %.0f deg: C_T %.6f, lambda_m %.5f, momentum "
                "sqrt(C_T/2) %.5f, rel err %.2e (tol 1e-2); element-mean inflow %.5f (%.1f %% of momentum, reported)\n",
                theta_deg, ct, st.peters_he.lambda_m, lambda_momentum, err, disc_mean,
                100.0 * disc_mean / lambda_momentum);
    EXPECT_LT(err, 1e-2);
  }
}

// Blade i sits at psi + 2 pi i / N_b (issue 14), psi from x_O (aft) in the direction of rotation. Checked by
// physics, not by reading the azimuth back: in edgewise flight (air from ahead, no cyclic) the advancing blade,
// at psi = 90 deg, sees the fastest air and lifts most, the retreating one (270 deg) least. At psi = 0, blade 1
// must be the advancing one, for both rotation directions (a clockwise rotor advances on the left, still at its
// own psi = 90 deg).
TEST(RotorStepAzimuth, BladeOneAdvancesAtAQuarterTurnAhead) {
  for (const Rotation dir : {Rotation::CounterClockwiseFromAbove, Rotation::ClockwiseFromAbove}) {
    RotorOptions o = stiff_hover_options(0.0, 0.03);
    o.hub.rotation = dir;
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    RotorInputs in;
    in.theta0_rad = math::deg_to_rad(6.0);
    in.wind_body_m_s = {-40.0, 0.0, 0.0};  // the aircraft flies forward at 40 m/s
    rotor_step(m, in, o.dt_s, st, ws);  // at psi = 0
    const double lift_1 = ws.root_A[1].force_N.z(), lift_3 = ws.root_A[3].force_N.z();
    std::printf("%s rotor, mu = %.3f, psi = 0: root lift of blade 1 %.1f N, of blade 3 %.1f N (blade 1 must lift more)\n",
                dir == Rotation::CounterClockwiseFromAbove ? "anticlockwise" : "clockwise", 40.0 / (44.4 * 4.9), lift_1,
                lift_3);
    EXPECT_GT(lift_1, 1.2 * lift_3);
  }
}

// 4. The mirrored rotor: a clockwise rotor in the mirror-image flight (body y -> -y: wind and hub position
// (x, -y, z), body rates (-p, q, -r)) must give the mirror image of the anticlockwise rotor's hub loads:
// force (Fx, -Fy, Fz), moment about the CG (-Mx, My, -Mz), the same thrust, torque and flapping. Both
// directions are computed by one set of formulas through the mirrored O (rotor_frames.hpp), so the only
// differences are round-off of the mirrors: tolerance 1e-12 of the load magnitude.
TEST(RotorStepMirror, ClockwiseRotorInTheMirroredFlightGivesMirroredHubLoads) {
  RotorOptions ccw = peters_he_options();
  ccw.hub.hub_position_body_m = {0.1, 0.3, -1.5};
  ccw.hub.shaft_tilt_forward_rad = math::deg_to_rad(3.0);
  RotorOptions cw = ccw;
  cw.hub.rotation = Rotation::ClockwiseFromAbove;
  cw.hub.hub_position_body_m.y() = -ccw.hub.hub_position_body_m.y();
  const RotorModel ma(ccw), mb(cw);
  RotorState sa = make_rotor_state(ma), sb = make_rotor_state(mb);
  RotorWorkspace wa(ma), wb(mb);
  RotorInputs ia;
  ia.theta0_rad = math::deg_to_rad(8.0);
  ia.theta1c_rad = math::deg_to_rad(1.5);
  ia.theta1s_rad = math::deg_to_rad(-3.0);
  ia.wind_body_m_s = {-30.0, 5.0, 2.0};
  ia.body.pqr_body_rad_s = {0.1, -0.05, 0.08};
  ia.body.uvw_dot_body_m_s2 = {0.5, 0.7, -0.3};
  RotorInputs ib = ia;
  ib.wind_body_m_s.y() = -ia.wind_body_m_s.y();
  ib.body.pqr_body_rad_s = {-ia.body.pqr_body_rad_s.x(), ia.body.pqr_body_rad_s.y(), -ia.body.pqr_body_rad_s.z()};
  ib.body.uvw_dot_body_m_s2.y() = -ia.body.uvw_dot_body_m_s2.y();
  const Eigen::Vector3d force_sign(1.0, -1.0, 1.0), moment_sign(-1.0, 1.0, -1.0);
  double worst_force = 0.0, worst_moment = 0.0, scale_force = 0.0, scale_moment = 0.0, worst_perf = 0.0;
  for (int n = 0; n < 400; ++n) {
    const RotorOutputs a = rotor_step(ma, ia, 0.002, sa, wa), b = rotor_step(mb, ib, 0.002, sb, wb);
    worst_force = std::max(worst_force, (b.body.force_N - force_sign.cwiseProduct(a.body.force_N)).norm());
    worst_moment =
        std::max(worst_moment, (b.body.moment_about_cg_N_m - moment_sign.cwiseProduct(a.body.moment_about_cg_N_m)).norm());
    scale_force = std::max(scale_force, a.body.force_N.norm());
    scale_moment = std::max(scale_moment, a.body.moment_about_cg_N_m.norm());
    worst_perf = std::max({worst_perf, std::abs(a.performance.thrust_N - b.performance.thrust_N) / scale_force,
                           std::abs(a.performance.torque_N_m - b.performance.torque_N_m) / scale_moment});
  }
  std::printf("mirrored rotor, 400 steps of forward flight with cyclic and body rates: body force mirror error %.1e "
              "of %.4g N, moment %.1e of %.4g N m, thrust/torque %.1e (tol 1e-12 relative)\n",
              worst_force / scale_force, scale_force, worst_moment / scale_moment, scale_moment, worst_perf);
  EXPECT_LT(worst_force, 1e-12 * scale_force);
  EXPECT_LT(worst_moment, 1e-12 * scale_moment);
  EXPECT_LT(worst_perf, 1e-12);
}

// 5. Elastic blades: the Bo105-like blade of config/blades/bo105.yaml (an estimate, docs/validation/blade.md),
// 6 modes per DOF, full L-B, hover with Peters-He for 2 s: the response stays finite and bounded (tip flap
// angle below 10 deg, lag below 5 deg: a hover rotor flaps by its coning, a few degrees; tip torsion below
// 5 deg). With the end load extrapolated for every mode, torsion modes 5-6 (omega h = 2.4-3.3) grew here
// (rotor_model.hpp, stage 6).
TEST(RotorStepElastic, Bo105BladesInHoverStayBoundedForTwoSeconds) {
  RotorOptions o = peters_he_options();
  test::use_bo105_blade(o);
  o.modes_per_dof = {6, 6, 6};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  double max_flap = 0.0, max_lag = 0.0, max_twist = 0.0, thrust_end = 0.0;
  bool finite = true;
  const int steps = static_cast<int>(2.0 / o.dt_s);
  for (int n = 0; n < steps; ++n) {
    const RotorOutputs out = rotor_step(m, in, o.dt_s, st, ws);
    finite = finite && std::isfinite(out.performance.thrust_N) && out.body.force_N.allFinite() &&
             out.body.moment_about_cg_N_m.allFinite() && st.modal.q.allFinite();
    if (!finite) break;
    max_flap = std::max(max_flap, std::abs(out.flap.collective) + std::hypot(out.flap.cos1, out.flap.sin1));
    max_lag = std::max(max_lag, std::abs(out.lag.collective) + std::hypot(out.lag.cos1, out.lag.sin1));
    thrust_end = out.performance.thrust_N;
    for (int k = 0; k < m.modal.count[2]; ++k)
      max_twist = std::max(max_twist, st.modal.q.row(m.modal.first[2] + k).cwiseAbs().maxCoeff());
  }
  std::printf("Bo105 elastic blades (6 modes per DOF), full L-B, Peters-He, hover, theta0 8 deg, 2 s: finite %s, max tip flap %.3f deg "
              "(tol 10), max tip lag %.3f deg (tol 5), largest torsion modal coordinate %.3f deg (tol 5), thrust at 2 s %.0f N\n",
              finite ? "yes" : "NO", math::rad_to_deg(max_flap), math::rad_to_deg(max_lag), math::rad_to_deg(max_twist),
              thrust_end);
  EXPECT_TRUE(finite);
  EXPECT_LT(max_flap, math::deg_to_rad(10.0));
  EXPECT_LT(max_lag, math::deg_to_rad(5.0));
  EXPECT_LT(max_twist, math::deg_to_rad(5.0));
}

// 6. Flap response to cyclic, hover: the Bo105-like blade's flap modes (lag and torsion dropped, no structural
// damping), quasi-steady flat plate, no collective, no inflow, against the centre-spring equivalent rotor of its
// first flap mode, written from the blade-element picture: with w = phi(r) q, alpha = theta_c(psi) - phi q_dot /
// (Omega r), lift (rho/2) a c (Omega r)^2 alpha on [r_c, R], projected on phi and divided by M Omega^2:
//   q'' + D q' + nu^2 q = F theta_c(psi),   D = (rho a c / 2M) int phi^2 r dr  (= gamma/8 of the centre-spring
//   rotor),  F = (rho a c / 2M) int phi r^2 dr,  nu = omega_1 / Omega (its lambda_beta),
// so the 1P response q = q1c cos psi + q1s sin psi solves (nu^2 - 1) q1c + D q1s = F theta1c,
// -D q1c + (nu^2 - 1) q1s = F theta1s. phi, M, omega_1 from the blade modal analysis (its input here);
// integrals by 32-point Gauss. The step's tip flap (eq 61 at R, multi-blade 1c/1s) against q_tip / (R - eR)
// (phi(R) = 1). Tolerances: the 5 % in amplitude and 3 deg in phase (the equivalent rotor leaves out
// the higher flap modes' quasi-static share and the exact kinematics' second-order terms).
TEST(RotorStepElastic, FirstHarmonicFlapResponseToCyclicMatchesTheCentreSpringEquivalentRotor) {
  RotorOptions o = stiff_hover_options(0.0, 0.0);
  test::use_bo105_blade(o);
  o.modes_per_dof = {6, 0, 0};
  o.damping_ratio = {0.0, 0.0, 0.0};
  const RotorModel m(o);
  const blade::BladeModes modes = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, 6);
  const blade::ModeSet& flap = modes[blade::Dof::Flap];
  const double M = flap.mode(0).generalised_mass, nu = flap.mode(0).frequency_rad_s / o.omega_rad_s;
  const math::GaussLegendreRule g = math::gauss_legendre(32, o.root_cutout_m, o.radius_m);
  double i_phi2_r = 0.0, i_phi_r2 = 0.0;
  for (int k = 0; k < 32; ++k) {
    const double r = g.nodes(k), phi = flap.sample(0, r).value;
    i_phi2_r += g.weights(k) * phi * phi * r;
    i_phi_r2 += g.weights(k) * phi * r * r;
  }
  const double half_rho_a_c = 0.5 * 1.225 * 2.0 * kPi * o.chord_m;
  const double D = half_rho_a_c * i_phi2_r / M, F = half_rho_a_c * i_phi_r2 / M, span = o.radius_m - o.root_offset_m;
  for (const auto& [t1c_deg, t1s_deg] : {std::pair{1.0, 0.0}, std::pair{0.0, -1.5}}) {
    const double t1c = math::deg_to_rad(t1c_deg), t1s = math::deg_to_rad(t1s_deg);
    const double a = nu * nu - 1.0, det = a * a + D * D;
    const double q1c = F * (a * t1c - D * t1s) / det, q1s = F * (D * t1c + a * t1s) / det;
    const double b1c_eq = q1c / span, b1s_eq = q1s / span;
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    RotorInputs in;
    in.theta1c_rad = t1c;
    in.theta1s_rad = t1s;
    RotorOutputs out;
    for (int n = 0; n < 20 * frames_per_rev(m); ++n) out = rotor_step(m, in, o.dt_s, st, ws);
    const double amp = std::hypot(out.flap.cos1, out.flap.sin1), amp_eq = std::hypot(b1c_eq, b1s_eq);
    const double phase_err_deg =
        math::rad_to_deg(std::remainder(std::atan2(out.flap.sin1, out.flap.cos1) - std::atan2(b1s_eq, b1c_eq), 2 * kPi));
    const double amp_err = std::abs(amp - amp_eq) / amp_eq;
    std::printf("flap response, hover, theta1c %.1f deg theta1s %.1f deg: equivalent rotor nu %.4f (lambda_beta), "
                "gamma %.3f (8 D): beta1c %.4f beta1s %.4f deg; step beta1c %.4f beta1s %.4f deg; amplitude rel err %.2e "
                "(tol 5e-2), phase err %.2f deg (tol 3)\n",
                t1c_deg, t1s_deg, nu, 8.0 * D, math::rad_to_deg(b1c_eq), math::rad_to_deg(b1s_eq),
                math::rad_to_deg(out.flap.cos1), math::rad_to_deg(out.flap.sin1), amp_err, phase_err_deg);
    EXPECT_LT(amp_err, 5e-2);
    EXPECT_LT(std::abs(phase_err_deg), 3.0);
  }
}

TEST(RotorStepContract, BadOptionsNameTheNumber) {
  RotorOptions o = stiff_hover_options(0.0, 0.05);
  o.root_cutout_m = 5.0;
  try {
    const RotorModel m(o);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    std::printf("bad root cut-out: \"%s\"\n", e.what());
    EXPECT_NE(std::string(e.what()).find("root_cutout_m"), std::string::npos);
  }
  o = stiff_hover_options(0.0, 0.05);
  o.modes_per_dof = {2, 0, 0};  // rigid blades with modes asked for
  EXPECT_THROW(RotorModel{o}, InputError);
  o = stiff_hover_options(0.0, 0.05);
  o.density_kg_m3 = -1.0;
  EXPECT_THROW(RotorModel{o}, InputError);
  o = stiff_hover_options(0.0, 0.05);
  o.speed_of_sound_m_s = std::nan("");
  EXPECT_THROW(RotorModel{o}, InputError);
  o = stiff_hover_options(0.0, 0.05);
  o.n_elements = 0;
  EXPECT_THROW(RotorModel{o}, InputError);
  o = stiff_hover_options(0.0, 0.05);
  o.modes_per_dof = {1, 0, 0};
  o.blade_description = config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
  o.radius_m = o.blade_description->radius_m;
  o.root_offset_m = o.blade_description->root_offset_m;
  o.blade_description->stations.mass_kg_per_m[0] = -1.0;  // a non-physical blade: the blade module's error as InputError
  EXPECT_THROW(RotorModel{o}, InputError);
  const RotorModel m(stiff_hover_options(0.0, 0.05));
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  EXPECT_THROW(rotor_step(m, RotorInputs{}, 0.001, st, ws), InputError);
}

}  // namespace
}  // namespace rotorsim::rotor
