// The batched Leishman-Beddoes step against the scalar lb_step (the validated reference), element by
// element: every output and every state field after every step, over the bench's dynamic-stall
// history, reversed flow and vanishing speed, odd element counts, all modes, both dispatch paths.
//
// Tolerance: none. The batch performs lb_step's floating-point operations in lb_step's order, with
// no FMA (the default build is SSE2-only and the AVX2 kernel is compiled without FMA), the same
// correctly rounded sqrt and division, the same libm sin/cos and the same exp/sin polynomials, so each
// lane must reproduce lb_step bit for bit. Asserting bitwise equality also rules out the failure
// a tolerance could hide: a discrete event (vortex clock start, sigma1 choice, reset) taken
// differently at a rounding-level tie would leave a large difference, but even a rounding-level
// difference fails here. If lb_step is ever changed (e.g. built with FMA contraction), this test
// says so instead of drifting.
#include "aero_test_util.hpp"

#include "alloc_counter.hpp"
#include "rotorsim/aero/lb_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace rotorsim::aero {
namespace {

using Gen = std::function<LbInput(int step, int element)>;  // dt_s of the result is used as given

constexpr double kDt = 0.002;

// The bench's history (bench_aero.cpp): 44.4 rad/s, element e at 0.2 + 0.006 e Mach, 60 + 2.5 e m/s.
LbInput bench_input(int k, int e) {
  const double psi = 0.0889 * k + 0.01 * e;
  return {0.17 + 0.17 * std::sin(psi), 0.17 * 44.4 * std::cos(psi), 0.2 + 0.006 * e, 60.0 + 2.5 * e, 0.27, kDt};
}

// Reversed flow and vanishing speed: alpha sweeping through +-pi (and far beyond, so the wrap is
// exercised), speed through exactly 0 and below the guard, Mach 0 at speed, Mach above the table and
// above kMaxMach, chord varying by element.
LbInput harsh_input(int k, int e) {
  const double t = k * kDt + 0.37 * e;
  LbInput in{};
  in.alpha_rad = 4.0 * std::sin(0.9 * t) + 0.3 * std::sin(13.0 * t);
  in.pitch_rate_rad_s = 4.0 * 0.9 * std::cos(0.9 * t) + 3.9 * std::cos(13.0 * t);
  in.speed_m_s = std::abs(60.0 * std::sin(0.37 * t + 0.2 * e));
  in.mach = in.speed_m_s / 340.0;
  in.chord_m = 0.2 + 0.01 * (e % 7);
  in.dt_s = kDt;
  switch (e % 8) {
    case 0: if (k % 7 == 0) in.speed_m_s = 0.0; break;          // exactly zero (mach stays > 0)
    case 1: in.mach = 0.0; break;                                // incompressible at speed
    case 2: in.mach = 0.93; break;                               // above the 0.9 table row
    case 3: in.mach = 1.3; break;                                // above kMaxMach
    case 4: in.speed_m_s = 0.3 * std::abs(std::sin(t)); break;   // below the 1 m/s guard, Mach scaled
    case 5: in.alpha_rad += 40.0 * std::sin(0.05 * t); break;    // many laps: wrap_pi's reduction
    case 6: in.speed_m_s = 0.0; in.mach = 0.0; break;            // at rest
    default: break;
  }
  return in;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

struct Diff {
  std::size_t compared = 0, mismatches = 0;
  double max_abs = 0.0;
  std::string first;
  void add(double batch, double scalar, const char* what, int step, int element) {
    ++compared;
    if (bits(batch) == bits(scalar)) return;
    ++mismatches;
    const double d = std::abs(batch - scalar);
    if (std::isfinite(d)) max_abs = std::max(max_abs, d);
    if (first.empty()) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s at step %d element %d: batch %.17g scalar %.17g", what, step, element, batch,
                    scalar);
      first = buf;
    }
  }
};

// What the scalar run went through, so a case is known to cover what it claims.
struct Events {
  long vortex_starts = 0, vortex_resets = 0, vortex_passages = 0, cutout_blend = 0, speed_guard = 0, zero_speed = 0,
       wrapped = 0;
};

