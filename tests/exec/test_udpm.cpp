// LCM over UDP multicast on this host (udpm, ttl=0, test port 7668): an injector doublet changes the
// simulated roll rate with the expected sign; a burst of 10 000 control messages in one second does
// not block a frame and the latest command is the one applied; malformed messages are counted.
// Needs a multicast route (CI adds one on loopback); without it these tests FAIL and say how to fix it.
#include "rotorsim/exec/injector.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/run_session.hpp"

#include "exec_test_support.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

using namespace rotorsim::exec;

namespace {

const std::string kUrl = "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=4194304";

bool udpm_available() {
  lcm::LCM probe(kUrl);
  if (!probe.good()) {
    ADD_FAILURE() << "LCM cannot open " << kUrl << " (no multicast route?). Fix: " << kMulticastRouteFix;
    return false;
  }
  return true;
}

struct Row {
  double t, p, lateral;
  long long seq;
};
std::vector<Row> read_traj(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    rows.push_back({std::stod(f[1]), std::stod(f[5]), std::stod(f[16]), std::stoll(f[18])});
  }
  return rows;
}

RunOptions realtime(double seconds, const std::string& out) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_url = kUrl;
  o.mode = PacingMode::Realtime;
  o.duration_s = seconds;
  o.out_path = out;
  o.messages = stdout;
  return o;
}

}  // namespace

TEST(Udpm, InjectorDoubletRollsTheDemoRigidBodyRightThenLeft) {
  if (!udpm_available()) return;
  RunSession s(realtime(2.5, test::temp_path("udpm_doublet.csv")));
  InjectorOptions inj;
  inj.url = kUrl;
  inj.schedule.kind = ScheduleKind::Doublet;
  inj.schedule.axis = ControlAxis::Lateral;
  inj.schedule.amplitude_pct = 10.0;
  inj.schedule.start_s = 0.2;
  inj.schedule.pulse_s = 0.3;
  inj.rate_Hz = 100.0;
  inj.duration_s = 1.5;
  InjectorReport ir;
  std::thread t([&] { ir = run_injector(inj); });  // reads the trim from the state channel first
  const RunReport r = s.run();
  t.join();
  const auto rows = read_traj(test::temp_path("udpm_doublet.csv"));
  const double trim = ir.base.lateral_pct;
  // Roll rate at the end of each half of the doublet, found from the applied controls.
  double p_after_right = 0, p_after_left = 0, p_at_left_start = 0;
  bool in_right = false, in_left = false, seen_left = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool right = rows[i].lateral > trim + 5.0, left = rows[i].lateral < trim - 5.0;
    if (in_right && !right) p_after_right = rows[i].p;
    if (left && !in_left) p_at_left_start = rows[i].p;
    if (in_left && !left) { p_after_left = rows[i].p; seen_left = true; }
    in_right = right;
    in_left = left;
  }
  std::printf("udpm doublet: %lld messages published, trim lateral %.3f %%; p after the right pulse %.4f rad/s "
              "(expected > 0), change over the left pulse %.4f rad/s (expected < 0); %lld inputs received\n",
              static_cast<long long>(ir.published), trim, p_after_right, p_after_left - p_at_left_start,
              static_cast<long long>(r.result.stats.inputs_received));
  ASSERT_TRUE(seen_left) << "the doublet never reached the simulation";
  EXPECT_GT(p_after_right, 0.0);
  EXPECT_LT(p_after_left - p_at_left_start, 0.0);
}

TEST(Udpm, BurstOfTenThousandMessagesDoesNotBlockFramesAndTheLatestWins) {
  if (!udpm_available()) return;
  RunSession s(realtime(2.0, test::temp_path("udpm_burst.csv")));
  lcm::LCM pub(kUrl);
  const std::string channel = s.aircraft().executive.channels.controls;
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const unsigned char junk[3] = {9, 9, 9};
    for (int i = 0; i < 3; ++i) pub.publish(channel, junk, sizeof junk);
    rotorsim_lcm::rotorsim_controls_t c{};
    c.source_id = 9;
    c.collective_pct = 54.0;
    c.longitudinal_pct = 50.0;
    c.pedal_pct = 50.0;
    c.apply_frame = -1;
    const auto t0 = std::chrono::steady_clock::now();
    for (int ms = 0; ms < 1000; ++ms) {
      std::this_thread::sleep_until(t0 + std::chrono::milliseconds(ms));
      for (int j = 0; j < 10; ++j) {
        c.sequence = ms * 10 + j;
        c.lateral_pct = c.sequence == 9999 ? 61.2345 : 50.0 + (j % 3);
        pub.publish(channel, &c);
      }
    }
  });
  const RunReport r = s.run();
  t.join();
  const auto rows = read_traj(test::temp_path("udpm_burst.csv"));
  const StatsSnapshot& st = r.result.stats;
  std::printf("udpm burst: 10000 sent in 1 s, %lld received, %lld coalesced, malformed %lld (expected 3); last applied "
              "seq %lld lateral %.4f (expected 9999, 61.2345); compute max %.3f ms p99.9 %.3f ms (tol: max < 50 ms, "
              "a blocked frame would wait for the burst); overruns %lld\n",
              static_cast<long long>(st.inputs_received), static_cast<long long>(st.inputs_coalesced),
              static_cast<long long>(r.lcm_malformed), rows.back().seq, rows.back().lateral, st.compute_max_s * 1e3,
              st.compute_p999_s * 1e3, static_cast<long long>(st.overruns));
  EXPECT_EQ(rows.back().seq, 9999);
  EXPECT_EQ(rows.back().lateral, 61.2345);
  EXPECT_EQ(r.lcm_malformed, 3);
  EXPECT_LT(st.compute_max_s, 0.050);
  EXPECT_EQ(r.result.frames, 1000);
}
