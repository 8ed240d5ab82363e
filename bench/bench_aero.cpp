// Benchmarks of the section aerodynamics: one Leishman-Beddoes step per blade element (full,
// attached-only and quasi-steady modes), the batched step of all elements at once (LbBatch) and the
// static table lookup.
#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/aero/lb_batch.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace rotorsim::aero;
using rotorsim::config::load_airfoil;

LbModel model(LbMode mode) {
  AirfoilData d = load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca23012_lb.yaml");
  return LbModel(std::move(d.table), std::move(d.params), {mode, true});
}

// 64 elements (a blade's worth and more) stepped through a dynamic-stall-like history (inputs
// precomputed, so only the step is timed) that takes every branch: separation, vortex, reattachment.
// Time is reported per element step (items_per_second).
constexpr int kSteps = 71;  // 71 x 5.1 deg: a little over one revolution

std::vector<LbInput> history(int elements) {  // step k, element e at [k * elements + e]
  std::vector<LbInput> in(static_cast<std::size_t>(elements * kSteps));
  for (int k = 0; k < kSteps; ++k)
    for (int e = 0; e < elements; ++e) {
      const double psi = 0.0889 * k + 0.01 * e;  // 44.4 rad/s x 2 ms per step
      in[static_cast<std::size_t>(k * elements + e)] = {0.17 + 0.17 * std::sin(psi), 0.17 * 44.4 * std::cos(psi),
                                                        0.2 + 0.006 * e, 60.0 + 2.5 * e, 0.27, 0.002};
    }
  return in;
}

void run(benchmark::State& state, LbMode mode, int elements = 64) {
  const LbModel m = model(mode);
  std::vector<LbState> s(static_cast<std::size_t>(elements));
  const std::vector<LbInput> in = history(elements);
  for (int e = 0; e < elements; ++e) s[static_cast<std::size_t>(e)] = lb_steady_state(m, in[static_cast<std::size_t>(e)]);
  int k = 0;
  double sink = 0.0;
  for (auto _ : state) {
    const LbInput* row = &in[static_cast<std::size_t>(k * elements)];
    for (int e = 0; e < elements; ++e) sink += lb_step(m, s[static_cast<std::size_t>(e)], row[e]).cn;
    benchmark::DoNotOptimize(sink);
    if (++k == kSteps) k = 0;
  }
  state.SetItemsProcessed(state.iterations() * elements);
}

// The same history through LbBatch: one call steps all elements. Args: elements (64 as above; 80 is a
// 4 x 20 rotor), path (1 AVX2, 0 portable SSE2).
void run_batch(benchmark::State& state, LbMode mode) {
  const int n = static_cast<int>(state.range(0));
  const LbBatchPath path = state.range(1) ? LbBatchPath::Avx2 : LbBatchPath::Portable;
  if (path == LbBatchPath::Avx2 && !LbBatch::avx2_available()) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  const LbModel m = model(mode);
  const std::vector<LbInput> in = history(n);
  const std::size_t un = static_cast<std::size_t>(n);
  std::vector<double> soa(5 * un * kSteps);  // field j of step k at [(k * 5 + j) * n]
  for (int k = 0; k < kSteps; ++k)
    for (std::size_t e = 0; e < un; ++e) {
      const LbInput& x = in[static_cast<std::size_t>(k) * un + e];
      const double f[5] = {x.alpha_rad, x.pitch_rate_rad_s, x.mach, x.speed_m_s, x.chord_m};
      for (std::size_t j = 0; j < 5; ++j) soa[(static_cast<std::size_t>(k) * 5 + j) * un + e] = f[j];
    }
  LbBatch b(m, un);
  b.set_path(path);
  for (std::size_t e = 0; e < un; ++e) b.set_steady(e, in[e]);
  std::vector<double> out(7 * un);
  const LbBatchOutput o{&out[0], &out[un], &out[2 * un], &out[3 * un], &out[4 * un], &out[5 * un], &out[6 * un]};
  int k = 0;
  for (auto _ : state) {
    const double* row = &soa[static_cast<std::size_t>(k) * 5 * un];
    b.step({row, row + un, row + 2 * un, row + 3 * un, row + 4 * un}, 0.002, o);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    if (++k == kSteps) k = 0;
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetLabel(path == LbBatchPath::Avx2 ? "avx2" : "portable");
}

void BM_LbStepFull(benchmark::State& st) { run(st, LbMode::Full); }
void BM_LbStepAttachedOnly(benchmark::State& st) { run(st, LbMode::AttachedOnly); }
void BM_LbStepQuasiSteady(benchmark::State& st) { run(st, LbMode::QuasiSteady); }
void BM_LbStepFull80(benchmark::State& st) { run(st, LbMode::Full, 80); }
void BM_LbBatchFull(benchmark::State& st) { run_batch(st, LbMode::Full); }
void BM_LbBatchAttachedOnly(benchmark::State& st) { run_batch(st, LbMode::AttachedOnly); }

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
BENCHMARK(BM_LbStepFull80);
BENCHMARK(BM_LbBatchFull)->ArgNames({"elements", "avx2"})->Args({64, 1})->Args({64, 0})->Args({80, 1})->Args({80, 0});
BENCHMARK(BM_LbBatchAttachedOnly)->ArgNames({"elements", "avx2"})->Args({64, 1})->Args({64, 0})->Args({80, 1})->Args({80, 0});
BENCHMARK(BM_StaticTableLookup);

}  // namespace

BENCHMARK_MAIN();
