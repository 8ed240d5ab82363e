// Unit tests of the modal response and elastic rates: model layout from the blade modal analysis, bad input,
// continuity of the transition across critical damping and across the series/closed-form switch, the
// stencil history start-up, no allocation in a frame, bit-identical reruns.
#include "alloc_counter.hpp"
#include "modal_test_support.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/rotor/elastic_rates.hpp"
#include "rotorsim/rotor/modal_response.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

using namespace rotorsim::rotor;
using namespace rotorsim::rotor::test;
using rotorsim::blade::Dof;

namespace {

ModalParameters mode(double w, double zeta, double mass, Dof dof = Dof::Flap, int number = 1) {
  ModalParameters m;
  m.dof = dof;
  m.number = number;
  m.omega_rad_s = w;
  m.damping_ratio = zeta;
  m.generalised_mass = mass;
  return m;
}


double max_coefficient_difference(const ModeTransition& a, const ModeTransition& b, double h) {
  // Dimensionless (time unit h, unit mass) as in the validation test.
  const double da[8] = {a.q_from_q, a.q_from_qdot / h, a.qdot_from_q * h, a.qdot_from_qdot,
                        a.q_from_Q0 / (h * h), a.q_from_Q1 / (h * h), a.qdot_from_Q0 / h, a.qdot_from_Q1 / h};
  const double db[8] = {b.q_from_q, b.q_from_qdot / h, b.qdot_from_q * h, b.qdot_from_qdot,
                        b.q_from_Q0 / (h * h), b.q_from_Q1 / (h * h), b.qdot_from_Q0 / h, b.qdot_from_Q1 / h};
  double d = 0.0;
  for (int k = 0; k < 8; ++k) d = std::max(d, std::abs(da[k] - db[k]) / std::max(1.0, std::abs(db[k])));
  return d;
}

// A 4-blade, 18-mode model from the Bo105 modal analysis with an arbitrary load history.
struct Frame {
  ModalResponseModel model;
  Eigen::MatrixXd Q0, Q1, qdd, sv, sa;
  explicit Frame(double h) {
    ModalResponseOptions opt;
    opt.dt_s = h;
    model = make_modal_response_model(bo105_modes(), opt);
    Q0 = Q1 = qdd = sv = sa = Eigen::MatrixXd::Zero(model.n_modes(), model.n_blades);
  }
  void loads(int i) {
    for (int b = 0; b < model.n_blades; ++b)
      for (int j = 0; j < model.n_modes(); ++j) {
        Q0(j, b) = 20.0 * std::sin(0.093 * i + 0.7 * b + 0.31 * j);
        Q1(j, b) = 20.0 * std::sin(0.093 * (i + 1) + 0.7 * b + 0.31 * j);
      }
  }
  // One frame of what the rotor will call: advance, record, both kinds of rates.
  void step(ModalState& s, StencilHistory& hist) {
    advance_modes(model, Q0, Q1, s);
    push_sample(hist, s.q);
    modal_acceleration(model, Q1, s, qdd);
    stencil_rates(hist, model.dt_s, sv, sa);
  }
};

}  // namespace

