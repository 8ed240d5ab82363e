// Wall-clock checks (label timing, run serially): the time ratio of the flown model in fast mode, and
// a short realtime pacing run (wall/simulated within 1 %; lateness histogram reported, not asserted).
#include "rotorsim/exec/run_session.hpp"

#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rotorsim::exec;

TEST(Timing, FastModeTimeRatioHasRealTimeHeadroom) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.mode = PacingMode::Fast;
  o.duration_s = 20.0;
  RunSession s(o);
  const RunReport r = s.run();
  std::printf("time ratio (compute / simulated) of %s, 20 s in fast mode: %.5f (threshold 0.5: half the 2 ms frame "
              "left for publication and jitter); compute p99 %.2f us max %.2f us\n",
              std::string(s.aircraft().executive.model == rotorsim::config::RunModel::DemoRigidBody ? "demo_rigid_body"
                                                                                                    : "demo_spring_mass").c_str(),
              r.result.stats.time_ratio, r.result.stats.compute_p99_s * 1e6, r.result.stats.compute_max_s * 1e6);
  EXPECT_LT(r.result.stats.time_ratio, 0.5);
}

TEST(Timing, ShortRealtimeRunKeepsPaceWithinOnePercent) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.mode = PacingMode::Realtime;
  o.duration_s = 4.0;
  RunSession s(o);
  const RunReport r = s.run();
  std::printf("%s", format_summary(r, o.mode).c_str());
  std::printf("realtime 4 s: pacing ratio %.5f (tol |ratio - 1| < 0.01)\n", r.result.stats.pacing_ratio);
  EXPECT_LT(std::abs(r.result.stats.pacing_ratio - 1.0), 0.01);
}