constexpr const char* kStateNames[LbBatch::kStateFields] = {
    "alpha_rad", "alpha34_rad", "q", "x1", "x2", "i_alpha", "i_q", "i_mq", "k3q",
    "cn_p", "d_p", "f_prime", "d_f", "f_pp", "c_v", "cn_v", "tau_v"};

// Steps n elements `steps` times with the batch (on `path`) and with lb_step, from the steady state
// of step 0, comparing all 7 outputs and all 17 state fields after every step.
Diff compare(const LbModel& m, int n, int steps, const Gen& gen, LbBatchPath path, Events* ev = nullptr) {
  LbBatch b(m, static_cast<std::size_t>(n));
  b.set_path(path);
  std::vector<LbState> s(static_cast<std::size_t>(n));
  for (int e = 0; e < n; ++e) {
    s[static_cast<std::size_t>(e)] = lb_steady_state(m, gen(0, e));
    b.set_state(static_cast<std::size_t>(e), s[static_cast<std::size_t>(e)]);
  }
  const std::size_t un = static_cast<std::size_t>(n);
  std::vector<double> a(un), r(un), mach(un), v(un), c(un);
  std::array<std::vector<double>, 7> o;
  for (auto& x : o) x.assign(un, 0.0);
  const double cutout = m.parameters().cutout_rad, guard = m.parameters().min_speed_m_s;
  Diff d;
  for (int k = 1; k <= steps; ++k) {
    for (int e = 0; e < n; ++e) {
      const LbInput in = gen(k, e);
      const std::size_t i = static_cast<std::size_t>(e);
      a[i] = in.alpha_rad, r[i] = in.pitch_rate_rad_s, mach[i] = in.mach, v[i] = in.speed_m_s, c[i] = in.chord_m;
    }
    b.step({a.data(), r.data(), mach.data(), v.data(), c.data()}, kDt,
           {o[0].data(), o[1].data(), o[2].data(), o[3].data(), o[4].data(), o[5].data(), o[6].data()});
    for (int e = 0; e < n; ++e) {
      const std::size_t i = static_cast<std::size_t>(e);
      LbState& se = s[i];
      const double tau_before = se.tau_v;
      const LbOutput so = lb_step(m, se, {a[i], r[i], mach[i], v[i], c[i], kDt});
      d.add(o[0][i], so.cn, "cn", k, e);
      d.add(o[1][i], so.cc, "cc", k, e);
      d.add(o[2][i], so.cm, "cm", k, e);
      d.add(o[3][i], so.cl, "cl", k, e);
      d.add(o[4][i], so.cd, "cd", k, e);
      d.add(o[5][i], so.cn_circulatory, "cn_circulatory", k, e);
      d.add(o[6][i], so.cn_impulsive, "cn_impulsive", k, e);
      const auto bs = std::bit_cast<std::array<double, LbBatch::kStateFields>>(b.state(i));
      const auto ss = std::bit_cast<std::array<double, LbBatch::kStateFields>>(se);
      for (std::size_t f = 0; f < LbBatch::kStateFields; ++f) d.add(bs[f], ss[f], kStateNames[f], k, e);
      if (ev) {
        if (tau_before <= 0.0 && se.tau_v > 0.0) ++ev->vortex_starts;
        if (tau_before > 0.0 && se.tau_v == 0.0) ++ev->vortex_resets;
        // The step in which the vortex passes the trailing edge (lb_step's 0 < on_chord < 1 branch).
        const double V = std::max(v[i], guard), ds = 2.0 * V * kDt / c[i];
        const double tvl = m.parameters_at(std::min(mach[i], 0.95)).Tvl;
        if (tau_before > 0.0 && tau_before < tvl && tau_before + ds > tvl) ++ev->vortex_passages;
        if (std::abs(wrap_pi(a[i])) > cutout - math::kPi / 36.0) ++ev->cutout_blend;
        if (v[i] < guard) ++ev->speed_guard;
        if (v[i] == 0.0) ++ev->zero_speed;
        if (a[i] < -math::kPi || a[i] >= math::kPi) ++ev->wrapped;
      }
    }
  }
  return d;
}

