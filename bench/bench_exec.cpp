// Executive benchmarks: a whole frame (latch, step, tasks, statistics) with the demo rigid body, the
// model step alone, input latching and the SPSC hand-over of a state record.
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/exec/demo_models.hpp"
#include "rotorsim/exec/executive.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace rotorsim::exec;

namespace {
std::unique_ptr<FrameModel> rigid_body() {
  auto a = rotorsim::config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml");
  a.executive.model = rotorsim::config::RunModel::DemoRigidBody;  // the file flies the aircraft (bench_flight)
  return make_configured_model(a);
}
}  // namespace

static void BM_ExecutiveFrameDemoRigidBody(benchmark::State& state) {
  auto model = rigid_body();
  InputLatch latch;
  latch.set_initial(model->initial_controls());
  FakeClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Realtime;  // deadlines and statistics on a fake clock: no real sleeping
  s.publish = false;
  constexpr std::int64_t kFrames = 1000;
  Executive e(*model, clock, latch, s);
  for (auto _ : state) benchmark::DoNotOptimize(e.run(kFrames).frames);
  state.SetItemsProcessed(state.iterations() * kFrames);
}
// One iteration = 1000 frames; time per frame = 1 / items_per_second.
BENCHMARK(BM_ExecutiveFrameDemoRigidBody)->Unit(benchmark::kMicrosecond);

static void BM_DemoRigidBodyStep(benchmark::State& state) {
  auto model = rigid_body();
  ControlInputs u = model->initial_controls();
  u.lateral_pct = 55.0;
  double t = 0.0;
  for (auto _ : state) {
    model->step(u, t, 0.002);
    t += 0.002;
  }
  VehicleOutputs y;
  model->outputs(y);
  benchmark::DoNotOptimize(y.rates_body_rad_s[0]);
}
BENCHMARK(BM_DemoRigidBodyStep);

static void BM_InputLatchWithLiveCommand(benchmark::State& state) {
  InputLatch latch;
  latch.set_initial({});
  ControlCommand c;
  AppliedInput a;
  std::int64_t k = 0;
  for (auto _ : state) {
    c.sequence = k;
    latch.offer(c);
    benchmark::DoNotOptimize(latch.latch(k++, a));
  }
}
BENCHMARK(BM_InputLatchWithLiveCommand);

static void BM_SpscStateRecordPushPop(benchmark::State& state) {
  SpscQueue<StateRecord> q(64);
  StateRecord r, out;
  for (auto _ : state) {
    q.try_push(r);
    benchmark::DoNotOptimize(q.try_pop(out));
  }
}
BENCHMARK(BM_SpscStateRecordPushPop);
BENCHMARK_MAIN();
