// Fake-clock tests of pacing (absolute deadlines, scaled, fast), every overrun policy, hold and the
// multi-rate task table. Expected times are worked out by hand in the comments.
#include "rotorsim/exec/executive.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <vector>

using namespace rotorsim::exec;
using rotorsim::config::OverrunPolicy;

namespace {

constexpr std::int64_t kMs = 1'000'000;

// A clock whose wake-ups can be late by a scripted amount and which can call back on each sleep.
class ScriptedClock final : public Clock {
 public:
  std::int64_t now = 0;
  std::vector<std::int64_t> wake_late_ns;
  int sleeps = 0;
  std::function<void(int)> on_sleep;
  std::int64_t now_ns() override { return now; }
  void sleep_until_ns(std::int64_t d) override {
    const std::int64_t late = wake_late_ns.empty() ? 0 : wake_late_ns[static_cast<std::size_t>(sleeps) % wake_late_ns.size()];
    ++sleeps;
    if (d > now) now = d + late;
    if (on_sleep) on_sleep(sleeps);
  }
};

// Spends a scripted compute time per frame on the clock and notes when each frame's step began.
class CostModel final : public FrameModel {
 public:
  CostModel(ScriptedClock& c, std::function<std::int64_t(std::int64_t)> cost) : clock_(c), cost_(std::move(cost)) {
    starts.reserve(100000);
  }
  std::string_view name() const override { return "cost"; }
  ControlInputs initial_controls() const override { return {}; }
  void reset() override { steps = 0; starts.clear(); }
  void step(const ControlInputs&, double t_s, double) override {
    starts.push_back(clock_.now);
    last_t_s = t_s;
    clock_.now += cost_(steps);
    ++steps;
    if (hook) hook(steps);
  }
  void outputs(VehicleOutputs& y) const override { y.position_earth_m[0] = static_cast<double>(steps); }
  std::int64_t steps = 0;
  double last_t_s = 0.0;
  std::vector<std::int64_t> starts;
  std::function<void(std::int64_t)> hook;

 private:
  // State value: the step count (what outputs() reports).
  std::size_t do_state_size() const override { return 1; }
  void do_save_state(std::span<double> x) const override { x[0] = static_cast<double>(steps); }
  void do_restore_state(std::span<const double> x) override { steps = static_cast<std::int64_t>(x[0]); }
  ScriptedClock& clock_;
  std::function<std::int64_t(std::int64_t)> cost_;
};

ExecutiveSettings settings(PacingMode mode, OverrunPolicy p = OverrunPolicy::CatchUp, double rate = 1.0) {
  ExecutiveSettings s;
  s.pacing.mode = mode;
  s.pacing.rate = rate;
  s.pacing.frame_period_ns = 2 * kMs;
  s.pacing.overrun.policy = p;
  s.pacing.overrun.max_catch_up_debt_s = 0.020;
  s.pacing.overrun.abort_consecutive = 1000;
  s.pacing.overrun.abort_overrun_s = 1.0;
  s.queue_capacity = 1024;
  return s;
}

}  // namespace