const char* name(LbBatchPath p) { return p == LbBatchPath::Avx2 ? "avx2" : "portable"; }
const char* name(LbMode m) {
  return m == LbMode::Full ? "full" : m == LbMode::AttachedOnly ? "attached-only" : "quasi-steady";
}

std::vector<LbBatchPath> paths() {
  std::vector<LbBatchPath> p{LbBatchPath::Portable};
  if (LbBatch::avx2_available()) p.push_back(LbBatchPath::Avx2);
  else std::printf("NOTE: this CPU has no AVX2; only the portable path is compared\n");
  return p;
}

void expect_identical(const Diff& d, const std::string& label) {
  std::printf("%-58s compared %8zu values, mismatches %zu, max |batch - scalar| %.3g (tolerance: bitwise equal)\n",
              label.c_str(), d.compared, d.mismatches, d.max_abs);
  EXPECT_GT(d.compared, 0u) << label;
  EXPECT_EQ(d.mismatches, 0u) << label << ": first " << d.first;
}

TEST(LbBatch, BenchHistoryMatchesTheScalarStepBitForBit) {
  for (const char* file : {"naca23012_lb.yaml", "naca0012_lb.yaml"})
    for (LbMode mode : {LbMode::Full, LbMode::AttachedOnly, LbMode::QuasiSteady})
      for (bool shed : {true, false}) {
        const LbModel m = test::load_model(file, {mode, shed});
        for (LbBatchPath path : paths()) {
          Events ev;
          const Diff d = compare(m, 64, 4 * 71, bench_input, path, &ev);  // 4 revolutions
          expect_identical(d, std::string(file) + " " + name(mode) + (shed ? "" : " no-shed-lag") + " 64 el " +
                                  name(path));
          if (mode == LbMode::Full) {  // the history must take the vortex branches it is meant to
            std::printf("    scalar run: %ld vortex starts, %ld passages of the trailing edge, %ld vortex resets\n",
                        ev.vortex_starts, ev.vortex_passages, ev.vortex_resets);
            EXPECT_GT(ev.vortex_starts, 0);
            EXPECT_GT(ev.vortex_passages, 0);
            EXPECT_GT(ev.vortex_resets, 0);
          }
        }
      }
}

TEST(LbBatch, ReversedFlowVanishingSpeedAndOutOfTableMachMatchTheScalarStep) {
  for (const char* file : {"naca23012_lb.yaml", "naca0012_lb.yaml"})
    for (LbMode mode : {LbMode::Full, LbMode::AttachedOnly, LbMode::QuasiSteady}) {
      const LbModel m = test::load_model(file, {mode, true});
      for (LbBatchPath path : paths()) {
        Events ev;
        const Diff d = compare(m, 67, 3000, harsh_input, path, &ev);
        expect_identical(d, std::string(file) + " " + name(mode) + " harsh 67 el " + name(path));
        std::printf("    scalar run: %ld cut-out blends, %ld guarded speeds (%ld exactly 0), %ld alphas outside "
                    "[-pi, pi), %ld vortex starts\n",
                    ev.cutout_blend, ev.speed_guard, ev.zero_speed, ev.wrapped, ev.vortex_starts);
        EXPECT_GT(ev.cutout_blend, 0);
        EXPECT_GT(ev.zero_speed, 0);
        EXPECT_GT(ev.speed_guard, ev.zero_speed);
        EXPECT_GT(ev.wrapped, 0);
      }
    }
}

TEST(LbBatch, ElementCountsThatAreNotAMultipleOfTheVectorWidth) {
  const LbModel m = test::load_model("naca23012_lb.yaml");
  // Mixed: even elements the bench history, odd ones the harsh one, so neighbouring lanes differ.
  const Gen mixed = [](int k, int e) { return e % 2 ? harsh_input(k, e) : bench_input(k, e); };
  for (int n : {1, 2, 3, 4, 5, 7, 67, 80})
    for (LbBatchPath path : paths()) {
      const Diff d = compare(m, n, 400, mixed, path);
      expect_identical(d, "naca23012 full mixed " + std::to_string(n) + " el " + name(path));
    }
}

