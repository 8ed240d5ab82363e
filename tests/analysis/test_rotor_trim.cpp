// The isolated-rotor trim (analysis/rotor_trim.hpp) on the elastic Bo105 rotor (tests/support/bo105_rotor.hpp):
// hover and mu = 0.1, 0.2, 0.3 to C_T = 0.005 with zero first-harmonic flapping, one case with hub-moment
// targets, an unreachable thrust, and bad input. Each converged trim is checked by a SECOND evaluation: the
// test marches again from the trimmed state with the controls found and computes the residuals itself from the
// averages (not the solver's residual function). Tolerances: the 0.1 % of the targets, with a zero
// moment or flapping target measured against the thrust (rotor_trim.hpp, docs/analysis.md): |C_T / C_T* - 1|,
// |beta1c|, |beta1s| (rad; the tilt of the thrust) and |C_M| / C_T* all below 1e-3.
#include "bo105_rotor.hpp"
#include "input_error_of.hpp"

#include "rotorsim/analysis/rotor_trim.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::analysis {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;

struct Checked {
  RotorTrimResult trim;
  MarchResult second;
  double seconds;
};

// Trims, prints, and marches again (the second evaluation).
Checked trim_and_check(const rotor::RotorModel& m, double mu, double alpha_deg, const RotorTrimTarget& target,
                       const char* label, RotorControls guess) {
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  const WindTunnelCondition c = condition_for_advance_ratio(m, mu, deg_to_rad(alpha_deg));
  const RotorTrimOptions opt;
  const auto t0 = std::chrono::steady_clock::now();
  const RotorTrimResult r = trim_rotor(m, c, target, opt, guess, st, ws);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const MarchResult second = march_to_periodic(m, wind_tunnel_inputs(c, r.controls), opt.march, st, ws);
  std::printf("%s: mu %.2f alpha_s %.1f deg: converged %s in %d iterations, %d marches, %ld rotor steps (%.2f s wall); "
              "theta0 %.4f theta1s %.4f theta1c %.4f deg; solver residuals %.1e %.1e %.1e (tol %.0e); periodicity error "
              "%.1e rad (tol %.0e) after %d revolutions\n",
              label, mu, alpha_deg, r.converged ? "yes" : "NO", r.iterations, r.residual_evaluations, r.frames, seconds,
              rad_to_deg(r.controls.theta0_rad), rad_to_deg(r.controls.theta1s_rad), rad_to_deg(r.controls.theta1c_rad),
              r.residual(0), r.residual(1), r.residual(2), opt.relative_tolerance, r.march.periodicity_error_rad,
              opt.march.periodicity_tolerance_rad, r.march.revolutions);
  std::printf("  from the guess theta0 %.2f theta1s %.2f theta1c %.2f deg\n", rad_to_deg(guess.theta0_rad),
              rad_to_deg(guess.theta1s_rad), rad_to_deg(guess.theta1c_rad));
  return {r, second, seconds};
}

// The test's own residuals of the second march (fractions of the thrust target).
void expect_targets_hold(const Checked& k, const RotorTrimTarget& t) {
  const RevolutionAverages& a = k.second.averages;
  const double e_ct = std::abs(a.thrust_coefficient / t.thrust_coefficient - 1.0);
  double e1, e2;
  if (t.kind == MomentTarget::Flapping) {
    e1 = std::abs(a.flap.cos1 - t.first);
    e2 = std::abs(a.flap.sin1 - t.second);
  } else {
    e1 = std::abs(a.roll_moment_coefficient - t.first) / t.thrust_coefficient;
    e2 = std::abs(a.pitch_moment_coefficient - t.second) / t.thrust_coefficient;
  }
  std::printf("  second march from the trimmed state (%d revolutions, periodic %s, error %.1e rad): C_T %.6f (rel err "
              "%.1e), %s %.2e %.2e (tol 1e-3 each); beta1c %.4f beta1s %.4f deg, roll %.2e pitch %.2e, power %.1f kW\n",
              k.second.revolutions, k.second.periodic ? "yes" : "NO", k.second.periodicity_error_rad, a.thrust_coefficient,
              e_ct, t.kind == MomentTarget::Flapping ? "flapping errors (rad)" : "moment errors / C_T*", e1, e2,
              rad_to_deg(a.flap.cos1), rad_to_deg(a.flap.sin1), a.roll_moment_coefficient, a.pitch_moment_coefficient,
              1e-3 * a.power_W);
  EXPECT_TRUE(k.trim.converged);
  EXPECT_LT(k.trim.residual.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(k.trim.march.periodicity_error_rad, 1e-4);
  EXPECT_TRUE(k.second.periodic);
  EXPECT_LT(e_ct, 1e-3);
  EXPECT_LT(e1, 1e-3);
  EXPECT_LT(e2, 1e-3);
}

const RotorTrimTarget kZeroFlapping{0.005, MomentTarget::Flapping, 0.0, 0.0};

// A rough first guess: 8 deg collective, forward cyclic growing with mu (theta1s = -10 mu deg).
RotorControls rough_guess(double mu) { return {deg_to_rad(8.0), 0.0, deg_to_rad(-10.0 * mu)}; }

// Hover, zero flapping: by the rotor's axisymmetry (no wind) the cyclic must vanish; the guess has cyclic
// (theta1c 1 deg, theta1s -1.5 deg) so the trim has to remove it. Tolerance from the trim's:
// the flapping is trimmed below 1e-3 rad, and the Bo105's flap response to cyclic in hover is about 0.93 rad/rad
// (the centre-spring rotor of its first flap mode, nu 1.115, Lock number 5.07: gamma/8 / sqrt((nu^2-1)^2 +
// (gamma/8)^2)), so |theta1c|, |theta1s| < 1e-3 / 0.93 = 1.1e-3 rad; asserted at 1.5e-3 rad (0.086 deg).
TEST(RotorTrim, HoverZeroFlappingHasZeroCyclic) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  const Checked k = trim_and_check(m, 0.0, 0.0, kZeroFlapping, "hover, 33 states",
                                   {deg_to_rad(8.0), deg_to_rad(1.0), deg_to_rad(-1.5)});
  expect_targets_hold(k, kZeroFlapping);
  std::printf("  hover symmetry: theta1c %.2e rad, theta1s %.2e rad (tol 1.5e-3 rad)\n", k.trim.controls.theta1c_rad,
              k.trim.controls.theta1s_rad);
  EXPECT_LT(std::abs(k.trim.controls.theta1c_rad), 1.5e-3);
  EXPECT_LT(std::abs(k.trim.controls.theta1s_rad), 1.5e-3);
}

