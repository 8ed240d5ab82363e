// Top-of-frame latching: the latest live command wins, frame-stamped commands take effect exactly
// at their frame, late ones at once (counted), live beats scripted, superseded ones are counted.
#include "rotorsim/exec/input_latch.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

using namespace rotorsim::exec;

namespace {
ControlCommand cmd(std::int64_t seq, double lateral, std::int64_t apply_frame = -1, std::int32_t source = 7) {
  ControlCommand c;
  c.sequence = seq;
  c.source_id = source;
  c.values.lateral_pct = lateral;
  c.apply_frame = apply_frame;
  return c;
}
}  // namespace

TEST(InputLatch, LatestLiveCommandWinsAndSupersededOnesAreCounted) {
  InputLatch l;
  l.set_initial({});
  AppliedInput a;
  EXPECT_FALSE(l.latch(0, a));
  for (int i = 0; i < 10; ++i) l.offer(cmd(i, 50.0 + i));
  ASSERT_TRUE(l.latch(1, a));
  EXPECT_EQ(a.frame, 1);
  EXPECT_EQ(a.sequence, 9);
  EXPECT_EQ(a.values.lateral_pct, 59.0);
  EXPECT_EQ(l.coalesced(), 9);
  EXPECT_FALSE(l.latch(2, a));  // nothing new: the last input holds
  EXPECT_EQ(l.current().values.lateral_pct, 59.0);
  EXPECT_EQ(l.last_live_frame(), 1);
}

TEST(InputLatch, StampedCommandsTakeEffectExactlyAtTheirFrame) {
  InputLatch l;
  l.set_initial({});
  l.offer(cmd(1, 60.0, 5));
  l.offer(cmd(2, 40.0, 8));
  AppliedInput a;
  rotorsim::test::AllocationCounter c;
  for (std::int64_t k = 0; k < 5; ++k) EXPECT_FALSE(l.latch(k, a)) << k;
  ASSERT_TRUE(l.latch(5, a));
  EXPECT_EQ(a.values.lateral_pct, 60.0);
  EXPECT_FALSE(l.latch(6, a));
  EXPECT_FALSE(l.latch(7, a));
  ASSERT_TRUE(l.latch(8, a));
  EXPECT_EQ(a.sequence, 2);
  EXPECT_EQ(c.count(), 0u);
  l.offer(cmd(3, 45.0, 3));  // stamped for a frame already past
  ASSERT_TRUE(l.latch(9, a));
  EXPECT_EQ(a.values.lateral_pct, 45.0);
  EXPECT_EQ(l.late(), 1);
}

TEST(InputLatch, ScheduleAppliesInFrameOrderAndLiveInputsWinWithinAFrame) {
  InputLatch l;
  l.set_initial({});
  l.set_schedule({cmd(0, 70.0, 4, kSourceScenario), cmd(1, 30.0, 2, kSourceScenario), cmd(2, 31.0, 2, kSourceScenario)});
  AppliedInput a;
  EXPECT_FALSE(l.latch(1, a));
  ASSERT_TRUE(l.latch(2, a));
  EXPECT_EQ(a.values.lateral_pct, 31.0);  // last in file order among the frame's events
  l.offer(cmd(9, 99.0));
  ASSERT_TRUE(l.latch(4, a));
  EXPECT_EQ(a.values.lateral_pct, 99.0);  // live beats scripted at the same frame
  EXPECT_EQ(a.source_id, 7);
}