// The kernel takes a bracket's first forward step as a select and falls back to lb_step's loop, lane by
// lane, when a lane needs a second one. That happens only where cells are wider than the node spacing
// (the 4096-cell cap of a Mach grid): Mach rows 0, 1e-4, 1.5e-4, 0.9 put three rows in the first cell.
TEST(LbBatch, BracketsThatNeedTwoForwardStepsMatchTheScalarStep) {
  AirfoilData d = flat_plate_airfoil(IndicialForm::Compressible);
  const std::vector<double> rows{0.0, 1e-4, 1.5e-4, 0.9};
  d.table = AirfoilTable::flat_plate(0.0, rows, math::kPi / 720.0);
  const LbModel m(std::move(d.table), std::move(d.params), {LbMode::Full, true});
  const ClampedGrid g(rows);  // the grid LbModel brackets the table's Mach rows on
  const Gen gen = [](int k, int e) {
    LbInput in = bench_input(k, e);
    in.mach = 2.2e-4 * (0.5 + 0.5 * std::sin(0.05 * k + 0.3 * e));  // sweeps the first cell's three rows
    return in;
  };
  long two_steps = 0;  // scalar steps needed beyond the first, counted on the grid itself
  for (int k = 1; k <= 400; ++k)
    for (int e = 0; e < 13; ++e) {
      const double v = gen(k, e).mach;
      if (!(v > g.nodes().front()) || v >= g.nodes().back()) continue;
      std::size_t c = static_cast<std::size_t>((v - g.nodes().front()) * g.inv_cell_width());
      c = std::min(c, g.cells().size() - 1);
      std::size_t i = g.cells()[c], n = 0;
      while (i + 2 < g.nodes().size() && g.nodes()[i + 1] <= v) ++i, ++n;
      if (n >= 2) ++two_steps;
    }
  std::printf("Mach brackets needing two forward steps: %ld of %d\n", two_steps, 400 * 13);
  EXPECT_GT(two_steps, 0);
  for (LbBatchPath path : paths()) {
    const Diff diff = compare(m, 13, 400, gen, path);
    expect_identical(diff, std::string("flat plate, Mach rows 1e-4 apart, 13 el ") + name(path));
  }
}

TEST(LbBatch, AnEmptyBatchStepsNothing) {
  const LbModel m = test::load_model("naca23012_lb.yaml");
  LbBatch b(m, 0);
  b.step({nullptr, nullptr, nullptr, nullptr, nullptr}, kDt, {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                                                              nullptr});
  EXPECT_EQ(b.size(), 0u);
}

TEST(LbBatch, StateRoundTripsAndDefaultsToPath) {
  const LbModel m = test::load_model("naca0012_lb.yaml");
  LbBatch b(m, 5);
  std::printf("default path on this CPU: %s (avx2 available: %d)\n", name(b.path()), LbBatch::avx2_available());
  EXPECT_EQ(b.path(), LbBatch::avx2_available() ? LbBatchPath::Avx2 : LbBatchPath::Portable);
  LbState s{};
  auto v = std::bit_cast<std::array<double, LbBatch::kStateFields>>(s);
  for (std::size_t f = 0; f < v.size(); ++f) v[f] = 0.1 * static_cast<double>(f) - 0.77;
  s = std::bit_cast<LbState>(v);
  b.set_state(3, s);
  const LbState back = b.state(3);
  EXPECT_EQ(std::memcmp(&back, &s, sizeof s), 0);
  const LbInput in{0.1, 0.5, 0.4, 136.0, 0.27, kDt};
  b.set_steady(1, in);
  const LbState st = lb_steady_state(m, in), got = b.state(1);
  EXPECT_EQ(std::memcmp(&got, &st, sizeof st), 0);
  if (!LbBatch::avx2_available()) {
    EXPECT_THROW(b.set_path(LbBatchPath::Avx2), std::invalid_argument);
  }
}