TEST(ModalModel, LaysOutFlapLagTorsionModesFromTheModalAnalysis) {
  ModalResponseOptions opt;
  opt.modes_per_dof = {4, 2, 3};
  opt.damping_ratio = {0.01, 0.02, 0.03};
  opt.n_blades = 5;
  const rotorsim::blade::BladeModes& bm = bo105_modes();
  const ModalResponseModel m = make_modal_response_model(bm, opt);
  ASSERT_EQ(m.n_modes(), 9);
  EXPECT_EQ(m.n_blades, 5);
  EXPECT_EQ(m.first[0], 0);
  EXPECT_EQ(m.first[1], 4);
  EXPECT_EQ(m.first[2], 6);
  EXPECT_EQ(m.count[0], 4);
  EXPECT_EQ(m.count[1], 2);
  EXPECT_EQ(m.count[2], 3);
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < m.count[d]; ++i) {
      const ModalParameters& p = m.modes[m.first[d] + i];
      const rotorsim::blade::Mode& ref = bm[static_cast<Dof>(d)].mode(i);
      EXPECT_EQ(p.dof, static_cast<Dof>(d));
      EXPECT_EQ(p.number, ref.number);
      EXPECT_EQ(p.omega_rad_s, ref.frequency_rad_s);
      EXPECT_EQ(p.generalised_mass, ref.generalised_mass);
      EXPECT_EQ(p.damping_ratio, opt.damping_ratio[d]);
    }
  const ModalState s = make_modal_state(m);
  EXPECT_EQ(s.q.rows(), 9);
  EXPECT_EQ(s.q.cols(), 5);
  EXPECT_EQ(s.q_dot.norm(), 0.0);
  // An explicit list in any order is sorted by DOF, keeping the order within a DOF.
  const ModalResponseModel e = make_modal_response_model(
      {mode(300, 0.01, 1, Dof::Torsion, 1), mode(50, 0.01, 1, Dof::Flap, 1), mode(30, 0.01, 1, Dof::Lag, 1),
       mode(140, 0.01, 1, Dof::Flap, 2)},
      1, kStep2ms);
  EXPECT_EQ(e.modes[0].omega_rad_s, 50);
  EXPECT_EQ(e.modes[1].omega_rad_s, 140);
  EXPECT_EQ(e.modes[2].dof, Dof::Lag);
  EXPECT_EQ(e.modes[3].dof, Dof::Torsion);
}

TEST(ModalModel, RejectsBadInputWithAClearMessage) {
  auto message = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const rotorsim::InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  };
  const std::string m1 = message([] { exact_transition(mode(-1.0, 0.01, 1.0), kStep2ms); });
  const std::string m2 = message([] { exact_transition(mode(10.0, -0.01, 1.0), kStep2ms); });
  const std::string m3 = message([] { exact_transition(mode(10.0, 0.01, 0.0), kStep2ms); });
  const std::string m4 = message([] { exact_transition(mode(10.0, 0.01, 1.0), 0.0); });
  const std::string m5 = message([] { make_modal_response_model({mode(10.0, 0.01, 1.0)}, 0, kStep2ms); });
  const std::string m6 = message([] {
    ModalResponseOptions opt;
    opt.modes_per_dof = {7, 6, 6};
    make_modal_response_model(bo105_modes(), opt);
  });
  const std::string m7 = message([] { exact_transition(mode(std::nan(""), 0.01, 1.0), kStep2ms); });
  for (const std::string& m : {m1, m2, m3, m4, m5, m6, m7}) std::printf("  %s\n", m.c_str());
  EXPECT_NE(m1.find("natural frequency"), std::string::npos);
  EXPECT_NE(m2.find("damping ratio"), std::string::npos);
  EXPECT_NE(m3.find("generalised mass"), std::string::npos);
  EXPECT_NE(m4.find("step"), std::string::npos);
  EXPECT_NE(m5.find("n_blades"), std::string::npos);
  EXPECT_NE(m6.find("7 modes asked for"), std::string::npos);
  EXPECT_NE(m7.find("natural frequency"), std::string::npos);
}

// Two formulas meet at w h = 1 (series below, closed form above) and the closed form has three cases around
// zeta = 1: the coefficients must be continuous there (a jump would be a wrong branch).
TEST(ModalModel, TransitionIsContinuousAcrossCriticalDampingAndTheSeriesSwitch) {
  const double h = kStep20deg;
  for (const double w : {0.5 / h, 3.0 / h}) {  // both branches
    const ModeTransition crit = exact_transition(mode(w, 1.0, 1.0), h);
    for (const double dz : {-1e-9, 1e-9}) {
      const double d = max_coefficient_difference(exact_transition(mode(w, 1.0 + dz, 1.0), h), crit, h);
      char what[128];
      std::snprintf(what, sizeof what, "w h = %.1f: zeta = 1 %+g vs zeta = 1 (coefficients, dimensionless)", w * h, dz);
      EXPECT_TRUE(report(what, d, 1e-8));  // the coefficients' slope in zeta is O(1): a change of 1e-9 moves them ~1e-9
    }
  }
  for (const double zeta : {0.0, 0.02, 0.9}) {
    const double w = 1.0 / h;
    const double d = max_coefficient_difference(exact_transition(mode(w * (1 + 1e-12), zeta, 1.0), h),
                                                exact_transition(mode(w * (1 - 1e-12), zeta, 1.0), h), h);
    char what[128];
    std::snprintf(what, sizeof what, "zeta = %.2f: w h = 1 +- 1e-12 across the series/closed-form switch", zeta);
    EXPECT_TRUE(report(what, d, 1e-11));  // slope O(1) x 2e-12 plus the closed form's round-off near w h = 1
  }
}

