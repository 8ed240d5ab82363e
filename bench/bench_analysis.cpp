// Benchmark of one isolated-rotor trim (analysis/rotor_trim.hpp) at mu = 0.2, alpha_s = -4 deg, C_T = 0.005 with
// zero first-harmonic flapping, at the paper's reference configuration (the Bo105 rotor of
// tests/support/bo105_rotor.hpp: 4 x 20 elements, 6 modes per DOF, NACA 0012 through full L-B, Peters-He 33 states),
// from a no-circulation wake and the guess theta0 8 deg, theta1s -2 deg. Issue 14's goal: <= 2 s. The Time column
// is ms per trim (wall and CPU); the counters give the machine-independent work (rotor steps, marches, iterations).
#include "bo105_rotor.hpp"

#include "rotorsim/analysis/rotor_trim.hpp"
#include "rotorsim/math/units.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace rotorsim;

void BM_TrimMu02(benchmark::State& state) {
  const rotor::RotorModel m(analysis::wind_tunnel_options(test::bo105_rotor_options(4, 8)));
  rotor::RotorWorkspace ws(m);
  const analysis::WindTunnelCondition c = analysis::condition_for_advance_ratio(m, 0.2, math::deg_to_rad(-4.0));
  const analysis::RotorTrimTarget target{0.005, analysis::MomentTarget::Flapping, 0.0, 0.0};
  analysis::RotorTrimResult r;
  for (auto _ : state) {
    rotor::RotorState st = rotor::make_rotor_state(m);
    r = analysis::trim_rotor(m, c, target, analysis::RotorTrimOptions{}, {math::deg_to_rad(8.0), 0.0, math::deg_to_rad(-2.0)},
                             st, ws);
    benchmark::DoNotOptimize(r);
  }
  state.counters["rotor_steps"] = static_cast<double>(r.frames);
  state.counters["marches"] = r.residual_evaluations;
  state.counters["iterations"] = r.iterations;
  // CPU time per rotor step, the solver's share included (the machine is shared: CPU time, not wall).
  state.counters["cpu_per_step"] = benchmark::Counter(
      static_cast<double>(r.frames), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrimMu02)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
BENCHMARK_MAIN();
