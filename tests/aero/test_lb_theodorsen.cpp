// Validation: harmonic attached flow against Theodorsen's C(k) (exact values of section 5b) and, as a
// second method, against the analytic frequency response of the indicial model itself.
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

#include <complex>

namespace rotorsim::aero {
namespace {

// Amplitude and phase (rad) of x(t) = a sin(wt + phase) fitted over whole cycles.
std::pair<double, double> fit_sine(const std::vector<double>& t, const std::vector<double>& x, double omega,
                                   std::size_t from) {
  double s = 0, c = 0;
  for (std::size_t i = from; i < t.size(); ++i) {
    s += x[i] * std::sin(omega * t[i]);
    c += x[i] * std::cos(omega * t[i]);
  }
  const double n = static_cast<double>(t.size() - from);
  return {2.0 * std::hypot(s, c) / n, std::atan2(c, s)};
}

// Response of the circulatory part to alpha_34 = A sin(wt) (plunge: no pitch rate) or to pitch
// about c/4 (alpha_34 = alpha + q/2), returned as C_N^C amplitude / (C_Na |alpha_34|) and phase.
std::complex<double> circulatory_response(const LbModel& m, double k, bool pitching) {
  const double V = 100.0, c = 1.0, A = math::deg_to_rad(1.0), omega = 2 * k * V / c;
  const double period = math::kTwoPi / omega;
  // Steps of 1/4000 of a cycle; 8 cycles, the last 2 fitted (the slowest lag, 1/0.0455 semichords,
  // has decayed by e^-30 at k = 0.5 and by e^-34 at k = 0.05 after 6 cycles).
  const double dt = period / 4000.0;
  LbInput in{0.0, 0.0, 0.0, V, c, dt};
  LbState s = lb_steady_state(m, in);
  std::vector<double> t, cn;
  for (int i = 1; i <= 8 * 4000; ++i) {
    const double ti = i * dt;
    in.alpha_rad = A * std::sin(omega * ti);
    in.pitch_rate_rad_s = pitching ? A * omega * std::cos(omega * ti) : 0.0;
    t.push_back(ti);
    cn.push_back(lb_step(m, s, in).cn_circulatory);
  }
  const auto [amp, phase] = fit_sine(t, cn, omega, 6 * 4000);
  // alpha_34 = A (sin + k cos) when pitching: amplitude A sqrt(1 + k^2), phase atan(k).
  const double a34 = pitching ? A * std::sqrt(1 + k * k) : A, ph34 = pitching ? std::atan(k) : 0.0;
  return std::polar(amp / (math::kTwoPi * a34), phase - ph34);
}

// The indicial model's own frequency response (section 5b), M = 0: 1 - sum A_i ik/(ik + b_i).
std::complex<double> jones_response(double k) {
  const std::complex<double> ik(0.0, k);
  return 1.0 - 0.165 * ik / (ik + 0.0455) - 0.335 * ik / (ik + 0.3);
}

TEST(LbTheodorsen, CirculatoryLiftMatchesTheodorsenWithinTwoPercentAndTwoDegrees) {
  const LbModel m = test::flat_plate_model(IndicialForm::IncompressibleWagner, LbMode::AttachedOnly);
  const double ks[] = {0.05, 0.1, 0.2, 0.5};
  const std::complex<double> exact[] = {{0.9090, -0.1306}, {0.8319, -0.1723}, {0.7276, -0.1886}, {0.5979, -0.1507}};
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> r = circulatory_response(m, ks[i], false);
    const double amp_err = std::abs(r) / std::abs(exact[i]) - 1.0;
    const double ph_err = math::rad_to_deg(std::arg(r) - std::arg(exact[i]));
    const std::complex<double> j = jones_response(ks[i]);
    const double self_amp = std::abs(r) / std::abs(j) - 1.0, self_ph = math::rad_to_deg(std::arg(r) - std::arg(j));
    std::printf("k = %.2f: |C| model %.4f vs Theodorsen %.4f (%+.2f %%, tol 2 %%), phase %.2f vs %.2f deg (%+.2f, tol 2); "
                "vs analytic Jones response %+.3f %%, %+.3f deg (tol 0.1 %%, 0.1 deg)\n",
                ks[i], std::abs(r), std::abs(exact[i]), 100 * amp_err, math::rad_to_deg(std::arg(r)),
                math::rad_to_deg(std::arg(exact[i])), ph_err, 100 * self_amp, self_ph);
    EXPECT_LT(std::abs(amp_err), 0.02);
    EXPECT_LT(std::abs(ph_err), 2.0);
    EXPECT_LT(std::abs(self_amp), 1e-3);
    EXPECT_LT(std::abs(self_ph), 0.1);
  }
}

TEST(LbTheodorsen, PitchAboutTheQuarterChordActsThroughTheThreeQuarterChordAngle) {
  const LbModel m = test::flat_plate_model(IndicialForm::IncompressibleWagner, LbMode::AttachedOnly);
  const double k = 0.2;
  const std::complex<double> r = circulatory_response(m, k, true), j = jones_response(k);
  std::printf("pitching, k = %.1f: C_N^C / (2 pi alpha_3/4) = %.4f at %.2f deg vs Jones %.4f at %.2f deg\n", k,
              std::abs(r), math::rad_to_deg(std::arg(r)), std::abs(j), math::rad_to_deg(std::arg(j)));
  EXPECT_NEAR(std::abs(r) / std::abs(j), 1.0, 1e-3);
  EXPECT_NEAR(math::rad_to_deg(std::arg(r) - std::arg(j)), 0.0, 0.1);
}

}  // namespace
}  // namespace rotorsim::aero
