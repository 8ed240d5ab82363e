// Benchmark of the whole aircraft frame (aircraft_step, aircraft/aircraft_model.hpp) on config/bo105.yaml as the
// configuration builds it (config/aircraft_options.hpp): the elastic rotor (20 elements, 6 modes per DOF, full L-B,
// wake distortion on), tail rotor, empennage, fuselage loads and the rigid body, trimmed (analysis::trim_aircraft)
// at the speed, then flown from the trim. Arguments: Peters-He states (33: the reference configuration, 62: the
// file's default), fuselage interaction (0 off, 1 direct on the file's 1678-panel mesh), speed in kt. The Time
// column is us per frame; the budget is 40 us (time ratio 0.02 at the 2 ms frame). The state is put back to the
// trimmed one every 200 frames (a plain assignment) so the run stays near the trim.
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_options.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace {

using namespace rotorsim;

void BM_AircraftStep(benchmark::State& state) {
  const config::AircraftConfig c = config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml");
  config::AircraftSwitches s;
  s.inflow_states = static_cast<int>(state.range(0));
  s.fuselage = state.range(1) ? "direct" : "off";
  const aircraft::AircraftModel m(config::build_aircraft_options(c, s).options);
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, analysis::trim_body_state({}, 0.0, 0.0));
  aircraft::AircraftWorkspace ws(m);
  analysis::FlightCondition fc;
  fc.airspeed_m_s = static_cast<double>(state.range(2)) * 0.514444;
  const analysis::AircraftTrimResult trim = analysis::trim_aircraft(m, fc, {}, {}, st, ws);
  const aircraft::AircraftState trimmed = st;
  int frame = 0;
  for (auto _ : state) {
    const aircraft::AircraftOutputs out =
        aircraft::aircraft_step(m, trim.point.controls, Eigen::Vector3d::Zero(), m.dt_s(), st, ws);
    benchmark::DoNotOptimize(out);
    if (++frame == 200) {
      frame = 0;
      st = trimmed;
    }
  }
  state.counters["time_ratio"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * m.dt_s(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AircraftStep)
    ->Args({33, 1, 0})
    ->Args({33, 1, 80})
    ->Args({62, 1, 0})
    ->Args({62, 1, 80})
    ->Args({33, 0, 80})
    ->Args({62, 0, 80})
    ->Unit(benchmark::kMicrosecond);

// The rigid-body stage alone (issue 17's kernel list): one RK4 step of eqs 39-47 with the loads held, the Bo105's
// mass and inertia, a hover-like state and loads.
void BM_RigidBodyRk4Step(benchmark::State& state) {
  const config::AircraftConfig c = config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml");
  config::AircraftSwitches s;
  s.fuselage = "off";
  s.inflow_states = 15;
  const aircraft::AircraftModel m(config::build_aircraft_options(c, s).options);
  aircraft::RigidBodyState body = analysis::trim_body_state({}, 0.05, -0.04);
  const aircraft::RigidBodyState start = body;
  aircraft::BodyForces loads;
  loads.force_N = {-100.0, 50.0, -21500.0};
  loads.moment_N_m = {30.0, -40.0, 10.0};
  int frame = 0;
  for (auto _ : state) {
    aircraft::rigid_body_rk4_step(m.body, loads, 0.002, body);
    benchmark::DoNotOptimize(body);
    if (++frame == 500) {
      frame = 0;
      body = start;
    }
  }
}
BENCHMARK(BM_RigidBodyRk4Step)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
