// Benchmark of the whole rotor frame step (rotor_step, rotor/rotor_model.hpp) at the paper's reference
// configuration: 4 blades x 20 elements (equal annuli), the Bo105-like blade of config/blades/bo105.yaml with
// 6 modes per DOF, NACA 0012 through full Leishman-Beddoes (shed-wake lag off, as with dynamic inflow),
// Peters-He with 33 states (argument: 33 or 62), forward flight at 30 m/s with cyclic. The fuselage-induced
// velocity is the caller's (not in this step). Budget: 25 us per frame (issue 14); the Time column is us per frame. The state is restored to a
// saved one every 200 frames (a plain assignment, no allocation) so the run stays on the same trajectory.
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

using namespace rotorsim;
using namespace rotorsim::rotor;

// The rotor first flies 3 s (past the wake's start-up transient, in which Peters-He refactors its gain often),
// then frames 1500-1700 are replayed. Arguments: Peters-He states (33, 62), torsion modes.
constexpr int kSettleFrames = 1500;

RotorOptions bench_options(int states, int torsion_modes) {
  RotorOptions o;
  o.blade_description =
      config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
  o.radius_m = o.blade_description->radius_m;
  o.root_offset_m = o.blade_description->root_offset_m;
  o.root_cutout_m = 0.2 * o.radius_m;
  o.omega_rad_s = o.blade_description->omega_rad_s;
  o.n_blades = 4;
  o.n_elements = 20;
  o.modes_per_dof = {6, 6, torsion_modes};
  o.airfoil = config::load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca0012_lb.yaml");
  o.lb = {aero::LbMode::Full, false};
  o.inflow = InflowChoice::PetersHe;
  o.peters_he.max_harmonic = states == 62 ? 8 : 4;
  o.peters_he.max_power = states == 62 ? 10 : 8;
  return o;
}

RotorInputs bench_inputs() {
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  in.theta1s_rad = math::deg_to_rad(-2.0);
  in.wind_body_m_s = {-30.0, 0.0, 0.0};
  return in;
}

void BM_RotorStep(benchmark::State& state) {
  const RotorOptions o = bench_options(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  const RotorInputs in = bench_inputs();
  for (int n = 0; n < kSettleFrames; ++n) rotor_step(m, in, o.dt_s, st, ws);
  const RotorState saved = st;
  int frame = 0;
  const std::uint64_t refreshes_before = ws.peters_he->refresh_count;
  for (auto _ : state) {
    const RotorOutputs out = rotor_step(m, in, o.dt_s, st, ws);
    benchmark::DoNotOptimize(out);
    if (++frame == 200) {
      frame = 0;
      st = saved;
    }
  }
  // Peters-He refactors its gain when the skew X moved more than its tolerance: a cost that depends on the
  // trajectory (reported so a change of the figure can be traced to it).
  state.counters["gain_refreshes_per_frame"] =
      static_cast<double>(ws.peters_he->refresh_count - refreshes_before) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RotorStep)->Args({33, 6})->Args({62, 6})->Unit(benchmark::kMicrosecond);

// Fixed-count mode for instruction counts (callgrind): `bench_rotor_step --frames=N STATES` flies the same
// 3 s, then N frames of the same replay, and prints the last thrust. Two runs with different N under
// valgrind --tool=callgrind give the instructions per frame as the difference of rotor_step's inclusive
// count over the difference of N (the settling frames cancel).
int fixed_frames(int frames, int states) {
  const RotorOptions o = bench_options(states, 6);
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  const RotorInputs in = bench_inputs();
  for (int n = 0; n < kSettleFrames; ++n) rotor_step(m, in, o.dt_s, st, ws);
  const RotorState saved = st;
  double thrust = 0.0;
  for (int n = 0, frame = 0; n < frames; ++n) {
    thrust = rotor_step(m, in, o.dt_s, st, ws).performance.thrust_N;
    if (++frame == 200) {
      frame = 0;
      st = saved;
    }
  }
  std::printf("%d frames at %d states after %d settling frames: thrust %.17g N\n", frames, states, kSettleFrames, thrust);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]).rfind("--frames=", 0) == 0)
    return fixed_frames(std::stoi(std::string(argv[1]).substr(9)), std::stoi(argv[2]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
