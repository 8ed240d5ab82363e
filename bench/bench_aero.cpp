// Benchmarks of the section aerodynamics: one Leishman-Beddoes step per blade element (full,
// attached-only and quasi-steady modes) and the static table lookup.
#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace rotorsim::aero;

LbModel model(LbMode mode) {
  AirfoilData d = load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca23012_lb.yaml");
  return LbModel(std::move(d.table), std::move(d.params), {mode, true});
}

// 64 elements (a blade's worth and more) stepped through a dynamic-stall-like history (inputs
// precomputed, so only the step is timed) that takes every branch: separation, vortex, reattachment.
// Time is reported per element step (items_per_second).
void run(benchmark::State& state, LbMode mode) {
  const LbModel m = model(mode);
  constexpr int kElements = 64, kSteps = 71;  // 71 x 5.1 deg: a little over one revolution
  std::vector<LbState> s(kElements);
  std::vector<LbInput> in(static_cast<std::size_t>(kElements * kSteps));
  for (int k = 0; k < kSteps; ++k)
    for (int e = 0; e < kElements; ++e) {
      const double psi = 0.0889 * k + 0.01 * e;  // 44.4 rad/s x 2 ms per step
      in[static_cast<std::size_t>(k * kElements + e)] = {0.17 + 0.17 * std::sin(psi), 0.17 * 44.4 * std::cos(psi),
                                                         0.2 + 0.006 * e, 60.0 + 2.5 * e, 0.27, 0.002};
    }
  for (int e = 0; e < kElements; ++e) s[static_cast<std::size_t>(e)] = lb_steady_state(m, in[static_cast<std::size_t>(e)]);
  int k = 0;
  double sink = 0.0;
  for (auto _ : state) {
    const LbInput* row = &in[static_cast<std::size_t>(k * kElements)];
    for (int e = 0; e < kElements; ++e) sink += lb_step(m, s[static_cast<std::size_t>(e)], row[e]).cn;
    benchmark::DoNotOptimize(sink);
    if (++k == kSteps) k = 0;
  }
  state.SetItemsProcessed(state.iterations() * kElements);
}

void BM_LbStepFull(benchmark::State& st) { run(st, LbMode::Full); }
void BM_LbStepAttachedOnly(benchmark::State& st) { run(st, LbMode::AttachedOnly); }
void BM_LbStepQuasiSteady(benchmark::State& st) { run(st, LbMode::QuasiSteady); }

void BM_StaticTableLookup(benchmark::State& state) {
  const LbModel m = model(LbMode::QuasiSteady);
  double a = 0.0, sink = 0.0;
  for (auto _ : state) {
    a += 0.0123;
    if (a > 3.0) a -= 6.0;
    sink += m.table().lookup(a, 0.45).cl;
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_LbStepFull);
BENCHMARK(BM_LbStepAttachedOnly);
BENCHMARK(BM_LbStepQuasiSteady);
BENCHMARK(BM_StaticTableLookup);

}  // namespace

BENCHMARK_MAIN();
