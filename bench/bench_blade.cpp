// Benchmarks of the blade modal analysis: one blade (3 dofs x 6 modes, 20 assumed functions, set-up and
// solve), a 25-speed fan, the solve alone, and mode-shape sampling at one station.
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/blade_config.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace rotorsim::blade;

const BladeDescription& bo105() {
  static const BladeDescription b =
      rotorsim::config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
  return b;
}

// Assembly of the three eigenproblems plus one solve: the "modal analysis of one blade".
void BM_ModalAnalysisOneBlade(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const ModalAnalysis a(bo105(), n);
    benchmark::DoNotOptimize(a.solve(44.4, 6));
  }
}
BENCHMARK(BM_ModalAnalysisOneBlade)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// A fan plot: set-up once, then 25 rotor speeds from 0 to 120 %.
void BM_FanPlot25Speeds(benchmark::State& state) {
  for (auto _ : state) {
    const ModalAnalysis a(bo105(), 20);
    for (int i = 0; i < 25; ++i) benchmark::DoNotOptimize(a.solve(44.4 * 0.05 * i, 6));
  }
}
BENCHMARK(BM_FanPlot25Speeds)->Unit(benchmark::kMillisecond);

void BM_SolveOneSpeed(benchmark::State& state) {
  const ModalAnalysis a(bo105(), 20);
  for (auto _ : state) benchmark::DoNotOptimize(a.solve(44.4, 6));
}
BENCHMARK(BM_SolveOneSpeed)->Unit(benchmark::kMicrosecond);

// One mode at one station (value, slope, curvature): set-up use by the rotor model.
void BM_SampleModeShape(benchmark::State& state) {
  const ModalAnalysis a(bo105(), 20);
  const BladeModes m = a.solve(44.4, 6);
  double r = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m[Dof::Flap].sample(3, r));
    r = r > 4.8 ? 1.0 : r + 0.0173;
  }
}
BENCHMARK(BM_SampleModeShape)->Unit(benchmark::kMicrosecond);

}  // namespace
BENCHMARK_MAIN();
