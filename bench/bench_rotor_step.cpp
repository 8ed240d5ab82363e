// Benchmark of the whole rotor frame step (rotor_step, rotor/rotor_model.hpp) at the paper's reference
// configuration: 4 blades x 20 elements (equal annuli), the Bo105-like blade of config/blades/bo105.yaml with
// 6 modes per DOF, NACA 0012 through full Leishman-Beddoes (shed-wake lag off, as with dynamic inflow),
// Peters-He with 33 or 62 states (first argument) and the inflow settings of the third (1: config/bo105.yaml's
// `inflow:` section, wake distortion on: the reference; 0: the first benchmark's), forward flight at 30 m/s with cyclic; the fourth argument puts
// the fuselage operator in the step (1: config/bo105.yaml's body). Budget: 25 us per frame (issue 14); the Time column is us per frame. The state is restored to a
// saved one every 200 frames (a plain assignment, no allocation) so the run stays on the same trajectory.
#include "bo105_rotor.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/config/rotor_config.hpp"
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
// then frames 1500-1700 are replayed. Arguments: Peters-He states (33, 62), torsion modes, inflow settings.
constexpr int kSettleFrames = 1500;

// Inflow settings. distortion = 1: config/bo105.yaml's `inflow:` section (wake distortion on with its K_Re schedule
// and time constants, skew refresh tolerance 5e-3): the reference configuration of issue 14. distortion = 0: the
// first benchmark's settings (PetersHeOptions defaults: distortion off, so X follows the 4/rev ripple of lambda_m,
// tolerance 1e-3), kept for comparison with the figures measured before.
void set_inflow(RotorOptions& o, int states, int distortion) {
  o.peters_he.max_harmonic = states == 62 ? 8 : 4;
  o.peters_he.max_power = states == 62 ? 10 : 8;
  if (distortion == 0) return;
  const inflow::PetersHeOptions c =
      config::peters_he_options(config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml").inflow);
  o.peters_he.distortion = c.distortion;
  o.peters_he.skew_refresh_tolerance = c.skew_refresh_tolerance;
  o.peters_he.min_mass_flow = c.min_mass_flow;
}

// fuselage = 1: the Bo105 stand-in body of config/bo105.yaml (its mesh and rotor-plane grid, direct method) under
// the rotor, whose hub, shaft tilt and root cut-out then follow config/bo105.yaml's main_rotor (so the grid's stations
// are the element centres). The operator is built once per process (its cost is start-up, not frame).
std::shared_ptr<const panel::RotorPlaneOperator> bo105_fuselage() {
  static const std::shared_ptr<const panel::RotorPlaneOperator> op = [] {
    const config::AircraftConfig a = config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml");
    return std::make_shared<const panel::RotorPlaneOperator>(config::build_fuselage_flow(a.fuselage_mesh, a.main_rotor).op);
  }();
  return op;
}

RotorOptions bench_options(int states, int torsion_modes, int distortion, int fuselage = 0) {
  RotorOptions o;
  test::use_bo105_blade(o);
  o.n_blades = 4;
  o.n_elements = 20;
  o.modes_per_dof = {6, 6, torsion_modes};
  o.airfoil = config::load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca0012_lb.yaml");
  o.lb = {aero::LbMode::Full, false};
  o.inflow = InflowChoice::PetersHe;
  set_inflow(o, states, distortion);
  if (fuselage) {
    const config::MainRotorConfig r = config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml").main_rotor;
    o.root_cutout_m = r.root_cutout_m;
    o.hub.hub_position_body_m = r.hub_position_m;
    o.hub.shaft_tilt_forward_rad = r.shaft_tilt_forward_rad;
    o.fuselage = bo105_fuselage();
  }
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
  const RotorOptions o = bench_options(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                       static_cast<int>(state.range(2)), static_cast<int>(state.range(3)));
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
  int interpolated = 0;  // elements between the operator's radial stations (radial interpolation, the slower lookup)
  for (const int i : m.fuselage_radial_index) interpolated += i < 0 ? 1 : 0;
  state.counters["fuselage_interpolated_elements"] = interpolated;
  state.counters["gain_refreshes_per_frame"] =
      static_cast<double>(ws.peters_he->refresh_count - refreshes_before) / static_cast<double>(state.iterations());
}
// Arguments: Peters-He states, torsion modes, inflow settings (1 = the reference configuration, 0 = as first measured),
// fuselage (1 = the Bo105 stand-in body's operator in the step: the reference configuration is 33, 6, 1, 1).
BENCHMARK(BM_RotorStep)
    ->Args({33, 6, 1, 1})
    ->Args({62, 6, 1, 1})
    ->Args({33, 6, 1, 0})
    ->Args({62, 6, 1, 0})
    ->Args({33, 6, 0, 0})
    ->Args({62, 6, 0, 0})
    ->Unit(benchmark::kMicrosecond);

// Fixed-count mode for instruction counts (callgrind): `bench_rotor_step --frames=N STATES [INFLOW]` flies the same
// 3 s, then N frames of the same replay, and prints the last thrust. Two runs with different N under
// valgrind --tool=callgrind give the instructions per frame as the difference of rotor_step's inclusive
// count over the difference of N (the settling frames cancel).
int fixed_frames(int frames, int states, int distortion) {
  const RotorOptions o = bench_options(states, 6, distortion);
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
  if (argc >= 3 && std::string(argv[1]).rfind("--frames=", 0) == 0)
    return fixed_frames(std::stoi(std::string(argv[1]).substr(9)), std::stoi(argv[2]), argc > 3 ? std::stoi(argv[3]) : 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
