// Determinism and exact replay through the whole `rotorsim run` path (RunSession): the same input log
// at fast, scaled x10 and realtime gives byte-identical traj.csv (hash compared); two identical runs
// likewise; a live LCM session (memq://) replays bit for bit from its --record file and from an
// lcm-logger-format log of its applied-input channel.
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/run_session.hpp"

#include "exec_test_support.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

using namespace rotorsim::exec;

namespace {

std::string scenario_file() { return std::string(ROTORSIM_SOURCE_DIR) + "/config/scenarios/demo_lateral_doublet.yaml"; }

RunReport run(RunOptions o) {
  o.messages = stdout;
  RunSession s(o);
  RunReport r = s.run();
  EXPECT_EQ(r.result.end, RunEnd::Completed);
  return r;
}

RunOptions base(const std::string& out) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.out_path = out;
  return o;
}

}  // namespace

TEST(Determinism, SameInputLogGivesByteIdenticalStateLogsInFastScaledAndRealtime) {
  RunOptions rec = base(test::temp_path("det_rec.csv"));
  rec.mode = PacingMode::Fast;
  rec.scenario_path = scenario_file();
  rec.duration_s = 1.0;
  rec.record_path = test::temp_path("det_inputs.log");
  const RunReport r0 = run(rec);
  ASSERT_GT(r0.inputs_recorded, 2);

  RunReport rr[4];
  const PacingMode modes[4] = {PacingMode::Fast, PacingMode::Fast, PacingMode::Scaled, PacingMode::Realtime};
  const char* names[4] = {"fast", "fast again", "scaled x10", "realtime"};
  for (int i = 0; i < 4; ++i) {
    RunOptions o = base(test::temp_path(std::string("det_replay") + std::to_string(i) + ".csv"));
    o.mode = modes[i];
    o.rate = 10.0;
    o.replay_path = rec.record_path;
    rr[i] = run(o);
    const std::uint64_t h = test::file_hash(o.out_path);
    std::printf("replay %-10s: %lld frames, traj.csv FNV-1a %016llx (recorded run %016llx), pacing ratio %.3f\n", names[i],
                static_cast<long long>(rr[i].result.frames), static_cast<unsigned long long>(h),
                static_cast<unsigned long long>(r0.trajectory_hash), rr[i].result.stats.pacing_ratio);
    EXPECT_EQ(h, r0.trajectory_hash) << names[i];
    EXPECT_EQ(rr[i].trajectory_hash, h);
  }
  EXPECT_EQ(test::file_hash(rec.out_path), r0.trajectory_hash);
  EXPECT_EQ(rr[0].result.frames, 500);
}

TEST(Determinism, LiveLcmSessionReplaysBitForBitFromItsRecordAndFromAnLcmLog) {
  const std::string lcm_log = test::temp_path("live.lcmlog");
  std::remove(lcm_log.c_str());
  RunOptions o = base(test::temp_path("live.csv"));
  o.lcm_none = false;
  o.lcm_url = "memq://";
  o.mode = PacingMode::Scaled;
  o.rate = 4.0;  // 1 s simulated in 0.25 s wall
  o.duration_s = 1.0;
  o.record_path = test::temp_path("live_inputs.log");
  o.messages = stdout;
  RunReport live;
  {
    RunSession s(o);
    ASSERT_NE(s.bridge(), nullptr);
    const auto& ch = s.aircraft().executive.channels;
    // What lcm-logger does: every event on the session's channels into an LCM log file.
    lcm::LogFile log(lcm_log, "w");
    std::mutex m;
    std::int64_t events = 0;
    struct Logger {
      lcm::LogFile* log;
      std::mutex* m;
      std::int64_t* events;
      void handle(const lcm::ReceiveBuffer* rb, const std::string& channel) {
        std::lock_guard<std::mutex> g(*m);
        lcm::LogEvent ev;
        ev.eventnum = (*events)++;
        ev.timestamp = rb->recv_utime;
        ev.channel = channel;
        ev.datalen = static_cast<int32_t>(rb->data_size);
        ev.data = rb->data;
        log->writeEvent(&ev);
      }
    } logger{&log, &m, &events};
    s.bridge()->lcm().subscribe(".*", &Logger::handle, &logger);
    std::atomic<bool> done{false};
    std::thread injector([&] {
      rotorsim_lcm::rotorsim_controls_t c{};
      c.source_id = 55;
      c.collective_pct = s.aircraft().executive.rigid_body.thrust_N_per_pct > 0 ? 54.0 : 50.0;
      c.longitudinal_pct = c.pedal_pct = 50.0;
      c.apply_frame = -1;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; !done.load(); ++i) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        c.sequence = i;
        c.lateral_pct = t < 0.08 ? 50.0 : t < 0.12 ? 60.0 : t < 0.16 ? 40.0 : 50.0;  // a doublet in wall time
        s.bridge()->lcm().publish(ch.controls, &c);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    live = s.run();
    done.store(true);
    injector.join();
    std::printf("live session: %lld frames, %lld inputs received, %lld applied (recorded), %lld LCM events logged\n",
                static_cast<long long>(live.result.frames), static_cast<long long>(live.result.stats.inputs_received),
                static_cast<long long>(live.inputs_recorded), static_cast<long long>(events));
  }
  ASSERT_GT(live.inputs_recorded, 10);
  for (const std::string& replay : {o.record_path, lcm_log}) {
    RunOptions r = base(test::temp_path("live_replay.csv"));
    r.mode = PacingMode::Fast;
    r.replay_path = replay;  // no --duration: the run length comes from the log
    const RunReport rep = run(r);
    const std::uint64_t h = test::file_hash(r.out_path);
    std::printf("replay of %s: traj.csv FNV-1a %016llx vs live %016llx\n", replay.c_str(),
                static_cast<unsigned long long>(h), static_cast<unsigned long long>(live.trajectory_hash));
    EXPECT_EQ(h, live.trajectory_hash) << replay;
    EXPECT_EQ(rep.result.frames, live.result.frames);
  }
}