TEST(Pacing, RealtimeDeadlinesAreAbsoluteSoLateWakeupsDoNotAccumulate) {
  ScriptedClock clock;
  clock.wake_late_ns = {300'000, 50'000, 1'200'000, 0};  // scripted timer lateness
  CostModel model(clock, [](std::int64_t) { return 100'000; });
  InputLatch latch;
  Executive exec(model, clock, latch, settings(PacingMode::Realtime));
  const RunResult r = exec.run(1000);
  ASSERT_EQ(r.frames, 1000);
  // Frame k starts at k * 2 ms + that wake-up's lateness, never the sum of earlier ones.
  std::int64_t worst = 0;
  for (std::int64_t k = 1; k < 1000; ++k) {
    const std::int64_t late = model.starts[static_cast<std::size_t>(k)] - k * 2 * kMs;
    worst = std::max(worst, late);
    ASSERT_GE(late, 0) << k;
    ASSERT_LE(late, 1'200'000) << k;
  }
  std::printf("realtime, scripted wake-up lateness up to 1.2 ms: worst frame-start offset %.3f ms after 1000 frames "
              "(tol 1.2 ms: no accumulation); pacing ratio %.5f\n", worst * 1e-6, r.stats.pacing_ratio);
  EXPECT_EQ(r.stats.overruns, 0);
  EXPECT_NEAR(r.stats.pacing_ratio, 1.0, 0.001);
  EXPECT_NEAR(r.stats.lateness_max_s, 1.2e-3, 1e-5);
  EXPECT_DOUBLE_EQ(model.last_t_s, 999 * 0.002);  // simulated time = frame x period
}

TEST(Pacing, ScaledTimesTenRunsTheSameFramesOnATenTimesFasterGrid) {
  ScriptedClock clock;
  CostModel model(clock, [](std::int64_t) { return 10'000; });
  InputLatch latch;
  ExecutiveSettings st = settings(PacingMode::Scaled, OverrunPolicy::CatchUp, 10.0);
  st.publish = true;
  Executive exec(model, clock, latch, st);
  const RunResult r = exec.run(500);
  StatsSnapshot snap;
  ASSERT_TRUE(exec.stats_out().try_pop(snap));  // frame 0
  ASSERT_TRUE(exec.stats_out().try_pop(snap));  // frame 250, published during the run
  EXPECT_EQ(snap.frame, 250);
  // Frame 249 started at 249 x 0.2 ms and took 10 us: wall 49.81 ms for 500 ms simulated.
  EXPECT_NEAR(snap.pacing_ratio, (249 * 200'000 + 10'000) / 500e6, 1e-12);
  for (std::int64_t k = 0; k < 500; ++k) ASSERT_EQ(model.starts[static_cast<std::size_t>(k)], k * 200'000) << k;
  std::printf("scaled x10: 500 frames of 2 ms started every 0.2 ms wall; pacing ratio %.4f (expected 0.1)\n",
              r.stats.pacing_ratio);
  EXPECT_NEAR(r.stats.pacing_ratio, 0.1, 1e-3);
}

TEST(Pacing, FastModeNeverSleeps) {
  ScriptedClock clock;
  CostModel model(clock, [](std::int64_t) { return 7'000; });
  InputLatch latch;
  Executive exec(model, clock, latch, settings(PacingMode::Fast));
  const RunResult r = exec.run(300);
  EXPECT_EQ(clock.sleeps, 0);
  EXPECT_EQ(clock.now, 300 * 7'000);
  EXPECT_NEAR(r.stats.time_ratio, 7e-6 / 2e-3, 1e-12);
  EXPECT_EQ(r.stats.overruns, 0);
}

TEST(OverrunPolicy, CatchUpRunsLateFramesBackToBackAndReturnsToTheOriginalGrid) {
  ScriptedClock clock;
  // Frame 10 starts at 20 ms and takes 10 ms (ends 30 ms). Frames 11-14 (deadlines 22..28 ms) start
  // at once at 30 ms; frame 15 is on time at 30 ms. Overruns: frames 10, 11, 12, 13 end after the next
  // deadline (30 > 22, 24, 26, 28); frame 14 ends at 30 = deadline 15. Debt 8 ms < 20 ms bound.
  CostModel model(clock, [](std::int64_t k) { return k == 10 ? 10 * kMs : 0; });
  InputLatch latch;
  Executive exec(model, clock, latch, settings(PacingMode::Realtime, OverrunPolicy::CatchUp));
  const RunResult r = exec.run(40);
  for (int k = 11; k <= 15; ++k) EXPECT_EQ(model.starts[k], 30 * kMs) << k;
  EXPECT_EQ(model.starts[20], 40 * kMs);
  EXPECT_EQ(r.stats.overruns, 4);
  EXPECT_EQ(r.stats.longest_overrun_streak, 4);
  EXPECT_EQ(r.stats.debt_clamps, 0);
  EXPECT_EQ(r.frames, 40);
}

TEST(OverrunPolicy, CatchUpDebtIsBoundedByReanchoring) {
  ScriptedClock clock;
  ExecutiveSettings s = settings(PacingMode::Realtime, OverrunPolicy::CatchUp);
  s.pacing.overrun.max_catch_up_debt_s = 0.003;
  // Frame 10 ends at 30 ms, 8 ms past deadline 11 (22 ms) > 3 ms: frame 11's deadline becomes 27 ms,
  // frame 12's 29 ms (both run at once at 30 ms), frame 13 waits for 31 ms.
  CostModel model(clock, [](std::int64_t k) { return k == 10 ? 10 * kMs : 0; });
  InputLatch latch;
  Executive exec(model, clock, latch, s);
  const RunResult r = exec.run(30);
  EXPECT_EQ(model.starts[11], 30 * kMs);
  EXPECT_EQ(model.starts[12], 30 * kMs);
  EXPECT_EQ(model.starts[13], 31 * kMs);
  EXPECT_EQ(model.starts[20], 45 * kMs);  // the grid moved by the forgiven 5 ms
  EXPECT_EQ(r.stats.debt_clamps, 1);
}

TEST(OverrunPolicy, SkipDropsMissedSlotsButSimulatedTimeAdvancesOneFramePerStep) {
  ScriptedClock clock;
  // Frame 10 starts at 20 ms, ends at 25 ms: 3 ms past deadline 11 (22 ms) = 2 slots dropped, frame 11
  // waits for the slot at 26 ms of the same grid; frame k then starts at (k + 2) * 2 ms.
  CostModel model(clock, [](std::int64_t k) { return k == 10 ? 5 * kMs : 0; });
  InputLatch latch;
  Executive exec(model, clock, latch, settings(PacingMode::Realtime, OverrunPolicy::Skip));
  const RunResult r = exec.run(30);
  EXPECT_EQ(model.starts[11], 26 * kMs);
  EXPECT_EQ(model.starts[20], 44 * kMs);
  EXPECT_EQ(r.stats.skipped_slots, 2);
  EXPECT_EQ(r.stats.overruns, 1);
  EXPECT_EQ(r.frames, 30);
  EXPECT_DOUBLE_EQ(model.last_t_s, 29 * 0.002);
}

TEST(OverrunPolicy, AbortAfterNConsecutiveOverruns) {
  ScriptedClock clock;
  ExecutiveSettings s = settings(PacingMode::Realtime, OverrunPolicy::Abort);
  s.pacing.overrun.abort_consecutive = 3;
  // From frame 5 on every frame takes 3 ms of a 2 ms period: frames 5, 6, 7 overrun, abort after frame 7.
  CostModel model(clock, [](std::int64_t k) { return k >= 5 ? 3 * kMs : 0; });
  InputLatch latch;
  Executive exec(model, clock, latch, s);
  const RunResult r = exec.run(100);
  std::printf("abort policy: %s after %lld frames\n", r.abort_reason.c_str(), static_cast<long long>(r.frames));
  EXPECT_EQ(r.end, RunEnd::Aborted);
  EXPECT_EQ(r.frames, 8);
  EXPECT_NE(r.abort_reason.find("3 consecutive overruns"), std::string::npos);
}

TEST(OverrunPolicy, AbortOnASingleOverrunAboveTheBound) {
  ScriptedClock clock;
  ExecutiveSettings s = settings(PacingMode::Realtime, OverrunPolicy::Abort);
  s.pacing.overrun.abort_overrun_s = 0.005;
  // Frame 5: starts 10 ms, ends 20 ms, 8 ms past deadline 6 (12 ms) > 5 ms.
  CostModel model(clock, [](std::int64_t k) { return k == 5 ? 10 * kMs : 0; });
  InputLatch latch;
  Executive exec(model, clock, latch, s);
  const RunResult r = exec.run(100);
  EXPECT_EQ(r.end, RunEnd::Aborted);
  EXPECT_EQ(r.frames, 6);
  EXPECT_NE(r.abort_reason.find("8.000 ms"), std::string::npos) << r.abort_reason;
}

TEST(OverrunPolicy, CatchUpAndSkipNeverAbort) {
  for (OverrunPolicy p : {OverrunPolicy::CatchUp, OverrunPolicy::Skip}) {
    ScriptedClock clock;
    ExecutiveSettings s = settings(PacingMode::Realtime, p);
    s.pacing.overrun.abort_consecutive = 2;
    s.pacing.overrun.abort_overrun_s = 0.001;
    CostModel model(clock, [](std::int64_t) { return 3 * kMs; });
    InputLatch latch;
    Executive exec(model, clock, latch, s);
    const RunResult r = exec.run(50);
    EXPECT_EQ(r.end, RunEnd::Completed);
    EXPECT_EQ(r.frames, 50);
  }
}

TEST(Hold, FreezesSimulatedTimeAndResumesWithoutCatchUp) {
  ScriptedClock clock;
  CostModel model(clock, [](std::int64_t) { return 0; });
  InputLatch latch;
  Executive exec(model, clock, latch, settings(PacingMode::Realtime));
  int hold_sleeps = 0;
  model.hook = [&](std::int64_t steps) {
    if (steps == 10) exec.set_hold(true);
  };
  clock.on_sleep = [&](int) {
    if (exec.frame() == 10 && ++hold_sleeps == 500) exec.set_hold(false);  // ~1 s of wall time held
  };
  const RunResult r = exec.run(20);
  // Frames 0-9 at k * 2 ms; hold from 20 ms (frame 10's slot) for 500 sleeps; frame 10 starts when it ends.
  const std::int64_t resume = model.starts[10];
  EXPECT_GE(resume, 18 * kMs + 500 * 2 * kMs);
  for (int k = 11; k < 20; ++k) EXPECT_EQ(model.starts[k], resume + (k - 10) * 2 * kMs) << k;
  std::printf("hold: %d wall periods held at frame 10; overruns after resume %lld (expected 0); pacing ratio %.4f "
              "(holds excluded, expected 1)\n", hold_sleeps, static_cast<long long>(r.stats.overruns), r.stats.pacing_ratio);
  EXPECT_EQ(r.stats.overruns, 0);
  // Wall time outside the hold: frames 0-9 fill 20 ms before it (the hold starts at frame 10's slot)
  // and frames 10-19 the 20 ms after it (the run ends with the last slot), for 40 ms simulated.
  EXPECT_NEAR(r.stats.pacing_ratio, 40.0 / 40.0, 1e-12);
  EXPECT_DOUBLE_EQ(model.last_t_s, 19 * 0.002);
}

TEST(MultiRate, TasksRunAtIntegerDivisorsOfTheFrameWithTheirOffsets) {
  struct Count {
    std::vector<std::int64_t> frames;
  } every1, every5, every50off7;
  TaskTable t;
  auto fn = [](void* c, std::int64_t f) { static_cast<Count*>(c)->frames.push_back(f); };
  t.add("physics", 1, 0, fn, &every1);
  t.add("state", 5, 0, fn, &every5);
  t.add("loads", 50, 7, fn, &every50off7);
  for (std::int64_t k = 0; k < 1000; ++k) t.run_due(k);
  EXPECT_EQ(every1.frames.size(), 1000u);
  ASSERT_EQ(every5.frames.size(), 200u);
  for (std::size_t i = 0; i < every5.frames.size(); ++i) EXPECT_EQ(every5.frames[i], 5 * static_cast<std::int64_t>(i));
  ASSERT_EQ(every50off7.frames.size(), 20u);
  EXPECT_EQ(every50off7.frames.front(), 7);
  EXPECT_EQ(every50off7.frames.back(), 957);
  EXPECT_THROW(t.add("bad", 4, 4, fn, &every1), std::invalid_argument);
}

TEST(MultiRate, ExecutivePublishesStateAt100HzBladeLoadsAt10HzStatsAt2Hz) {
  ScriptedClock clock;
  CostModel model(clock, [](std::int64_t) { return 0; });
  InputLatch latch;
  ExecutiveSettings s = settings(PacingMode::Fast);
  s.publish = true;
  s.queue_capacity = 4096;
  Executive exec(model, clock, latch, s);
  exec.run(1000);  // 2 s
  int states = 0, loads = 0, stats = 0;
  StateRecord r;
  std::int64_t expected = 0;
  while (exec.state_out().try_pop(r)) {
    EXPECT_EQ(r.frame, expected);
    EXPECT_EQ(r.y.position_earth_m[0], static_cast<double>(r.frame));  // outputs of the state after `frame` steps
    expected += 5;
    ++states;
  }
  while (exec.blade_loads_out().try_pop(r)) ++loads;
  StatsSnapshot st;
  while (exec.stats_out().try_pop(st)) ++stats;
  EXPECT_EQ(states, 201);  // frames 0, 5, ..., 1000
  EXPECT_EQ(loads, 21);    // 0, 50, ..., 1000
  EXPECT_EQ(stats, 5 + 1); // 0, 250, ..., 1000 and the final summary
}

TEST(InputTimeout, SilentInjectorHoldsTheLastInputAndFlagsItStale) {
  ScriptedClock clock;
  CostModel model(clock, [](std::int64_t) { return 0; });
  InputLatch latch;
  ExecutiveSettings s = settings(PacingMode::Fast);
  s.publish = true;
  s.input_timeout_s = 0.1;  // 50 frames
  Executive exec(model, clock, latch, s);
  ControlCommand c;
  c.values.lateral_pct = 66.0;
  c.apply_frame = 10;
  c.source_id = 5;
  latch.offer(c);
  exec.run(200);
  StateRecord r;
  int stale = 0, fresh_after_input = 0;
  while (exec.state_out().try_pop(r)) {
    if (r.frame > 10) {
      EXPECT_EQ(r.input.values.lateral_pct, 66.0) << r.frame;  // the last input holds
    }
    if (r.frame > 10 + 50 + 1) {
      EXPECT_TRUE(r.input_stale) << r.frame;
      ++stale;
    } else {
      EXPECT_FALSE(r.input_stale) << r.frame;
      if (r.frame > 10) ++fresh_after_input;
    }
  }
  EXPECT_GT(stale, 20);
  EXPECT_GT(fresh_after_input, 5);
}
