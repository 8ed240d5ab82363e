// Unit tests of the inflow module: bad input, floors and clamps reported, zero allocation per frame,
// bit-identical replays from a copied state.
#include "inflow_test_support.hpp"

#include "rotorsim/config/inflow_config.hpp"
#include "rotorsim/core/errors.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace {

using namespace rotorsim::inflow;
using namespace rotorsim::inflow::test;

// The message of the `Error` that f throws ("" if none). Bad input is an InputError; a non-finite value
// met inside a step is a divergence (DivergenceError), never bad input.
template <class Error = rotorsim::InputError>
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(InflowUnit, UnsupportedTruncationsAreRejectedWithTheRange) {
  const std::string m1 = message_of([] { make_state_set(5, 4); });
  const std::string m2 = message_of([] { make_state_set(13, 20); });
  const std::string m3 = message_of([] { make_state_set(4, 21); });
  const std::string m4 = message_of([] { preset_for_state_count(61); });
  std::printf("P < M: %s\nM > 12: %s\npreset 61: %s\n", m1.c_str(), m2.c_str(), m4.c_str());
  EXPECT_NE(m1.find("got M = 5, P = 4"), std::string::npos);
  EXPECT_NE(m2.find("got M = 13"), std::string::npos);
  EXPECT_NE(m3.find("P = 21"), std::string::npos);
  EXPECT_NE(m4.find("15, 33, 47, 62, 96"), std::string::npos);
  EXPECT_EQ(preset_for_state_count(62).max_power, 10);
  EXPECT_EQ(make_state_set(12, 20).total(), state_count(12, 20));
}

TEST(InflowUnit, InconsistentElementStationsAreRejected) {
  PetersHeOptions o = gauss_options(4, 4, 4, 10);
  o.element_width_rbar.pop_back();
  EXPECT_NE(message_of([&] { make_peters_he_model(o); }).find("as many element widths"), std::string::npos);
  o = gauss_options(4, 4, 4, 10);
  o.element_rbar[3] = 1.2;
  EXPECT_NE(message_of([&] { make_peters_he_model(o); }).find("r/R in (0, 1]"), std::string::npos);
}

TEST(InflowUnit, NonFiniteLoadsAreReportedWithTheirElement) {
  const PetersHeModel m = make_peters_he_model(gauss_options(4, 4, 4, 10));
  PetersHeWorkspace ws(m);
  Eigen::MatrixXd lift = Eigen::MatrixXd::Constant(10, 4, 100.0);
  lift(6, 2) = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = message_of<rotorsim::DivergenceError>([&] { generalized_forcing(m, lift, blade_azimuths(4, 0), kOmega, kRho, ws); });
  std::printf("%s\n", msg.c_str());
  EXPECT_NE(msg.find("blade 2, element 6"), std::string::npos);
}

TEST(InflowUnit, ZeroMassFlowIsFlooredAndCountedNeverNaN) {
  const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, 4, 20));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  ws.tau_c.setZero();
  ws.tau_s.setZero();
  for (int n = 0; n < 10; ++n) advance(m, condition(0.0, 0.0), 0.002, s, ws);
  std::printf("hover, no load, no flow: V_T floors = %llu, lambda_m = %g\n",
              static_cast<unsigned long long>(s.mass_flow_floor_count), s.lambda_m);
  EXPECT_EQ(s.mass_flow_floor_count, 10u);
  EXPECT_TRUE(s.alpha.allFinite());
  EXPECT_TRUE(std::isfinite(s.lambda_m));
}

TEST(InflowUnit, SkewBeyondNinetyDegreesIsClampedAndCounted) {
  const PetersHeModel m = make_peters_he_model(gauss_options(4, 4, 4, 10));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  s.lambda_m = 0.01;
  ws.tau_c.setZero();
  ws.tau_s.setZero();
  advance(m, condition(0.1, -0.2), 0.002, s, ws);  // lambda < 0: chi > 90 deg
  EXPECT_EQ(s.skew_clamp_count, 1u);
  EXPECT_EQ(s.distortion.skew_x, 1.0);
  EXPECT_TRUE(s.alpha.allFinite());
}

TEST(InflowUnit, NonFiniteFlightConditionIsRejected) {
  const PetersHeModel m = make_peters_he_model(gauss_options(4, 4, 4, 10));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  InflowInputs in = condition(std::numeric_limits<double>::infinity(), 0.0);
  EXPECT_NE(message_of<rotorsim::DivergenceError>([&] { advance(m, in, 0.002, s, ws); }).find("advance ratio"), std::string::npos);
}