TEST(RotorTrim, Mu01ZeroFlapping) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  expect_targets_hold(trim_and_check(m, 0.1, -2.0, kZeroFlapping, "mu 0.1, 33 states", rough_guess(0.1)), kZeroFlapping);
}

// The reference configuration of the timing goal (issue 14: one isolated-rotor trim at mu = 0.2, goal <= 2 s):
// 33 states, 4 x 20 elements, 6 modes per DOF, full L-B. The wall time is printed (not asserted: the machine is
// shared); the rotor-step count is the machine-independent figure.
TEST(RotorTrim, Mu02ZeroFlappingReferenceConfigurationTimed) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  const Checked k = trim_and_check(m, 0.2, -4.0, kZeroFlapping, "mu 0.2, 33 states (reference)", rough_guess(0.2));
  expect_targets_hold(k, kZeroFlapping);
  std::printf("  trim timing at mu 0.2: %.2f s wall for %ld rotor steps (%.1f us per step incl. the solver)\n", k.seconds,
              k.trim.frames, 1e6 * k.seconds / static_cast<double>(k.trim.frames));
}

TEST(RotorTrim, Mu03ZeroFlapping) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  expect_targets_hold(trim_and_check(m, 0.3, -7.7, kZeroFlapping, "mu 0.3, 33 states", rough_guess(0.3)), kZeroFlapping);
}

// Hub-moment targets: zero roll and pitch moments at mu = 0.2 (the moment trim of a hingeless rotor).
TEST(RotorTrim, Mu02ZeroHubMoments) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  const RotorTrimTarget t{0.005, MomentTarget::HubMoments, 0.0, 0.0};
  expect_targets_hold(trim_and_check(m, 0.2, -4.0, t, "mu 0.2 zero hub moments, 33 states", rough_guess(0.2)), t);
}

// Warm start: the marches continue from the state they are given. Trimming again from the trimmed state (the
// first trim's controls as the guess) must then start periodic: the first march stops at min_revolutions and the
// whole second trim costs a fraction of the first (a cold start needs 30+ revolutions for the wake alone). Asserted:
// fewer than a third of the first trim's rotor steps, and the same controls within 0.01 deg (both below the
// tolerance: the Jacobian of C_T in theta0 is ~17 per rad, so 1e-3 of C_T is 3e-3 deg of collective).
TEST(RotorTrim, WarmStartContinuesFromTheTrimmedState) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  const WindTunnelCondition c = condition_for_advance_ratio(m, 0.2, deg_to_rad(-4.0));
  const RotorTrimOptions opt;
  const RotorTrimResult first = trim_rotor(m, c, kZeroFlapping, opt, rough_guess(0.2), st, ws);
  const RotorTrimResult again = trim_rotor(m, c, kZeroFlapping, opt, first.controls, st, ws);
  const double d0 = rad_to_deg(std::abs(again.controls.theta0_rad - first.controls.theta0_rad));
  const double d1s = rad_to_deg(std::abs(again.controls.theta1s_rad - first.controls.theta1s_rad));
  const double d1c = rad_to_deg(std::abs(again.controls.theta1c_rad - first.controls.theta1c_rad));
  std::printf("warm start, mu 0.2: first trim %ld rotor steps (%d marches), again from its state %ld steps (%d marches, "
              "%d iterations, last march %d revolutions); controls moved %.1e %.1e %.1e deg (tol 1e-2)\n",
              first.frames, first.residual_evaluations, again.frames, again.residual_evaluations, again.iterations,
              again.march.revolutions, d0, d1s, d1c);
  EXPECT_TRUE(again.converged);
  EXPECT_LT(3 * again.frames, first.frames);
  EXPECT_LT(std::max({d0, d1s, d1c}), 1e-2);
}

