// Zero allocations per frame after start-up (counting allocator, frame thread), with every queue,
// the LCM bridge (memq://) and the recorder running; and bit-identical repeated runs.
#include "rotorsim/exec/demo_models.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/recorder.hpp"

#include "alloc_counter.hpp"
#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <rotorsim_lcm/rotorsim_controls_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstring>
#include <thread>

using namespace rotorsim::exec;

namespace {
// Notes this thread's allocation count at step `from` and at the last step.
class AllocationProbe final : public FrameModel {
 public:
  AllocationProbe(FrameModel& inner, std::int64_t from) : inner_(inner), from_(from) {}
  std::string_view name() const override { return inner_.name(); }
  ControlInputs initial_controls() const override { return inner_.initial_controls(); }
  void reset() override { inner_.reset(); steps_ = 0; }
  void step(const ControlInputs& u, double t, double dt) override {
    if (steps_ == from_) at_from = rotorsim::test::allocations_on_this_thread();
    inner_.step(u, t, dt);
    at_last = rotorsim::test::allocations_on_this_thread();
    ++steps_;
  }
  void outputs(VehicleOutputs& y) const override { inner_.outputs(y); }
  std::size_t at_from = 0, at_last = 0;

 private:
  std::size_t do_state_size() const override { return inner_.state_size(); }
  void do_save_state(std::span<double> x) const override { inner_.save_state(x); }
  void do_restore_state(std::span<const double> x) override { inner_.restore_state(x); }
  FrameModel& inner_;
  std::int64_t from_;
  std::int64_t steps_ = 0;
};
}  // namespace

TEST(ZeroAllocation, ExecutiveRunWithAllQueuesAllocatesNothing) {
  RigidBodyDemo model(test::rigid_body_model(), RigidBodyDemoState::Zero());
  InputLatch latch;
  latch.set_initial(model.initial_controls());
  FakeClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Realtime;  // with the fake clock: deadlines, sleeps, statistics all exercised
  s.publish = true;
  s.record_inputs = true;
  s.record_trajectory = true;
  s.queue_capacity = 8192;
  Executive exec(model, clock, latch, s);
  for (int i = 0; i < 20; ++i) {
    ControlCommand c;
    c.values.lateral_pct = 50.0 + i;
    c.apply_frame = 100 * i;
    latch.offer(c);
  }
  rotorsim::test::AllocationCounter c;
  const RunResult r = exec.run(5000);
  std::printf("executive, 5000 frames with publication, recording and 20 input changes: %zu allocations (expected 0)\n",
              c.count());
  EXPECT_EQ(c.count(), 0u);
  EXPECT_EQ(r.frames, 5000);
}

TEST(ZeroAllocation, FramesAllocateNothingWithLcmBridgeAndRecorderThreadsRunning) {
  const auto cfg = test::load_config(test::source_config());
  RigidBodyDemo inner(test::rigid_body_model(), RigidBodyDemoState::Zero());
  AllocationProbe model(inner, 10);
  InputLatch latch;
  latch.set_initial(model.initial_controls());
  MonotonicClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Fast;
  s.publish = true;
  s.record_inputs = true;
  s.record_trajectory = true;
  s.trajectory_every_frames = 1;
  Executive exec(model, clock, latch, s);
  LcmBridgeSettings b;
  b.url = "memq://";
  b.channels = cfg.executive.channels;
  LcmBridge bridge(b, exec, latch);
  Recorder rec(exec, test::temp_path("alloc_inputs.log"), {1, 2'000'000, "demo_rigid_body"},
               test::temp_path("alloc_traj.csv"));
  bridge.start();
  rec.start();
  std::thread injector([&] {
    rotorsim_lcm::rotorsim_controls_t m{};
    for (int i = 0; i < 200; ++i) {
      m.sequence = i;
      m.lateral_pct = 50.0 + (i % 7);
      m.collective_pct = m.longitudinal_pct = m.pedal_pct = 50.0;
      m.apply_frame = -1;
      bridge.lcm().publish(b.channels.controls, &m);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const RunResult r = exec.run(20000);
  injector.join();
  rec.finish(r.frames, "completed");
  bridge.stop();
  const std::size_t n = model.at_last - model.at_from;
  std::printf("frames 10..19999 with LCM bridge, recorder and an injector thread: %zu allocations on the frame thread "
              "(expected 0); %lld inputs received, %lld trajectory rows\n", n,
              static_cast<long long>(latch.offered()), static_cast<long long>(rec.trajectory_rows()));
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(rec.trajectory_rows(), 20001);
}

TEST(Determinism, TwoRunsFromTheSameStateAreBitIdentical) {
  RigidBodyDemo a(test::rigid_body_model(), RigidBodyDemoState::Zero());
  RigidBodyDemo b(test::rigid_body_model(), RigidBodyDemoState::Zero());
  ControlInputs u = a.initial_controls();
  u.lateral_pct = 57.0;
  u.longitudinal_pct = 45.0;
  u.pedal_pct = 52.0;
  for (int k = 0; k < 2000; ++k) {
    a.step(u, k * 0.002, 0.002);
    b.step(u, k * 0.002, 0.002);
  }
  EXPECT_EQ(std::memcmp(a.state().data(), b.state().data(), sizeof(double) * 12), 0);
  a.reset();
  for (int k = 0; k < 2000; ++k) a.step(u, k * 0.002, 0.002);
  EXPECT_EQ(std::memcmp(a.state().data(), b.state().data(), sizeof(double) * 12), 0);
}
