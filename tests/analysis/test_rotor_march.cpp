// The march to a periodic state (analysis/rotor_march.hpp): the averaged hover thrust of a stiff rotor against
// the blade-element closed form, an elastic rotor reaching 1P periodicity, the bound on revolutions, the
// observer's frames, and bad options.
#include "bo105_rotor.hpp"
#include "input_error_of.hpp"

#include "rotorsim/analysis/rotor_march.hpp"
#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rotorsim::analysis {
namespace {

using math::kPi;

// A Bo105-sized rigid rotor (the rotor-step test's stiff hover rotor): flat plate (a = 2 pi, cd = 0),
// quasi-steady L-B, incompressible, prescribed uniform inflow lambda, root cut-out e = 0.2.
rotor::RotorOptions stiff_rotor(double theta_tw_rad, double lambda) {
  rotor::RotorOptions o;
  o.radius_m = 4.9;
  o.root_offset_m = 0.3;
  o.root_cutout_m = 0.2 * 4.9;
  o.chord_m = 0.27;
  o.linear_twist_rad = theta_tw_rad;
  o.omega_rad_s = 44.4;
  o.mass_per_length_kg_m = 6.0;
  o.polar_inertia_per_length_kg_m = 0.01;
  o.modes_per_dof = {0, 0, 0};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = {aero::LbMode::QuasiSteady, true};
  o.inflow = rotor::InflowChoice::PrescribedUniform;
  o.prescribed_inflow_ratio = lambda;
  o.speed_of_sound_m_s = 1e9;
  return o;
}

// Stiff blades, prescribed uniform inflow, hover (V = 0), prescribed collective: the march's averaged C_T against
// the blade-element closed form with root cut-out e and linear twist (small angles, no tip loss),
//   C_T = (sigma a / 2) [theta_75 (1 - e^3)/3 + theta_tw ((1 - e^4)/4 - 0.75 (1 - e^3)/3) - lambda (1 - e^2)/2],
// which for e = 0 and no twist is the (sigma a / 2)(theta_75 / 3 - lambda / 2); lambda is hover's momentum
// value sqrt(C_T / 2) of that closed form (fixed point). Tolerance: the 1 % (the small-angle closed form
// against exact flow angles). Rigid blades have no flap or lag: the multi-blade coordinates are identically zero,
// so the march must stop at min_revolutions, periodic, error 0.
TEST(RotorMarch, StiffHoverAveragedThrustMatchesTheBladeElementClosedForm) {
  for (const double theta_tw_deg : {0.0, -8.0})
    for (const double theta_deg : {5.0, 9.0}) {
      const double theta75 = math::deg_to_rad(theta_deg), tw = math::deg_to_rad(theta_tw_deg);
      const double R = 4.9, e = 0.2, sigma = 4 * 0.27 / (kPi * R), a = 2.0 * kPi;
      const auto closed_form = [&](double lambda) {
        return 0.5 * sigma * a *
               (theta75 * (1 - e * e * e) / 3.0 + tw * ((1 - e * e * e * e) / 4.0 - 0.75 * (1 - e * e * e) / 3.0) -
                lambda * (1 - e * e) / 2.0);
      };
      double lambda = 0.03;
      for (int it = 0; it < 200; ++it) lambda = 0.5 * lambda + 0.5 * std::sqrt(closed_form(lambda) / 2.0);
      const rotor::RotorModel m(stiff_rotor(tw, lambda));
      rotor::RotorState st = rotor::make_rotor_state(m);
      rotor::RotorWorkspace ws(m);
      const MarchOptions opt;  // defaults: 4 to 80 revolutions, 1e-4 rad, 2 averaging revolutions
      const MarchResult r = march_to_periodic(m, wind_tunnel_inputs({0.0, 0.0}, {theta75, 0.0, 0.0}), opt, st, ws);
      const double ct_closed = closed_form(lambda), err = std::abs(r.averages.thrust_coefficient - ct_closed) / ct_closed;
      std::printf("stiff hover, theta_75 %.0f deg, twist %.0f deg, lambda %.5f: march C_T %.6f over %d frames after %d "
                  "revolutions (periodic %s, error %.1e rad); closed form %.6f: rel err %.2e (tol 1e-2)\n",
                  theta_deg, theta_tw_deg, lambda, r.averages.thrust_coefficient, r.averaging_frames, r.revolutions,
                  r.periodic ? "yes" : "NO", r.periodicity_error_rad, ct_closed, err);
      EXPECT_LT(err, 1e-2);
      EXPECT_TRUE(r.periodic);
      EXPECT_EQ(r.revolutions, opt.min_revolutions);
      EXPECT_EQ(r.periodicity_error_rad, 0.0);
      EXPECT_NEAR(r.averages.lambda_mean, lambda, 1e-12 * lambda);  // the mean of a constant, round-off
      // C_T's definition: T / (rho pi R^2 (Omega R)^2), by hand.
      EXPECT_NEAR(r.averages.thrust_coefficient, r.averages.thrust_N / (1.225 * kPi * R * R * std::pow(44.4 * R, 2)),
                  1e-12 * r.averages.thrust_coefficient);
    }
}

// The elastic Bo105 rotor (6 flap, 6 lag, 6 torsion modes), prescribed uniform inflow, forward flight mu = 0.2
// with cyclic: the flap and lag respond, so the march must actually wait for the 1P periodicity. Checks: periodic
// within the bound, error below the tolerance; continuing the march from its end state at the same controls
// (a second, independent start) gives averages within the revolution-to-revolution scatter of the discrete rotor
// (its frames do not divide a revolution: 70.76 frames, docs/analysis.md), asserted at 1e-3 of C_T (the trim's
// tolerance; measured 5e-5) and 2e-4 rad of flapping (twice the periodicity tolerance; measured 5e-6 rad).
TEST(RotorMarch, ElasticRotorInForwardFlightReachesOnePerRevPeriodicity) {
  rotor::RotorOptions o = wind_tunnel_options(test::bo105_rotor_options(-1, 0));
  o.prescribed_inflow_ratio = 0.02;
  const rotor::RotorModel m(o);
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  const WindTunnelCondition c = condition_for_advance_ratio(m, 0.2, math::deg_to_rad(-4.0));
  const rotor::RotorInputs in = wind_tunnel_inputs(c, {math::deg_to_rad(6.0), math::deg_to_rad(1.0), math::deg_to_rad(-3.0)});
  const MarchOptions opt;
  const MarchResult r = march_to_periodic(m, in, opt, st, ws);
  const MarchResult again = march_to_periodic(m, in, opt, st, ws);
  const double dct = std::abs(again.averages.thrust_coefficient - r.averages.thrust_coefficient) / r.averages.thrust_coefficient;
  const double dflap = std::max(std::abs(again.averages.flap.cos1 - r.averages.flap.cos1),
                                std::abs(again.averages.flap.sin1 - r.averages.flap.sin1));
  std::printf("elastic Bo105, mu 0.2, prescribed inflow: periodic %s after %d revolutions (error %.2e rad, tol %.0e), "
              "C_T %.6f, beta0 %.3f beta1c %.3f beta1s %.3f deg; marched again from its end: %d revolutions, C_T rel "
              "change %.1e (tol 1e-3), flapping change %.1e rad (tol 2e-4)\n",
              r.periodic ? "yes" : "NO", r.revolutions, r.periodicity_error_rad, opt.periodicity_tolerance_rad,
              r.averages.thrust_coefficient, math::rad_to_deg(r.averages.flap.collective),
              math::rad_to_deg(r.averages.flap.cos1), math::rad_to_deg(r.averages.flap.sin1), again.revolutions, dct, dflap);
  EXPECT_TRUE(r.periodic);
  EXPECT_LT(r.periodicity_error_rad, opt.periodicity_tolerance_rad);
  EXPECT_GT(r.revolutions, opt.min_revolutions);  // the elastic rotor needed more than the minimum
  EXPECT_TRUE(again.periodic);
  EXPECT_LT(dct, 1e-3);
  EXPECT_LT(dflap, 2e-4);
}

// Bounded: a tolerance no discrete rotor meets stops at max_revolutions, periodic = false, the error reported, no
// exception; the frame count is the bound's: frames 0 .. floor(max N) + 2 (the last sample's interpolation)
// plus the window's floor(K N) + 2 frames (trapezoid with a partial last interval), N = 2 pi / (Omega dt).
TEST(RotorMarch, StopsAtMaxRevolutionsWhenNotPeriodic) {
  const rotor::RotorModel m(wind_tunnel_options(test::bo105_rotor_options(-1, 0, {6, 6, 0})));
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  MarchOptions opt;
  opt.min_revolutions = 2;
  opt.max_revolutions = 5;
  opt.periodicity_tolerance_rad = 1e-15;
  opt.averaging_revolutions = 1;
  const MarchResult r =
      march_to_periodic(m, wind_tunnel_inputs({30.0, 0.0}, {math::deg_to_rad(8.0), 0.0, 0.0}), opt, st, ws);
  const double N = 2 * kPi / (m.options().omega_rad_s * m.options().dt_s);
  const long window = static_cast<long>(std::floor(N)) + 2;  // N = 70.76 is not whole
  const long expected_frames = static_cast<long>(std::floor(5 * N)) + 3 + window;
  std::printf("max_revolutions 5, tolerance 1e-15: periodic %s, revolutions %d, error %.2e rad, frames %ld (expected %ld)\n",
              r.periodic ? "yes" : "no", r.revolutions, r.periodicity_error_rad, r.frames, expected_frames);
  EXPECT_FALSE(r.periodic);
  EXPECT_EQ(r.revolutions, 5);
  EXPECT_GT(r.periodicity_error_rad, 0.0);
  EXPECT_EQ(r.frames, expected_frames);
  EXPECT_EQ(r.averaging_frames, window);
}

// The observer sees exactly the averaging window's frames, in order, one frame apart; its frame weights are the
// trapezoid's over exactly K revolutions, written out here: for K N = L + phi frame intervals, 1/2, 1, ..., 1,
// 1/2 + phi - phi^2/2, phi^2/2 (over K N); they sum to 1 and the weighted mean of what it saw is the march's mean.
struct Recorder : FrameObserver {
  std::vector<double> t, w, thrust;
  void frame(double t_s, const rotor::RotorState&, const rotor::RotorWorkspace&, const rotor::RotorOutputs& out) override {
    t.push_back(t_s);
    w.push_back(frame_weight);
    thrust.push_back(out.performance.thrust_N);
  }
};

TEST(RotorMarch, ObserverSeesTheAveragingFramesWithTheTrapezoidWeights) {
  const rotor::RotorModel m(stiff_rotor(0.0, 0.05));
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  Recorder rec;
  const MarchOptions opt;
  const MarchResult r =
      march_to_periodic(m, wind_tunnel_inputs({20.0, 0.0}, {math::deg_to_rad(7.0), 0.0, 0.0}), opt, st, ws, &rec);
  const double KN = opt.averaging_revolutions * 2 * kPi / (44.4 * 0.002);
  const std::size_t L = static_cast<std::size_t>(std::floor(KN));
  const double phi = KN - static_cast<double>(L);
  ASSERT_EQ(rec.t.size(), L + 2);
  double worst_w = 0, sum_w = 0, mean = 0, worst_gap = 0;
  for (std::size_t f = 0; f < rec.t.size(); ++f) {
    const double expected = (f == 0 ? 0.5 : f < L ? 1.0 : f == L ? 0.5 + phi - 0.5 * phi * phi : 0.5 * phi * phi) / KN;
    worst_w = std::max(worst_w, std::abs(rec.w[f] - expected));
    sum_w += rec.w[f];
    mean += rec.w[f] * rec.thrust[f];
    if (f > 0) worst_gap = std::max(worst_gap, std::abs(rec.t[f] - rec.t[f - 1] - 0.002));
  }
  std::printf("observer: %zu frames (window %d; K N = %.3f), weights off by %.1e, sum %.15f, weighted mean %.4f N vs "
              "march %.4f N\n",
              rec.t.size(), r.averaging_frames, KN, worst_w, sum_w, mean, r.averages.thrust_N);
  EXPECT_EQ(static_cast<int>(rec.t.size()), r.averaging_frames);
  EXPECT_LT(worst_w, 1e-15);
  EXPECT_NEAR(sum_w, 1.0, 1e-12);
  EXPECT_LT(worst_gap, 1e-12);
  EXPECT_NEAR(rec.t.front(), 0.002 * static_cast<double>(r.frames - r.averaging_frames), 1e-9);
  EXPECT_NEAR(mean, r.averages.thrust_N, 1e-9 * std::abs(r.averages.thrust_N));
}

TEST(RotorMarch, BadOptionsNameTheField) {
  const rotor::RotorModel m(stiff_rotor(0.0, 0.05));
  rotor::RotorState st = rotor::make_rotor_state(m);
  rotor::RotorWorkspace ws(m);
  const rotor::RotorInputs in = wind_tunnel_inputs({0.0, 0.0}, {0.1, 0.0, 0.0});
  const auto msg = [&](MarchOptions o) { return test::input_error_message([&] { march_to_periodic(m, in, o, st, ws); }); };
  const auto has = [](const std::string& s, const char* w) { return s.find(w) != std::string::npos; };
  MarchOptions o;
  o.min_revolutions = 1;
  EXPECT_TRUE(has(msg(o), "min_revolutions"));
  o = {};
  o.max_revolutions = 3;
  EXPECT_TRUE(has(msg(o), "max_revolutions"));
  o = {};
  o.periodicity_tolerance_rad = 0.0;
  EXPECT_TRUE(has(msg(o), "periodicity_tolerance_rad"));
  o = {};
  o.periodicity_tolerance_rad = std::nan("");
  EXPECT_TRUE(has(msg(o), "periodicity_tolerance_rad"));
  o = {};
  o.averaging_revolutions = 0;
  EXPECT_TRUE(has(msg(o), "averaging_revolutions"));
  rotor::RotorInputs bad = in;
  bad.theta1s_rad = std::nan("");
  EXPECT_TRUE(has(test::input_error_message([&] { march_to_periodic(m, bad, MarchOptions{}, st, ws); }), "theta1s_rad"));
}

}  // namespace
}  // namespace rotorsim::analysis
