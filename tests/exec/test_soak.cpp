// Soak (label soak): a 20 s realtime run keeps wall/simulated within 1 % and reports its lateness
// histogram (no per-frame deadline assertions: these VMs have multi-ms timer hiccups).
#include "rotorsim/exec/run_session.hpp"

#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rotorsim::exec;

TEST(Soak, TwentySecondRealtimeRunKeepsPaceWithinOnePercent) {
  RunOptions o;
  o.config_path = test::source_config();
  o.lcm_none = true;
  o.mode = PacingMode::Realtime;
  o.duration_s = 20.0;
  RunSession s(o);
  const RunReport r = s.run();
  std::printf("%s", format_summary(r, o.mode).c_str());
  std::printf("realtime 20 s: pacing ratio %.5f (tol |ratio - 1| < 0.01)\n", r.result.stats.pacing_ratio);
  EXPECT_LT(std::abs(r.result.stats.pacing_ratio - 1.0), 0.01);
}