// A diverged rotor's mass flow (here mu = 1e7: a flow of 1e7 Omega R) would need an unbounded number of RK4
// sub-steps; the step stops with a DivergenceError instead of never returning (found by the rotor's 20 deg step
// test, where a diverged rotor hung in advance).
TEST(InflowUnit, ADivergedMassFlowStopsTheStepInsteadOfSubSteppingForever) {
  const PetersHeModel m = make_peters_he_model(gauss_options(4, 4, 4, 10));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  const InflowInputs in = condition(1e7, 0.0);
  EXPECT_NE(message_of<rotorsim::DivergenceError>([&] { advance(m, in, 0.002, s, ws); }).find("sub-steps"), std::string::npos);
  const InflowInputs ok = condition(0.4, 0.02);
  EXPECT_NO_THROW(advance(m, ok, 0.002, s, ws));
}

PetersHeOptions full_options(int m, int p) {
  PetersHeOptions o = gauss_options(m, p, 4, 20);
  o.distortion.enabled = true;
  o.distortion.curvature_gain_constant = 1.5;
  o.distortion.tau_x_coefficient = o.distortion.tau_s_coefficient = o.distortion.tau_r_coefficient = 0.68;
  return o;
}

TEST(InflowUnit, FrameAllocatesNothingIncludingRefreshAndCurvature) {
  const PetersHeModel m = make_peters_he_model(full_options(8, 10));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  s.lambda_m = 0.05;
  Eigen::VectorXd az = blade_azimuths(4, 0.3);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double p) { return 800 * r * (1 + 0.3 * std::sin(p)); });
  Eigen::MatrixXd out(m.n_elements, 4);
  InflowInputs in = condition(0.1, 0.01);
  in.pitch_rate_bar = 0.004;
  in.roll_rate_bar = -0.002;
  in.wind_azimuth_rad = 0.2;
  step(m, in, lift, az, 0.002, s, ws);  // first factorisation outside the counted region
  int refreshes = 0;
  rotorsim::test::AllocationCounter c;
  for (int n = 0; n < 50; ++n) {
    in.mu = 0.1 + 0.004 * n;  // forces L refreshes
    az.array() += 0.0888;
    refreshes += step(m, in, lift, az, 0.002, s, ws).refreshed ? 1 : 0;
    inflow_at_elements(m, s, az, out, ws);
  }
  const double one = inflow_at(m, s, 0.5, 0.3);
  std::printf("50 frames with %d L refreshes: %zu allocations\n", refreshes, c.count());
  EXPECT_EQ(c.count(), 0u);
  EXPECT_GT(refreshes, 5);
  EXPECT_TRUE(std::isfinite(one));
}

TEST(InflowUnit, CopiedStateReplaysBitIdenticallyInAFreshWorkspace) {
  const PetersHeModel m = make_peters_he_model(full_options(8, 10));
  PetersHeWorkspace w1(m);
  PetersHeState s = make_state(m);
  s.lambda_m = 0.05;
  InflowInputs in = condition(0.12, 0.01);
  in.pitch_rate_bar = 0.003;
  Eigen::VectorXd az = blade_azimuths(4, 0.0);
  auto lift_at = [&](const Eigen::VectorXd& a) {
    return loads_from_pressure(m, a, [](double r, double p) { return 800 * r * (1 + 0.3 * std::cos(p)); });
  };
  for (int n = 0; n < 40; ++n) {
    az.array() += 0.0888;
    step(m, in, lift_at(az), az, 0.002, s, w1);
  }
  const PetersHeState saved = s;
  PetersHeState s1 = saved, s2 = saved;
  PetersHeWorkspace w2(m);  // fresh workspace: no cached factorisation
  Eigen::VectorXd a1 = az, a2 = az;
  for (int n = 0; n < 60; ++n) {
    in.mu = 0.12 + 0.003 * n;
    a1.array() += 0.0888;
    a2.array() += 0.0888;
    step(m, in, lift_at(a1), a1, 0.002, s1, w1);
    step(m, in, lift_at(a2), a2, 0.002, s2, w2);
  }
  const bool same = (s1.alpha.array() == s2.alpha.array()).all() && (s1.beta.array() == s2.beta.array()).all() &&
                    s1.lambda_m == s2.lambda_m && s1.distortion.kappa_c == s2.distortion.kappa_c;
  std::printf("two runs of 60 frames from the same state (warm vs fresh workspace): bit-identical = %s\n",
              same ? "yes" : "no");
  EXPECT_TRUE(same);
}