TEST(ElasticRatesUnit, StencilRatesNeedFiveSamplesAndGiveZeroOnAConstantHistory) {
  const ModalResponseModel model = make_modal_response_model({mode(50.0, 0.01, 1.0)}, 2, kStep2ms);
  StencilHistory hist = make_stencil_history(model);
  Eigen::MatrixXd q = Eigen::MatrixXd::Constant(1, 2, 0.5), sv = Eigen::MatrixXd::Constant(1, 2, 7.0), sa = sv;
  for (int i = 0; i < 4; ++i) {
    push_sample(hist, q);
    EXPECT_FALSE(stencil_rates(hist, kStep2ms, sv, sa));
  }
  EXPECT_EQ(sv(0, 0), 7.0);
  push_sample(hist, q);
  EXPECT_TRUE(stencil_rates(hist, kStep2ms, sv, sa));
  EXPECT_EQ(sv(0, 1), 0.0);
  EXPECT_EQ(sa(0, 1), 0.0);
}

TEST(ModalFrame, AdvanceRatesAndHistoryAllocateNothing) {
  Frame f(kStep2ms);
  ModalState s = make_modal_state(f.model);
  StencilHistory hist = make_stencil_history(f.model);
  f.loads(0);
  f.step(s, hist);  // warm-up outside the count
  rotorsim::test::AllocationCounter c;
  for (int i = 1; i < 200; ++i) {
    f.loads(i);
    f.step(s, hist);
  }
  std::printf("  199 frames of 4 blades x 18 modes (advance, push, modal and stencil rates): %zu allocations\n",
              c.count());
  EXPECT_EQ(c.count(), 0u);
}

TEST(ModalFrame, RerunsAndCopiedStatesAreBitIdentical) {
  auto run = [](ModalState& s, StencilHistory& hist, Frame& f, int from, int to) {
    for (int i = from; i < to; ++i) {
      f.loads(i);
      f.step(s, hist);
    }
  };
  Frame f(kStep20deg);
  ModalState a = make_modal_state(f.model), b = make_modal_state(f.model);
  StencilHistory ha = make_stencil_history(f.model), hb = make_stencil_history(f.model);
  run(a, ha, f, 0, 700);
  run(b, hb, f, 0, 300);
  ModalState c = b;  // a copy taken mid-run replays exactly
  StencilHistory hc = hb;
  run(b, hb, f, 300, 700);
  run(c, hc, f, 300, 700);
  const auto same = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
  };
  EXPECT_TRUE(same(a.q, b.q) && same(a.q_dot, b.q_dot));
  EXPECT_TRUE(same(a.q, c.q) && same(a.q_dot, c.q_dot));
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(same(ha.q[k], hc.q[k]));
  std::printf("  700 frames twice and from a copy at frame 300: q, q_dot and history bit-identical: %s\n",
              same(a.q, c.q) ? "yes" : "no");
}

