// Fault injection in the executive (issue 18, item 5): a divergent model, an injector that dies, LCM unavailable
// at start or lost during a run, a message flood, a stalled logging consumer, a replay of another model. Each
// test checks what must survive (every frame flown, the last input held, the records complete or their losses
// counted) against counts worked out by hand from the queue capacities and the schedule.
#include "rotorsim/exec/demo_models.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/exec/input_log.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/recorder.hpp"
#include "rotorsim/exec/run_session.hpp"

#include "exec_test_support.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

using namespace rotorsim::exec;

namespace {

// A demo model whose outputs turn non-finite from frame `bad_from` on (as a model would whose state blew up
// without the model noticing): the executive's guard must catch it, whatever the model.
class PoisonedModel final : public FrameModel {
 public:
  PoisonedModel(FrameModel& inner, std::int64_t bad_from) : inner_(inner), bad_from_(bad_from) {}
  std::string_view name() const override { return inner_.name(); }
  ControlInputs initial_controls() const override { return inner_.initial_controls(); }
  void reset() override { inner_.reset(); steps_ = 0; }
  void step(const ControlInputs& u, double t, double dt) override {
    inner_.step(u, t, dt);
    ++steps_;
  }
  void outputs(VehicleOutputs& y) const override {
    inner_.outputs(y);
    if (steps_ >= bad_from_) y.rates_body_rad_s[1] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  std::size_t do_state_size() const override { return inner_.state_size(); }
  void do_save_state(std::span<double> x) const override { inner_.save_state(x); }
  void do_restore_state(std::span<const double> x) override { inner_.restore_state(x); }
  FrameModel& inner_;
  std::int64_t bad_from_;
  std::int64_t steps_ = 0;
};

rotorsim_lcm::rotorsim_controls_t controls(std::int64_t seq, double lateral, std::int64_t apply_frame = -1) {
  rotorsim_lcm::rotorsim_controls_t c{};
  c.sequence = seq;
  c.source_id = 99;
  c.collective_pct = 50.0;
  c.longitudinal_pct = 50.0;
  c.lateral_pct = lateral;
  c.pedal_pct = 50.0;
  c.apply_frame = apply_frame;
  return c;
}

// A demo-model config publishing on memq:// (in process).
std::string memq_config() {
  return test::config_variant("faults_memq.yaml", "  lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"",
                              "  lcm_url: \"memq://\"");
}

std::FILE* message_file(const std::string& name) {
  std::FILE* f = std::fopen(test::temp_path(name).c_str(), "w+");
  EXPECT_NE(f, nullptr);
  return f;
}

}  // namespace

// The case: the demonstration body held at +50 % lateral stick. Its roll acceleration is constant, the
// gyroscopic terms grow with p^2 and the state goes NaN at t = 383.78 s (the figure). With the physical
// limits off, the guard must stop the run on the first non-finite output; with them on (100 rad/s), earlier.
TEST(Faults, DemoHeldAtFiftyPercentLateralStopsAtTheFirstNonFiniteState) {
  RigidBodyDemo model(test::rigid_body_model(), RigidBodyDemoState::Zero());
  for (bool limits : {false, true}) {
    InputLatch latch;
    ControlInputs u = model.initial_controls();
    u.lateral_pct = 100.0;  // +50 % of travel from centre
    latch.set_initial(u);
    FakeClock clock;
    ExecutiveSettings s;
    s.pacing.mode = PacingMode::Fast;
    s.record_trajectory = true;
    s.trajectory_every_frames = 500;  // 1 s rows: 600 at most, inside the queue
    if (!limits) s.max_speed_m_s = s.max_rate_rad_s = std::numeric_limits<double>::infinity();
    Executive exec(model, clock, latch, s);
    const RunResult r = exec.run(300'000);  // 600 s
    const double t_s = static_cast<double>(r.frames) * 0.002;
    std::printf("+50 %% lateral, limits %s: %s after %lld frames (t = %.3f s): %s\n", limits ? "on" : "off",
                r.end == RunEnd::Diverged ? "diverged" : "NOT diverged", static_cast<long long>(r.frames), t_s,
                r.abort_reason.c_str());
    ASSERT_EQ(r.end, RunEnd::Diverged);
    EXPECT_TRUE(r.diverged_by_guard);
    EXPECT_EQ(r.diverged_input.values.lateral_pct, 100.0);
    if (!limits) {
      EXPECT_NE(r.abort_reason.find("not finite"), std::string::npos);
      // The issue saw NaN at 383.78 s; our step lands the first non-finite output in that frame.
      EXPECT_NEAR(t_s, 383.78, 0.01);
    } else {
      // p = (M / I_xx) t roughly, 3.5 rad/s^2 at 50 % (the config's 0.7 rad/s^2 per 10 %): 100 rad/s near 28.6 s;
      // the product of inertia and the gyroscopic terms move it by a few seconds at most.
      EXPECT_NE(r.abort_reason.find("max_rate_rad_s"), std::string::npos);
      EXPECT_GT(t_s, 20.0);
      EXPECT_LT(t_s, 40.0);
    }
    // Nothing non-finite reached the records.
    StateRecord rec;
    std::int64_t rows = 0;
    while (exec.trajectory_record().try_pop(rec)) {
      ++rows;
      for (double v : rec.y.rates_body_rad_s) ASSERT_TRUE(std::isfinite(v));
      for (double v : rec.y.euler_rad) ASSERT_TRUE(std::isfinite(v));
      EXPECT_LT(rec.frame, r.frames + 1);
    }
    EXPECT_EQ(rows, r.frames / 500 + 1);
  }
}

// Any frame model: outputs that turn non-finite at frame 400 stop the run there, nothing of frame 400 is
// published or recorded, the session dumps the state and the inputs and ends the input log "diverged".
TEST(Faults, TheGuardCatchesANonFiniteOutputOfAnyModel) {
  RigidBodyDemo inner(test::rigid_body_model(), RigidBodyDemoState::Zero());
  PoisonedModel model(inner, 400);
  InputLatch latch;
  latch.set_initial(model.initial_controls());
  FakeClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Realtime;
  s.publish = true;
  s.record_trajectory = true;
  s.trajectory_every_frames = 1;
  Executive exec(model, clock, latch, s);
  const RunResult r = exec.run(1000);
  std::printf("poisoned outputs from step 400: end %d after %lld frames: %s\n", static_cast<int>(r.end),
              static_cast<long long>(r.frames), r.abort_reason.c_str());
  ASSERT_EQ(r.end, RunEnd::Diverged);
  EXPECT_EQ(r.frames, 399);  // frames 0..398 completed; the step of frame 399 is the 400th
  EXPECT_NE(r.abort_reason.find("rates_body_rad_s[1] = nan"), std::string::npos);
  StateRecord rec;
  std::int64_t rows = 0, last = -1;
  while (exec.trajectory_record().try_pop(rec)) {
    ++rows;
    last = rec.frame;
    ASSERT_TRUE(std::isfinite(rec.y.rates_body_rad_s[1]));
  }
  EXPECT_EQ(rows, 400);  // frames 0..399 (the state after 399 steps)
  EXPECT_EQ(last, 399);
  std::int64_t states = 0;
  while (exec.state_out().try_pop(rec)) {
    ++states;
    ASSERT_TRUE(std::isfinite(rec.y.rates_body_rad_s[1]));
  }
  EXPECT_EQ(states, 399 / 5 + 1);
}

// The whole session with the divergent demo (CLI-equivalent options): exit 3 is RunEnd::Diverged with a dump and
// a flushed "diverged" log; the trajectory holds only finite numbers.
TEST(Faults, SessionWithTheDivergentDemoDumpsAndFlushes) {
  const std::string scen = test::temp_path("faults_plus50.yaml");
  {
    std::FILE* f = std::fopen(scen.c_str(), "w");
    std::fprintf(f, "scenario:\n  description: +50 %% lateral held\n  duration_s: 600\n  controls: relative_to_initial\n"
                    "  events:\n    - {time_s: 0.0, lateral_pct: 50.0}\n");
    std::fclose(f);
  }
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.mode = PacingMode::Fast;
  o.scenario_path = scen;
  o.record_path = test::temp_path("faults_div.log");
  o.out_path = test::temp_path("faults_div.csv");
  RunSession session(o);
  const RunReport rep = session.run();
  std::printf("%s", format_summary(rep, o.mode).c_str());
  ASSERT_EQ(rep.result.end, RunEnd::Diverged);
  const std::string dump = test::read_file(rep.divergence_dump_path);
  EXPECT_NE(dump.find("divergence guard"), std::string::npos);
  EXPECT_NE(dump.find("controls_of_the_failed_step_pct"), std::string::npos);
  EXPECT_NE(dump.find("input 0 "), std::string::npos);
  const std::string log = test::read_file(o.record_path);
  EXPECT_NE(log.find(" diverged\n"), std::string::npos);
  const std::string csv = test::read_file(o.out_path);
  // Data rows only (the header has ",inflow_mean").
  const std::string rows = csv.substr(csv.find('\n'));
  for (const char* bad : {",nan", ",-nan", ",inf", ",-inf"}) EXPECT_EQ(rows.find(bad), std::string::npos) << bad;
  EXPECT_EQ(rep.trajectory_rows, rep.result.frames / 5 + 1);
}

// The injector dies mid-run (its thread stops publishing without a word): the last input holds, the state says
// input_stale after executive.input_timeout_s and the bridge warns once.
TEST(Faults, InjectorKilledMidRunLastInputHoldsWithAWarning) {
  const auto cfg = test::load_config(test::source_config());
  RigidBodyDemo model(test::rigid_body_model(), RigidBodyDemoState::Zero());
  InputLatch latch;
  latch.set_initial(model.initial_controls());
  MonotonicClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Realtime;
  s.publish = true;
  s.input_timeout_s = 0.3;
  s.queue_capacity = 8192;
  Executive exec(model, clock, latch, s);
  std::FILE* msgs = message_file("faults_injector_msgs.txt");
  LcmBridgeSettings b;
  b.url = "memq://";
  b.channels = cfg.executive.channels;
  b.input_timeout_s = s.input_timeout_s;
  b.messages = msgs;
  LcmBridge bridge(b, exec, latch);
  bridge.start();
  std::atomic<bool> killed{false};
  std::thread injector([&] {
    // 50 Hz for 0.4 s, the last command at 57 % lateral, then dead.
    for (int i = 0; i < 20; ++i) {
      auto c = controls(i, 50.0 + (i % 8));
      bridge.lcm().publish(b.channels.controls, &c);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    killed.store(true);
  });
  const RunResult r = exec.run(600);  // 1.2 s
  injector.join();
  bridge.stop();
  std::fflush(msgs);
  const std::string text = test::read_file(test::temp_path("faults_injector_msgs.txt"));
  std::fclose(msgs);
  std::printf("injector killed after 20 messages: %lld frames, last input lateral %.1f %% (sequence %lld), stale %d; "
              "messages:\n%s", static_cast<long long>(r.frames), latch.current().values.lateral_pct,
              static_cast<long long>(latch.current().sequence), r.stats.input_stale ? 1 : 0, text.c_str());
  EXPECT_EQ(r.frames, 600);
  EXPECT_EQ(r.end, RunEnd::Completed);
  EXPECT_EQ(latch.current().sequence, 19);
  EXPECT_EQ(latch.current().values.lateral_pct, 50.0 + 19 % 8);
  EXPECT_TRUE(r.stats.input_stale);  // 0.8 s without input > 0.3 s
  EXPECT_NE(text.find("no control input for more than 0.3 s: holding the last input"), std::string::npos);
}

// LCM unavailable at start (the configured URL; an explicit --lcm would be refused): the sim flies on, warns,
// retries every second and starts publishing when LCM comes back. Then lost during the run: publications fail,
// are counted, and resume when it returns. The frames and the recording are untouched throughout.
TEST(Faults, LcmUnavailableAtStartAndLostDuringARunTheSimFliesOnAndRecovers) {
  LcmFaults faults;
  faults.down.store(true);
  std::FILE* msgs = message_file("faults_lcm_msgs.txt");
  RunOptions o;
  o.config_path = memq_config();
  o.mode = PacingMode::Realtime;
  o.duration_s = 4.0;
  o.lcm_faults = &faults;
  o.messages = msgs;
  o.out_path = test::temp_path("faults_lcm.csv");
  RunSession session(o);
  ASSERT_NE(session.bridge(), nullptr);
  EXPECT_FALSE(session.bridge()->available());
  std::thread net([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    faults.down.store(false);  // LCM returns: the next retry (within 1 s) opens it
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    faults.down.store(true);   // lost during the run
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    faults.down.store(false);  // back
  });
  const RunReport rep = session.run();
  net.join();
  std::fflush(msgs);
  const std::string text = test::read_file(test::temp_path("faults_lcm_msgs.txt"));
  std::fclose(msgs);
  std::printf("%s--- messages:\n%s", format_summary(rep, o.mode).c_str(), text.c_str());
  EXPECT_EQ(rep.result.end, RunEnd::Completed);
  EXPECT_EQ(rep.result.frames, 2000);
  EXPECT_EQ(rep.trajectory_rows, 401);  // the recording does not depend on LCM
  EXPECT_EQ(rep.lcm_lost_events, 2);    // unavailable at start, lost once
  EXPECT_EQ(rep.lcm_recoveries, 2);
  EXPECT_TRUE(rep.lcm_available_at_end);
  // Down for about 1.5-2.5 s at start and 0.5 s later: at 100 Hz of state alone that is over 150 lost publications.
  EXPECT_GT(rep.lcm_publish_failures, 150);
  EXPECT_GT(rep.lcm_published, 100);  // up for about 1 s of the run at least
  EXPECT_EQ(rep.result.stats.publish_drops, 0);  // the bridge kept the queues empty while down
  EXPECT_NE(text.find("flying on without LCM"), std::string::npos);
  EXPECT_NE(text.find("LCM started on 'memq://'"), std::string::npos);
  EXPECT_NE(text.find("LCM lost"), std::string::npos);
  EXPECT_NE(text.find("LCM is back"), std::string::npos);
}

// An LCM URL that cannot be opened (a log file in a directory that does not exist): given explicitly it is
// refused (exit 2); as the configured default the run flies on without it and says so.
TEST(Faults, AnLcmUrlThatCannotBeOpened) {
  const std::string url = "file:///nonexistent-rotorsim-dir/x.lcm?mode=w";
  RunOptions o;
  o.config_path = test::source_config();
  o.mode = PacingMode::Fast;
  o.duration_s = 0.5;
  o.lcm_url = url;
  const std::string m = test::input_error_of([&] { RunSession s(o); });
  EXPECT_NE(m.find("expected LCM to start"), std::string::npos) << m;
  std::FILE* msgs = message_file("faults_badurl_msgs.txt");
  RunOptions d;
  d.config_path = test::config_variant("faults_badurl.yaml", "  lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"",
                                       "  lcm_url: \"" + url + "\"");
  d.mode = PacingMode::Fast;
  d.duration_s = 0.5;
  d.messages = msgs;
  RunSession s(d);
  const RunReport rep = s.run();
  std::fflush(msgs);
  const std::string text = test::read_file(test::temp_path("faults_badurl_msgs.txt"));
  std::fclose(msgs);
  std::printf("configured %s: %s", url.c_str(), text.c_str());
  EXPECT_EQ(rep.result.frames, 250);
  EXPECT_NE(text.find("flying on without LCM"), std::string::npos);
  EXPECT_EQ(rep.lcm_recoveries, 0);
  EXPECT_FALSE(rep.lcm_available_at_end);
}

// A flood of control messages (as fast as one thread can publish) during a paced run: the frame never waits for
// it. Each message ends up applied, coalesced, dropped by the latch or lost in LCM's queue (a gap in the
// sequence), and the counts add up.
TEST(Faults, MessageFloodNeverBlocksTheFrameAndEveryMessageIsAccountedFor) {
  const auto cfg = test::load_config(test::source_config());
  SpringMassDemo model(test::spring_mass_model(), SpringMassDemoState::Zero());
  InputLatch latch(1024, 256);
  latch.set_initial(model.initial_controls());
  MonotonicClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Realtime;
  s.publish = true;
  s.record_inputs = true;
  s.queue_capacity = 4096;
  Executive exec(model, clock, latch, s);
  LcmBridgeSettings b;
  b.url = "memq://";
  b.channels = cfg.executive.channels;
  b.queue_capacity = 2000;
  LcmBridge bridge(b, exec, latch);
  bridge.start();
  const std::int64_t n_next = 100'000, n_stamped = 20'000;
  std::thread flood([&] {
    std::int64_t seq = 0;
    for (std::int64_t i = 0; i < n_next; ++i) {  // "next frame" commands: coalesce into one per frame
      auto c = controls(seq++, 40.0 + static_cast<double>(i % 20));
      bridge.lcm().publish(b.channels.controls, &c);
    }
    for (std::int64_t i = 0; i < n_stamped; ++i) {  // stamped for a frame far ahead: they pile up, then drop
      auto c = controls(seq++, 55.0, 1'000'000'000);
      bridge.lcm().publish(b.channels.controls, &c);
    }
    // A last, paced command: every loss before it shows as a gap in the sequence.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    auto c = controls(seq++, 61.0);
    bridge.lcm().publish(b.channels.controls, &c);
  });
  const RunResult r = exec.run(2500);  // 5 s
  flood.join();
  bridge.stop();
  std::int64_t applied_live = 0;
  AppliedInput a;
  while (exec.input_record().try_pop(a))
    if (a.source_id == 99) ++applied_live;
  const std::int64_t sent = n_next + n_stamped + 1;
  const std::int64_t gaps = bridge.sequence_gaps(), offered = latch.offered();
  std::printf("flood: %lld sent, %lld received, %lld missing from the sequence (LCM queue), %lld applied, %lld coalesced, "
              "%lld dropped by the latch; %lld frames, compute max %.1f us, overruns %lld\n",
              static_cast<long long>(sent), static_cast<long long>(offered), static_cast<long long>(gaps),
              static_cast<long long>(applied_live), static_cast<long long>(latch.coalesced()),
              static_cast<long long>(latch.dropped()), static_cast<long long>(r.frames), r.stats.compute_max_s * 1e6,
              static_cast<long long>(r.stats.overruns));
  EXPECT_EQ(r.frames, 2500);
  EXPECT_EQ(r.end, RunEnd::Completed);
  EXPECT_EQ(offered + gaps, sent);
  // Stamped commands never apply (their frame is far ahead): the ring (1024) and the pending list (256) hold
  // 1280, the rest is dropped. Those that arrived: offered minus the next-frame ones that arrived.
  const std::int64_t stamped_arrived = offered - (applied_live + latch.coalesced());
  EXPECT_EQ(latch.dropped(), stamped_arrived - 1280);
  EXPECT_EQ(r.stats.inputs_dropped, latch.dropped());
  EXPECT_EQ(latch.current().values.lateral_pct, 61.0);  // the last command still got through
}

// A stalled logging consumer (nobody drains the record queues): a paced frame never waits, the records beyond the
// queue's capacity are dropped and counted exactly; in fast mode the frame waits once (record_wait_ns), then drops.
TEST(Faults, StalledLoggingConsumerNeverBlocksAndDropsAreCounted) {
  for (PacingMode mode : {PacingMode::Realtime, PacingMode::Fast}) {
    RigidBodyDemo model(test::rigid_body_model(), RigidBodyDemoState::Zero());
    InputLatch latch(1024, 256);
    latch.set_initial(model.initial_controls());
    for (int i = 1; i <= 100; ++i) {
      ControlCommand c;
      c.values = model.initial_controls();
      c.values.lateral_pct += i % 2 ? 1.0 : -1.0;
      c.apply_frame = 10 * i;
      c.sequence = i;
      latch.offer(c);
    }
    FakeClock clock;
    ExecutiveSettings s;
    s.pacing.mode = mode;
    s.record_inputs = true;
    s.record_trajectory = true;
    s.queue_capacity = 64;
    s.record_wait_ns = mode == PacingMode::Fast ? 200'000'000 : -1;  // fast: 0.2 s, once
    Executive exec(model, clock, latch, s);
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = exec.run(2000);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Trajectory rows at frames 0, 5, ..., 2000: 401; inputs: the initial one and 100 changes: 101. Queues of 64.
    const std::int64_t expected = (401 - 64) + (101 - 64);
    std::printf("stalled consumer, %s: %lld frames in %.3f s wall, %lld records dropped (expected %lld)\n",
                mode == PacingMode::Fast ? "fast" : "realtime (fake clock)", static_cast<long long>(r.frames), wall_s,
                static_cast<long long>(r.stats.record_drops), static_cast<long long>(expected));
    EXPECT_EQ(r.frames, 2000);
    EXPECT_EQ(r.stats.record_drops, expected);
    // Fast mode waited at most twice (once per queue) 0.2 s; a blocked frame would never have finished.
    EXPECT_LT(wall_s, mode == PacingMode::Fast ? 2.0 : 1.0);
  }
}

// A session whose recorder dropped inputs ends its log "incomplete"; a replay of it is refused, as is a replay
// recorded with another model (naming both).
TEST(Faults, ReplayOfAnotherModelOrOfAnIncompleteLogIsRefused) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.mode = PacingMode::Fast;
  o.duration_s = 0.5;
  o.record_path = test::temp_path("faults_rigid.log");
  {
    RunSession s(o);
    ASSERT_EQ(s.run().result.end, RunEnd::Completed);
  }
  RunOptions r;
  r.config_path = test::config_variant("faults_spring.yaml", "  model: demo_rigid_body ", "  model: demo_spring_mass ");
  r.lcm_none = true;
  r.mode = PacingMode::Fast;
  r.replay_path = o.record_path;
  const std::string m = test::input_error_of([&] { RunSession s(r); });
  EXPECT_NE(m.find("model 'demo_spring_mass'"), std::string::npos) << m;
  EXPECT_NE(m.find("model 'demo_rigid_body'"), std::string::npos) << m;

  std::string text = test::read_file(o.record_path);
  const auto pos = text.rfind(" completed");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 10, " incomplete");
  const std::string bad = test::temp_path("faults_incomplete.log");
  std::FILE* f = std::fopen(bad.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  RunOptions q = o;
  q.record_path.clear();
  q.duration_s.reset();
  q.replay_path = bad;
  const std::string m2 = test::input_error_of([&] { RunSession s(q); });
  EXPECT_NE(m2.find("incomplete"), std::string::npos) << m2;
}