// C_T = 0.05 is far beyond the NACA 0012 rotor's stall (C_T / sigma = 0.7; the aerofoil's cl_max ~ 1.5 allows
// C_T / sigma ~ 0.25): an InputError whose message carries the target, the last iterate and the residuals,
// within the trim's bounds (printed: the time and the marches). 6 Peters-He states (2, 3), at most 40
// revolutions per march and 40 marches to keep it short.
TEST(RotorTrim, UnreachableThrustIsAnInputErrorWithTheResiduals) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(2, 3)));
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  const RotorTrimTarget t{0.05, MomentTarget::Flapping, 0.0, 0.0};
  RotorTrimOptions opt;
  opt.march.max_revolutions = 40;  // a quarter of the default bound (the defaults took 15 s, 91 marches, 80 revs each)
  opt.max_residual_evaluations = 40;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = test::input_error_message(
      [&] { trim_rotor(m, condition_for_advance_ratio(m, 0.2, deg_to_rad(-4.0)), t, opt, {deg_to_rad(8.0), 0, 0}, st, ws); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("unreachable C_T 0.05: InputError after %.2f s wall (bounded by %d marches of at most %d revolutions)\n",
              seconds, opt.max_residual_evaluations, opt.march.max_revolutions);
  EXPECT_FALSE(msg.empty());
  EXPECT_NE(msg.find("C_T = 0.05"), std::string::npos);
  EXPECT_NE(msg.find("residuals"), std::string::npos);
  EXPECT_NE(msg.find("Last iterate theta0"), std::string::npos);
  EXPECT_NE(msg.find("periodicity error"), std::string::npos);
}

TEST(RotorTrim, BadInputNamesTheField) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(-1, 0, {6, 0, 0})));
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  const auto msg = [&](const WindTunnelCondition& c, const RotorTrimTarget& t, const RotorTrimOptions& o) {
    return test::input_error_message([&] { trim_rotor(m, c, t, o, {0.1, 0, 0}, st, ws); });
  };
  const auto has = [](const std::string& s, const char* w) { return s.find(w) != std::string::npos; };
  const RotorTrimOptions o;
  EXPECT_TRUE(has(msg({10, 0}, {0.0, MomentTarget::Flapping, 0, 0}, o), "thrust_coefficient"));
  EXPECT_TRUE(has(msg({10, 0}, {-0.01, MomentTarget::Flapping, 0, 0}, o), "thrust_coefficient"));
  EXPECT_TRUE(has(msg({10, 0}, {std::nan(""), MomentTarget::Flapping, 0, 0}, o), "thrust_coefficient"));
  EXPECT_TRUE(has(msg({-5, 0}, kZeroFlapping, o), "speed_m_s"));
  EXPECT_TRUE(has(msg({10, deg_to_rad(95)}, kZeroFlapping, o), "shaft_alpha_rad"));
  EXPECT_TRUE(has(msg({10, 0}, {0.005, MomentTarget::HubMoments, std::nan(""), 0}, o), "target.first"));
  RotorTrimOptions bad = o;
  bad.relative_tolerance = 0.0;
  EXPECT_TRUE(has(msg({10, 0}, kZeroFlapping, bad), "relative_tolerance"));
  bad = o;
  bad.max_iterations = 0;
  EXPECT_TRUE(has(msg({10, 0}, kZeroFlapping, bad), "max_iterations"));
  bad = o;
  bad.march.averaging_revolutions = 0;
  EXPECT_TRUE(has(msg({10, 0}, kZeroFlapping, bad), "averaging_revolutions"));
  // A tilted shaft: the tunnel's shaft angle would not be the shaft's.
  rotor::RotorOptions tilted = test::bo105_rotor_options(-1, 0, {6, 0, 0});
  tilted.hub.shaft_tilt_forward_rad = 0.05;
  const rotor::RotorModel mt(tilted);
  rotor::RotorState s2 = rotor::make_rotor_state(mt);
  rotor::RotorWorkspace w2(mt);
  EXPECT_TRUE(has(test::input_error_message([&] { trim_rotor(mt, {10, 0}, kZeroFlapping, o, {0.1, 0, 0}, s2, w2); }),
                  "shaft_tilt_forward_rad"));
  // Flapping targets need flap modes.
  const rotor::RotorModel rigid(wind_tunnel_options(test::bo105_rotor_options(-1, 0, {0, 0, 0})));
  rotor::RotorState s3 = rotor::make_rotor_state(rigid);
  rotor::RotorWorkspace w3(rigid);
  EXPECT_TRUE(has(test::input_error_message([&] { trim_rotor(rigid, {10, 0}, kZeroFlapping, o, {0.1, 0, 0}, s3, w3); }),
                  "Flapping"));
}

}  // namespace
}  // namespace rotorsim::analysis