// ModalResponseOptions::quasi_static_beyond_nyquist. (a) Which modes: exactly those with w h > 2 (kQuasiStaticOmegaStep;
// the Bo105 modes at 2 ms: lag 4-6 and torsion 4-6; at a 20 deg step every mode above 5.7P), none when off. (b) The response:
// a stiff mode (w = 1000 rad/s, 1 % damping, h = 7.86 ms: w h = 7.9) driven by Q = Q_a sin(nu t), nu = 44.4 rad/s,
// with exact end loads: q is Q/(M w^2) at every step, bit for bit up to one rounding, q' the static response's
// rate over the step, q'' = 0. Against the closed-form steady forced response of the mode, the static one is
// within (nu/w)^2 = 0.2 % (printed): what the quasi-static treatment leaves out.
TEST(ModalQuasiStatic, ModesBeyondNyquistFollowTheirStaticResponse) {
  for (const double h : {0.002, (20.0 / 360.0) * 2.0 * M_PI / 44.4}) {
    ModalResponseOptions opt;
    opt.dt_s = h;
    const ModalResponseModel exact = make_modal_response_model(bo105_modes(), opt);
    opt.quasi_static_beyond_nyquist = true;
    const ModalResponseModel qs = make_modal_response_model(bo105_modes(), opt);
    std::string flagged;
    int count = 0;
    for (int j = 0; j < qs.n_modes(); ++j) {
      const bool beyond = qs.modes[static_cast<std::size_t>(j)].omega_rad_s * h > 2.0;
      EXPECT_EQ(qs.quasi_static[static_cast<std::size_t>(j)] != 0, beyond) << j;
      EXPECT_EQ(exact.quasi_static[static_cast<std::size_t>(j)], 0) << j;
      if (beyond) {
        ++count;
        flagged += std::string(" ") + rotorsim::blade::to_string(qs.modes[static_cast<std::size_t>(j)].dof) + " " +
                   std::to_string(qs.modes[static_cast<std::size_t>(j)].number);
      }
    }
    std::printf("step %.3f ms: %d of %d Bo105 modes quasi-static (w h > 2):%s\n", 1e3 * h, count, qs.n_modes(),
                flagged.c_str());
    EXPECT_GT(count, 0);
    EXPECT_LT(count, qs.n_modes());
  }
  const double h = (20.0 / 360.0) * 2.0 * M_PI / 44.4, w = 1000.0, M = 2.5, nu = 44.4, Qa = 300.0;
  const ModalResponseModel m = make_modal_response_model({mode(w, 0.01, M)}, 1, h, true);
  ASSERT_EQ(m.quasi_static[0], 1);
  ModalState st = make_modal_state(m);
  Eigen::MatrixXd Q0(1, 1), Q1(1, 1), qdd(1, 1);
  const double k = M * w * w;
  double worst_q = 0.0, worst_rate = 0.0, worst_qdd = 0.0, peak = 0.0;
  for (int n = 0; n < 400; ++n) {
    Q0(0, 0) = Qa * std::sin(nu * n * h);
    Q1(0, 0) = Qa * std::sin(nu * (n + 1) * h);
    advance_modes(m, Q0, Q1, st);
    worst_q = std::max(worst_q, std::abs(st.q(0, 0) - Q1(0, 0) / k) / (Qa / k));
    worst_rate = std::max(worst_rate, std::abs(st.q_dot(0, 0) - (Q1(0, 0) - Q0(0, 0)) / (k * h)) / (nu * Qa / k));
    modal_acceleration(m, Q1, st, qdd);
    worst_qdd = std::max(worst_qdd, std::abs(qdd(0, 0)));
    peak = std::max(peak, std::abs(st.q(0, 0)));
  }
  const double steady = (Qa / k) / std::hypot(1.0 - (nu / w) * (nu / w), 2.0 * 0.01 * nu / w);
  std::printf("quasi-static mode (w %.0f rad/s, w h %.2f) under %.1f rad/s forcing: |q - Q/k| max %.1e of Q_a/k, rate "
              "%.1e of nu Q_a/k (tol 1e-14), q'' max %.1e (expected 0); peak q %.6e m against the steady forced "
              "response %.6e m: %.3f %% (the (nu/w)^2 = %.3f %% the quasi-static response leaves out; the sampled peak "
              "can sit below the true one by 1 - cos(nu h / 2) = %.3f %%)\n",
              w, w * h, nu, worst_q, worst_rate, worst_qdd, peak, steady, 100.0 * (1.0 - peak / steady),
              100.0 * (nu / w) * (nu / w), 100.0 * (1.0 - std::cos(0.5 * nu * h)));
  EXPECT_LT(worst_q, 1e-14);
  EXPECT_LT(worst_rate, 1e-12);
  EXPECT_EQ(worst_qdd, 0.0);
  EXPECT_LT(std::abs(1.0 - peak / steady), 2.0 * (nu / w) * (nu / w) + (1.0 - std::cos(0.5 * nu * h)));
  EXPECT_GT(1.0 - peak / steady, 0.0);  // the static response is the smaller: the resonance's amplification is missing
  EXPECT_THROW(quasi_static_transition(mode(0.0, 0.01, 1.0), h), rotorsim::InputError);
}
