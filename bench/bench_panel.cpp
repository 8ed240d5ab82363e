// Panel-method benchmarks: rotor-plane operator precompute for ~1600 panels on a 20 x 72 disc grid
// (target <= 2 s) and the run-time lookup per blade element (target <= 50 ns, zero allocations).
#include "alloc_counter.hpp"

#include "rotorsim/panel/robin.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

using namespace rotorsim::panel;

namespace {

std::vector<Panel> robin_panels(int target) {
  SurfaceMesh m = make_robin_mesh(target, 1.014);
  MeshReport rep;
  return build_panels(m, &rep);
}

RotorDiscGrid robin_grid() {
  RotorDiscGrid g;
  g.rotor_radius_m = 1.014;
  for (int i = 0; i < 20; ++i) g.radial_stations_m.push_back(1.014 * (0.2 + 0.8 * (i + 0.5) / 20));
  g.n_azimuth = 72;
  g.hub_position_m = {-0.706, 0.0, -0.3265};  // ROBIN hub estimate, body axes
  g.shaft_tilt_forward_rad = 2.5 * M_PI / 180;
  g.n_skew = 19;
  return g;
}

// The shipped robin_1600 mesh (1612 faces; the warped quads at the pylon junction split: ~1670 panels).
const std::vector<Panel>& panels_1600() {
  static const std::vector<Panel> p = robin_panels(1600);
  return p;
}

void BM_OperatorPrecompute(benchmark::State& state) {
  const auto method = state.range(0) ? SourceMethod::Neumann : SourceMethod::Direct;
  const auto& panels = panels_1600();
  const RotorDiscGrid g = robin_grid();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const SourceBody body(panels, method);
    const RotorPlaneOperator op(body, g);
    bytes = op.memory_bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetLabel(std::string(to_string(method)) + ", " + std::to_string(panels.size()) + " panels, 20 x 72 grid, 19 skews");
  state.counters["operator_MB"] = bytes / 1e6;
}
BENCHMARK(BM_OperatorPrecompute)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

// An 80 kt-like onset (body axes), prepared for the operator.
FuselageOnset cruise_onset(const RotorPlaneOperator& op) {
  FuselageOnset o;
  o.v_air_body = {-28.6, 0.5, 0.25};
  o.omega_body = {0.05, -0.02, 0.01};
  o.w_wake_m_s = 5.0;
  o.wake_skew_rad = 0.7;
  op.prepare(o);
  return o;
}

void BM_LookupPerBladeElement(benchmark::State& state) {
  const RotorDiscGrid g = robin_grid();
  static const RotorPlaneOperator op(SourceBody(panels_1600(), SourceMethod::Direct), g);
  const FuselageOnset o = cruise_onset(op);
  double psi = 0.0;
  std::size_t allocations = 0;
  for (auto _ : state) {
    rotorsim::test::AllocationCounter c;
    // One frame: 4 blades x 20 elements.
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < 20; ++i) benchmark::DoNotOptimize(op.induced_velocity(o, i, psi + b * M_PI / 2));
    psi += 0.0888;
    allocations += c.count();
  }
  state.SetItemsProcessed(state.iterations() * 80);
  state.counters["ns_per_element"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 80, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["allocations"] = static_cast<double>(allocations);
}
BENCHMARK(BM_LookupPerBladeElement);

// The rotor step's lookup: a blade's 20 stations at once (RotorPlaneOperator::induced_velocity_row); arg 0 the
// portable SSE2 path, 1 the AVX2 path (skipped without AVX2).
void BM_LookupRowPerBlade(benchmark::State& state) {
  const bool want_avx2 = state.range(0) == 1;
  if (want_avx2 && !RotorPlaneOperator::avx2_available()) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  const RotorDiscGrid g = robin_grid();
  static const RotorPlaneOperator op(SourceBody(panels_1600(), SourceMethod::Direct), g);
  const FuselageOnset o = cruise_onset(op);
  const auto path = want_avx2 ? RotorPlaneOperator::RowPath::Avx2 : RotorPlaneOperator::RowPath::Portable;
  const int n = std::min(20, op.n_radial());
  double x[20], y[20], z[20];
  double psi = 0.0;
  std::size_t allocations = 0;
  for (auto _ : state) {
    rotorsim::test::AllocationCounter c;
    for (int b = 0; b < 4; ++b) {  // one frame: 4 blades
      op.induced_velocity_row(o, n, psi + b * M_PI / 2, x, y, z, path);
      benchmark::DoNotOptimize(x);
      benchmark::DoNotOptimize(y);
      benchmark::DoNotOptimize(z);
    }
    psi += 0.0888;
    allocations += c.count();
  }
  state.counters["ns_per_element"] = benchmark::Counter(static_cast<double>(state.iterations()) * 4 * n,
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["allocations"] = static_cast<double>(allocations);
}
BENCHMARK(BM_LookupRowPerBlade)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
