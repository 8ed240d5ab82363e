// Scenario files and the executive section: frame stamping of events, relative/absolute controls,
// and located errors for bad values (rates that do not divide the frame rate, bad URLs, bad events).
#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/config/lcm_url.hpp"
#include "rotorsim/exec/scenario.hpp"

#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

using namespace rotorsim::exec;
using rotorsim::InputError;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string p = test::temp_path(name);
  std::ofstream(p) << text;
  return p;
}
std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }
}  // namespace

TEST(ExecutiveConfig, Bo105SectionLoadsWithTheDesignCardValues) {
  const auto a = test::load_config(test::source_config());
  const auto& e = a.executive;
  EXPECT_EQ(e.frame_period_ns, 2'000'000);
  EXPECT_EQ(e.state_every_frames, 5);  // 100 Hz
  EXPECT_EQ(e.stats_every_frames, 250);
  EXPECT_EQ(e.lcm_queue_capacity, 2000);
  EXPECT_EQ(e.channels.state, "ROTORSIM_STATE");
  EXPECT_EQ(e.overrun.policy, rotorsim::config::OverrunPolicy::CatchUp);
}

TEST(ExecutiveConfig, RatesMustDivideTheFrameRateAndUrlsMustParse) {
  const std::string rate = test::config_variant("rate.yaml", "state_rate_Hz: 100.0", "state_rate_Hz: 300.0");
  const std::string m1 = error_of([&] { test::load_config(rate); });
  EXPECT_NE(m1.find("executive.state_rate_Hz: expected a rate that divides the frame rate 500 Hz"), std::string::npos);
  EXPECT_NE(m1.find("rate.yaml:"), std::string::npos);
  const std::string url = test::config_variant("url.yaml", "udpm://239.255.76.67:7667?ttl=0", "udpm://10.0.0.1:7667");
  EXPECT_NE(error_of([&] { test::load_config(url); }).find("executive.lcm_url: expected a valid LCM URL or none: a multicast group"),
            std::string::npos);
  const std::string pol = test::config_variant("policy.yaml", "policy: catch_up", "policy: sometimes");
  EXPECT_NE(error_of([&] { test::load_config(pol); }).find("catch_up"), std::string::npos);
}

TEST(LcmUrl, AcceptsLcmUrlsAndExplainsBadOnes) {
  EXPECT_EQ(rotorsim::config::lcm_url_problem("udpm://239.255.76.67:7667?ttl=0"), "");
  EXPECT_EQ(rotorsim::config::lcm_url_problem("udpm://239.255.76.67:7668?ttl=0&recv_buf_size=4194304"), "");
  EXPECT_EQ(rotorsim::config::lcm_url_problem("memq://"), "");
  EXPECT_NE(rotorsim::config::lcm_url_problem("udpm://239.255.76.67:99999"), "");
  EXPECT_NE(rotorsim::config::lcm_url_problem("udpm://239.255.76.67:7667?colour=red"), "");
  EXPECT_NE(rotorsim::config::lcm_url_problem("http://example.org"), "");
  EXPECT_NE(rotorsim::config::lcm_url_problem("239.255.76.67"), "");
}

TEST(Scenario, EventsAreStampedWithTheNearestFrameRelativeToInitialControls) {
  const std::string p = write("doublet.yaml", R"(scenario:
  description: lateral doublet
  duration_s: 3.0
  controls: relative_to_initial
  events:
    - {time_s: 1.0, lateral_pct: 10}
    - {time_s: 1.5011, lateral_pct: -10, pedal_pct: 5}
    - {time_s: 2.0, lateral_pct: 0}
)");
  ControlInputs initial;
  initial.collective_pct = 53.9;
  const Scenario s = load_scenario(p, initial, 2'000'000);
  ASSERT_EQ(s.commands.size(), 3u);
  EXPECT_EQ(s.duration_s, 3.0);
  EXPECT_EQ(s.commands[0].apply_frame, 500);
  EXPECT_EQ(s.commands[1].apply_frame, 751);  // 1.5011 s -> nearest 2 ms frame
  EXPECT_EQ(s.commands[0].values.lateral_pct, 60.0);
  EXPECT_EQ(s.commands[1].values.lateral_pct, 40.0);
  EXPECT_EQ(s.commands[1].values.pedal_pct, 55.0);
  EXPECT_EQ(s.commands[2].values.pedal_pct, 55.0);  // unchanged controls keep their value
  EXPECT_EQ(s.commands[2].values.collective_pct, 53.9);
  EXPECT_EQ(s.commands[2].source_id, kSourceScenario);
}

TEST(Scenario, BadEventsAreLocated) {
  const std::string p = write("bad_scenario.yaml", R"(scenario:
  description: bad
  controls: absolute
  events:
    - {time_s: 1.0, lateral_pct: 60}
    - {time_s: 0.5, lateral_pct: 40}
)");
  const std::string m = error_of([&] { load_scenario(p, {}, 2'000'000); });
  EXPECT_NE(m.find("bad_scenario.yaml:6:"), std::string::npos);
  EXPECT_NE(m.find("events in time order"), std::string::npos);
  const std::string q = write("bad_scenario2.yaml", R"(scenario:
  description: bad
  controls: absolute
  events:
    - {time_s: 1.0, lateral_pct: 160}
)");
  EXPECT_NE(error_of([&] { load_scenario(q, {}, 2'000'000); }).find("lateral_pct"), std::string::npos);
}
