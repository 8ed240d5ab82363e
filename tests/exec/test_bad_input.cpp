// Bad input to `rotorsim run` (RunSession): bad or unusable LCM URL, truncated replay files (ours and
// lcm-logger's), a replay of another configuration, missing duration in fast mode; and nothing
// recorded is lost when a run stops early or aborts on overruns (the replay reproduces it).
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/run_session.hpp"

#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <fstream>
#include <functional>
#include <thread>

using namespace rotorsim::exec;
using rotorsim::InputError;

namespace {
std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }
RunOptions fast(double seconds) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.mode = PacingMode::Fast;
  o.duration_s = seconds;
  o.messages = stdout;
  return o;
}
RunReport run(const RunOptions& o) {
  RunSession s(o);
  return s.run();
}
}  // namespace

TEST(BadInput, ExplicitLcmUrlThatIsWrongOrUnusableIsAnError) {
  RunOptions o = fast(0.1);
  o.lcm_none = false;
  o.lcm_url = "udpm://10.1.2.3:7667";
  EXPECT_NE(error_of([&] { RunSession s(o); }).find("multicast group"), std::string::npos);
  o.lcm_url = "carrier-pigeon://home";
  EXPECT_NE(error_of([&] { RunSession s(o); }).find("provider"), std::string::npos);
}

TEST(BadInput, FastModeNeedsADuration) {
  RunOptions o = fast(1.0);
  o.duration_s.reset();
  EXPECT_NE(error_of([&] { RunSession s(o); }).find("--duration"), std::string::npos);
}

TEST(BadInput, ReplayOfAnotherConfigurationIsRefused) {
  RunOptions o = fast(0.2);
  o.record_path = test::temp_path("cfgA.log");
  run(o);
  RunOptions r = fast(0.2);
  r.config_path = test::config_variant("cfgB.yaml", "roll_moment_per_pct_N_m: 100.0", "roll_moment_per_pct_N_m: 101.0");
  r.replay_path = o.record_path;
  EXPECT_NE(error_of([&] { RunSession s(r); }).find("another or an edited configuration"), std::string::npos);
  // Transport settings do not change a trajectory and do not change the fingerprint.
  r.config_path = test::config_variant("cfgC.yaml", "state_rate_Hz: 100.0", "state_rate_Hz: 50.0");
  EXPECT_NO_THROW({ RunSession s(r); });
}

TEST(BadInput, TruncatedReplayFilesAreRefused) {
  RunOptions o = fast(0.2);
  o.record_path = test::temp_path("trunc_src.log");
  run(o);
  const std::string text = test::read_file(o.record_path);
  const std::string cut = test::temp_path("trunc.log");
  std::ofstream(cut) << text.substr(0, text.rfind("end "));
  RunOptions r = fast(0.2);
  r.replay_path = cut;
  EXPECT_NE(error_of([&] { RunSession s(r); }).find("truncated"), std::string::npos);
  // An lcm-logger file cut inside an event (the live-session log of the determinism test format).
  const std::string lcm_path = test::temp_path("trunc_src.lcmlog");
  {
    lcm::LogFile log(lcm_path, "w");
    lcm::LogEvent ev;
    ev.eventnum = 0;
    ev.timestamp = 0;
    ev.channel = "ROTORSIM_APPLIED";
    std::vector<unsigned char> payload(100, 0);
    ev.datalen = 100;
    ev.data = payload.data();
    log.writeEvent(&ev);
  }
  const std::string bytes = test::read_file(lcm_path);
  const std::string lcm_cut = test::temp_path("trunc.lcmlog");
  std::ofstream(lcm_cut, std::ios::binary) << bytes.substr(0, bytes.size() - 10);
  r.replay_path = lcm_cut;
  EXPECT_NE(error_of([&] { RunSession s(r); }).find("truncated"), std::string::npos);
  r.replay_path = lcm_path;  // whole, but the payload is no rotorsim_controls_t
  EXPECT_NE(error_of([&] { RunSession s(r); }).find("undecodable"), std::string::npos);
}

TEST(BadInput, StoppedRunKeepsItsCompleteRecordAndReplaysExactly) {
  RunOptions o = fast(1.0);
  o.mode = PacingMode::Realtime;
  o.duration_s.reset();  // until stopped, as at the command line
  o.record_path = test::temp_path("stopped.log");
  o.out_path = test::temp_path("stopped.csv");
  o.scenario_path = std::string(ROTORSIM_SOURCE_DIR) + "/config/scenarios/demo_lateral_doublet.yaml";
  RunSession s(o);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    s.executive().request_stop();  // what the SIGINT/SIGTERM handler of `rotorsim run` does
  });
  const RunReport rec = s.run();
  stopper.join();
  EXPECT_EQ(rec.result.end, RunEnd::Stopped);
  EXPECT_NE(test::read_file(o.record_path).find(" stopped\n"), std::string::npos);
  RunOptions r = fast(1.0);
  r.duration_s.reset();  // the replay runs the recorded number of frames
  r.replay_path = o.record_path;
  r.out_path = test::temp_path("stopped_replay.csv");
  const RunReport rep = run(r);
  std::printf("stopped after %lld frames; replay %lld frames, hashes %016llx / %016llx\n",
              static_cast<long long>(rec.result.frames), static_cast<long long>(rep.result.frames),
              static_cast<unsigned long long>(rec.trajectory_hash), static_cast<unsigned long long>(rep.trajectory_hash));
  EXPECT_EQ(rep.result.frames, rec.result.frames);
  EXPECT_EQ(rep.trajectory_hash, rec.trajectory_hash);
}

TEST(BadInput, OverrunAbortFlushesTheRecordWhichThenReplaysExactly) {
  // A 0.1 ms frame with `abort` after one overrun: timer wake-ups on these VMs are late by ~0.1 ms
  // (reference note 5), so a realtime run aborts within its first frames.
  std::string cfg = test::config_variant("abort1.yaml", "frame_period_s: 0.002", "frame_period_s: 0.0001");
  const std::string text = test::read_file(cfg);
  std::string t = text;
  auto sub = [&](const std::string& a, const std::string& b) { t.replace(t.find(a), a.size(), b); };
  sub("policy: catch_up", "policy: abort");
  sub("abort_consecutive: 250", "abort_consecutive: 1");
  cfg = test::write_config("abort.yaml", t);
  RunOptions o = fast(5.0);
  o.config_path = cfg;
  o.mode = PacingMode::Realtime;
  o.record_path = test::temp_path("abort.log");
  o.out_path = test::temp_path("abort.csv");
  const RunReport rec = run(o);
  std::printf("abort policy run: %s after %lld frames\n", rec.result.abort_reason.c_str(),
              static_cast<long long>(rec.result.frames));
  ASSERT_EQ(rec.result.end, RunEnd::Aborted);
  EXPECT_NE(test::read_file(o.record_path).find(" aborted\n"), std::string::npos);
  RunOptions r = fast(1.0);
  r.config_path = cfg;
  r.duration_s.reset();
  r.replay_path = o.record_path;
  r.out_path = test::temp_path("abort_replay.csv");
  const RunReport rep = run(r);
  EXPECT_EQ(rep.result.frames, rec.result.frames);
  EXPECT_EQ(rep.trajectory_hash, rec.trajectory_hash);
}