TEST(InflowUnit, RefreshedGainInverseIsTheInverseOfLAtEveryPresetAndSkew) {
  // The in-place Gauss–Jordan inverse of the refresh against L itself: || L^-1 L - I ||_max.
  double worst = 0.0;
  for (const StatePreset& p : kStatePresets) {
    const PetersHeModel m = make_peters_he_model(gauss_options(p.max_harmonic, p.max_power, 4, 10));
    PetersHeWorkspace ws(m);
    for (double x : {0.0, 0.3, 0.7, 0.95, 1.0}) {
      refresh_gain(m, x, ws);
      const double ec = (ws.inv_c * ws.lc - Eigen::MatrixXd::Identity(m.n_cos(), m.n_cos())).cwiseAbs().maxCoeff();
      const double es = (ws.inv_s * ws.ls - Eigen::MatrixXd::Identity(m.n_sin(), m.n_sin())).cwiseAbs().maxCoeff();
      worst = std::fmax(worst, std::fmax(ec, es));
    }
  }
  std::printf("refreshed L^-1 L - I over 5 presets x 5 skews: max |entry| = %.2e (tol 1e-11)\n", worst);
  EXPECT_LT(worst, 1e-11);
}

TEST(InflowUnit, ElementInflowAtNewAzimuthsMatchesThePointwiseSum) {
  // The blade harmonic tables are shared between forcing and element inflow; at azimuths other than the
  // forcing's they must be recomputed, so the element inflow equals eq. 13 summed point by point.
  const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, 4, 20));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  s.lambda_m = 0.05;
  const Eigen::VectorXd az1 = blade_azimuths(4, 0.1), az2 = blade_azimuths(4, 0.9);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az1, [](double r, double p) { return 800 * r * (1 + 0.3 * std::sin(p)); });
  for (int n = 0; n < 20; ++n) step(m, condition(0.15, 0.01), lift, az1, 0.002, s, ws);
  Eigen::MatrixXd out(m.n_elements, 4);
  double worst = 0.0;
  for (const Eigen::VectorXd* az : {&az2, &az1}) {
    inflow_at_elements(m, s, *az, out, ws);
    for (int q = 0; q < 4; ++q)
      for (int k = 0; k < m.n_elements; ++k)
        worst = std::fmax(worst, std::abs(out(k, q) - inflow_at(m, s, m.element_rbar(k), (*az)(q))));
  }
  std::printf("element inflow at new and at forcing azimuths vs pointwise eq. 13: max |diff| = %.2e (tol 1e-14)\n",
              worst);
  EXPECT_LT(worst, 1e-14);
}

const char* kInflowYaml = R"(inflow:
  %s
  wake_distortion: %s
  curvature_gain:
    schedule_airspeed_kt: [0.0, 20.0, 40.0]
    schedule_k_re: [1.5, 1.5, 0.0]
  time_constants: {skew_coefficient: 0.68, spacing_coefficient: 0.68, curvature_coefficient: 0.68}
  curvature_denominator_min: 0.001
  skew_refresh_tolerance: 0.005
  mass_flow_floor: 1.0e-6
)";

std::string parse_message(const char* truncation, const char* wd) {
  char text[1024];
  std::snprintf(text, sizeof text, kInflowYaml, truncation, wd);
  return message_of([&] {
    rotorsim::config::parse_inflow(rotorsim::config::ConfigNode::load_string(text, "t.yaml").child("inflow"));
  });
}

TEST(InflowUnit, InflowConfigSectionParsesAndRejectsBadValuesWithLocation) {
  char text[1024];
  std::snprintf(text, sizeof text, kInflowYaml, "states: 96", "off");
  const rotorsim::config::InflowConfig c =
      rotorsim::config::parse_inflow(rotorsim::config::ConfigNode::load_string(text, "t.yaml").child("inflow"));
  EXPECT_EQ(c.max_harmonic, 8);
  EXPECT_EQ(c.max_power, 14);
  EXPECT_FALSE(c.wake_distortion);
  EXPECT_NEAR(c.curvature_gain_airspeed_m_s[1], 20.0 * 1852.0 / 3600.0, 1e-12);
  const std::string m1 = parse_message("max_harmonic: 6\n  max_power: 4", "on");
  const std::string m2 = parse_message("states: 61", "on");
  const std::string m3 = parse_message("states: 62", "maybe");
  const std::string m4 = parse_message("states: 62\n  max_power: 4", "on");
  std::printf("%s\n%s\n%s\n%s\n", m1.c_str(), m2.c_str(), m3.c_str(), m4.c_str());
  EXPECT_NE(m1.find("t.yaml:3:"), std::string::npos);
  EXPECT_NE(m1.find("max_power >= max_harmonic"), std::string::npos);
  EXPECT_NE(m2.find("15, 33, 47, 62, 96"), std::string::npos);
  EXPECT_NE(m3.find("wake_distortion"), std::string::npos);
  EXPECT_NE(m4.find("either `states`"), std::string::npos);
}

}  // namespace
