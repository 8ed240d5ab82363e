// LCM round trip over memq:// (in process, deterministic): controls in -> latched at the top of the
// next frame; malformed and foreign messages counted; out-of-range values clamped and counted;
// state and applied-input messages out, with frame, controls and config fingerprint.
#include "rotorsim/exec/demo_models.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"

#include "exec_test_support.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

using namespace rotorsim::exec;

namespace {

// Holds frame 0 until the bridge has handed over `expected` commands, so that what frame 1 latches
// does not depend on thread timing.
class GatedModel final : public FrameModel {
 public:
  GatedModel(FrameModel& inner, InputLatch& latch, std::int64_t expected) : inner_(inner), latch_(latch), expected_(expected) {}
  std::string_view name() const override { return inner_.name(); }
  ControlInputs initial_controls() const override { return inner_.initial_controls(); }
  void reset() override { inner_.reset(); steps_ = 0; }
  void step(const ControlInputs& u, double t, double dt) override {
    if (steps_++ == 0) {
      entered.store(true);  // frame 0 is latched: inputs published from now on take effect at frame 1
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (latch_.offered() < expected_ && std::chrono::steady_clock::now() < until) std::this_thread::yield();
      // Then give the bridge a moment to count the malformed messages published after the valid ones.
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    inner_.step(u, t, dt);
  }
  void outputs(VehicleOutputs& y) const override { inner_.outputs(y); }
  std::atomic<bool> entered{false};

 private:
  std::size_t do_state_size() const override { return inner_.state_size(); }
  void do_save_state(std::span<double> x) const override { inner_.save_state(x); }
  void do_restore_state(std::span<const double> x) override { inner_.restore_state(x); }
  FrameModel& inner_;
  InputLatch& latch_;
  std::int64_t expected_;
  std::int64_t steps_ = 0;
};

struct Collector {
  std::mutex m;
  std::vector<rotorsim_lcm::rotorsim_state_t> states;
  std::vector<rotorsim_lcm::rotorsim_controls_t> applied;
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const rotorsim_lcm::rotorsim_state_t* s) {
    std::lock_guard<std::mutex> g(m);
    states.push_back(*s);
  }
  void on_applied(const lcm::ReceiveBuffer*, const std::string&, const rotorsim_lcm::rotorsim_controls_t* c) {
    std::lock_guard<std::mutex> g(m);
    applied.push_back(*c);
  }
};

rotorsim_lcm::rotorsim_controls_t controls(std::int64_t seq, double lateral) {
  rotorsim_lcm::rotorsim_controls_t c{};
  c.sequence = seq;
  c.source_id = 77;
  c.collective_pct = 40.0;
  c.longitudinal_pct = 50.0;
  c.lateral_pct = lateral;
  c.pedal_pct = 50.0;
  c.apply_frame = -1;
  return c;
}

}  // namespace

TEST(LcmMemq, ControlsInStateOutMalformedCountedOutOfRangeClamped) {
  const auto cfg = test::load_config(test::source_config());
  const auto& ec = cfg.executive;
  SpringMassDemo inner(test::spring_mass_model(), SpringMassDemoState::Zero());
  InputLatch latch;
  latch.set_initial(inner.initial_controls());
  GatedModel model(inner, latch, 2);
  FakeClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Fast;
  s.pacing.frame_period_ns = ec.frame_period_ns;
  s.state_every_frames = ec.state_every_frames;
  s.publish = true;
  Executive exec(model, clock, latch, s);
  LcmBridgeSettings b;
  b.url = "memq://";
  b.channels = ec.channels;
  b.queue_capacity = ec.lcm_queue_capacity;
  b.config_fingerprint = 0xfeedULL;
  LcmBridge bridge(b, exec, latch);
  exec.set_input_counters(&bridge.malformed(), &bridge.clamped());
  Collector col;
  bridge.lcm().subscribe(ec.channels.state, &Collector::on_state, &col);
  bridge.lcm().subscribe(ec.channels.applied_controls, &Collector::on_applied, &col);
  bridge.start();
  // Run the frames on their own thread and publish only once frame 0 has been latched, so the commands
  // deterministically take effect at frame 1 (published earlier, they could all coalesce into frame 0).
  RunResult r;
  std::thread runner([&] { r = exec.run(100); });
  while (!model.entered.load()) std::this_thread::yield();

  auto c1 = controls(1, 150.0);  // out of range: clamped to 100
  bridge.lcm().publish(ec.channels.controls, &c1);
  auto c2 = controls(2, 70.0);   // the latest valid command
  bridge.lcm().publish(ec.channels.controls, &c2);
  const unsigned char garbage[5] = {1, 2, 3, 4, 5};
  bridge.lcm().publish(ec.channels.controls, garbage, sizeof garbage);
  rotorsim_lcm::rotorsim_state_t foreign{};  // another type on the controls channel
  bridge.lcm().publish(ec.channels.controls, &foreign);
  auto c3 = controls(3, std::nan(""));
  bridge.lcm().publish(ec.channels.controls, &c3);

  runner.join();
  bridge.stop();
  std::printf("memq: received %lld valid, malformed %lld (expected 3), clamped %lld (expected 1), state messages %zu "
              "(expected 21), applied %zu (expected 2)\n", static_cast<long long>(latch.offered()),
              static_cast<long long>(bridge.malformed().load()), static_cast<long long>(bridge.clamped().load()),
              col.states.size(), col.applied.size());
  EXPECT_EQ(r.frames, 100);
  EXPECT_EQ(latch.offered(), 2);
  EXPECT_EQ(bridge.malformed().load(), 3);
  EXPECT_EQ(bridge.clamped().load(), 1);
  ASSERT_EQ(col.states.size(), 21u);
  ASSERT_EQ(col.applied.size(), 2u);
  EXPECT_EQ(col.applied[0].apply_frame, 0);
  EXPECT_EQ(col.applied[1].apply_frame, 1);  // latched at the top of the frame after it arrived
  EXPECT_EQ(col.applied[1].sequence, 2);
  EXPECT_EQ(col.applied[1].config_fingerprint, 0xfeed);
  const auto& last = col.states.back();
  EXPECT_EQ(last.frame, 100);
  EXPECT_EQ(last.utime, 200000);
  EXPECT_EQ(last.controls_pct[2], 70.0);
  EXPECT_EQ(last.controls_pct[0], 40.0);
  EXPECT_EQ(last.controls_sequence, 2);
  EXPECT_EQ(last.controls_source, 77);
  // Collective 40 % pulls the spring-mass to a = 0.1 * (40 - 50) = -1 m/s^2: it moved up (negative).
  EXPECT_LT(last.position_earth_m[2], 0.0);
  EXPECT_EQ(r.stats.inputs_malformed, 3);
}