// Both paths from the same start give the same bits as each other and on a rerun, and a step
// allocates nothing.
TEST(LbBatch, PathsAgreeRerunsAreBitIdenticalAndAStepAllocatesNothing) {
  for (LbMode mode : {LbMode::Full, LbMode::AttachedOnly, LbMode::QuasiSteady}) {
    const LbModel m = test::load_model("naca23012_lb.yaml", {mode, true});
    constexpr int kN = 67, kSteps = 500;
    std::vector<double> in(5 * kN * kSteps);
    for (int k = 0; k < kSteps; ++k)
      for (int e = 0; e < kN; ++e) {
        const LbInput x = e % 3 ? bench_input(k + 1, e) : harsh_input(k + 1, e);
        const double f[5] = {x.alpha_rad, x.pitch_rate_rad_s, x.mach, x.speed_m_s, x.chord_m};
        for (int j = 0; j < 5; ++j) in[static_cast<std::size_t>((j * kSteps + k) * kN + e)] = f[j];
      }
    auto run = [&](LbBatchPath path, std::size_t* allocations) {
      LbBatch b(m, kN);
      b.set_path(path);
      for (int e = 0; e < kN; ++e) b.set_steady(static_cast<std::size_t>(e), e % 3 ? bench_input(0, e) : harsh_input(0, e));
      std::vector<double> out(static_cast<std::size_t>(7 * kN * kSteps));
      std::vector<double> states;
      states.reserve(LbBatch::kStateFields * kN);
      const rotorsim::test::AllocationCounter counter;
      for (int k = 0; k < kSteps; ++k) {
        auto col = [&](int j) { return &in[static_cast<std::size_t>((j * kSteps + k) * kN)]; };
        double* o = &out[static_cast<std::size_t>(7 * kN * k)];
        b.step({col(0), col(1), col(2), col(3), col(4)}, kDt, {o, o + kN, o + 2 * kN, o + 3 * kN, o + 4 * kN, o + 5 * kN, o + 6 * kN});
      }
      *allocations = counter.count();
      for (int e = 0; e < kN; ++e) {
        const auto v = std::bit_cast<std::array<double, LbBatch::kStateFields>>(b.state(static_cast<std::size_t>(e)));
        states.insert(states.end(), v.begin(), v.end());
      }
      out.insert(out.end(), states.begin(), states.end());
      return out;
    };
    std::size_t alloc_a = 0, alloc_b = 0, alloc_c = 0;
    const auto p1 = run(LbBatchPath::Portable, &alloc_a), p2 = run(LbBatchPath::Portable, &alloc_b);
    std::printf("%s: portable rerun bit-identical %d; allocations in %d steps: %zu, %zu\n", name(mode),
                std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(double)) == 0, kSteps, alloc_a, alloc_b);
    EXPECT_EQ(std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(double)), 0);
    EXPECT_EQ(alloc_a, 0u);
    EXPECT_EQ(alloc_b, 0u);
    if (LbBatch::avx2_available()) {
      const auto x1 = run(LbBatchPath::Avx2, &alloc_c);
      std::size_t alloc_d = 0;
      const auto x2 = run(LbBatchPath::Avx2, &alloc_d);
      std::size_t differ = 0;
      for (std::size_t i = 0; i < p1.size(); ++i) differ += bits(p1[i]) != bits(x1[i]);
      std::printf("%s: avx2 vs portable: %zu of %zu values differ (tolerance: bitwise equal); avx2 rerun "
                  "bit-identical %d; allocations %zu, %zu\n",
                  name(mode), differ, p1.size(), std::memcmp(x1.data(), x2.data(), x1.size() * sizeof(double)) == 0,
                  alloc_c, alloc_d);
      EXPECT_EQ(differ, 0u);
      EXPECT_EQ(std::memcmp(x1.data(), x2.data(), x1.size() * sizeof(double)), 0);
      EXPECT_EQ(alloc_c, 0u);
      EXPECT_EQ(alloc_d, 0u);
    } else {
      std::printf("NOTE: no AVX2 on this CPU: the AVX2 path is not exercised here\n");
    }
  }
}

}  // namespace
}  // namespace rotorsim::aero
