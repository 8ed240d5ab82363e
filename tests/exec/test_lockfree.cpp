// SPSC ring and latest-value triple buffer: order, capacity, loss-free hand-over between two threads.
#include "rotorsim/exec/lockfree.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

using namespace rotorsim::exec;

TEST(SpscQueue, KeepsOrderAndRefusesWhenFull) {
  SpscQueue<int> q(5);  // rounded up to 8
  EXPECT_EQ(q.capacity(), 8u);
  rotorsim::test::AllocationCounter c;
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(q.try_push(i));
  EXPECT_FALSE(q.try_push(99));
  int v = -1;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(q.try_pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.try_pop(v));
  EXPECT_EQ(c.count(), 0u);
}

TEST(SpscQueue, TwoThreadsHandOverEveryItemInOrder) {
  SpscQueue<long> q(256);
  constexpr long kN = 50000;
  std::thread producer([&] {
    for (long i = 0; i < kN; ++i)
      while (!q.try_push(i)) std::this_thread::yield();
  });
  long expected = 0, v = 0, out_of_order = 0;
  while (expected < kN) {
    if (q.try_pop(v)) {
      if (v != expected) ++out_of_order;
      ++expected;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  std::printf("SPSC: %ld items through a 256-slot ring, %ld out of order (expected 0)\n", kN, out_of_order);
  EXPECT_EQ(out_of_order, 0);
}

TEST(LatestValue, ReaderGetsTheLastWriteAndKnowsWhenNothingIsNew) {
  LatestValue<int> b;
  int v = 0;
  EXPECT_FALSE(b.read(v));
  EXPECT_FALSE(b.write(1));  // nothing superseded
  EXPECT_TRUE(b.write(2));   // 1 was never read
  EXPECT_TRUE(b.write(3));
  ASSERT_TRUE(b.read(v));
  EXPECT_EQ(v, 3);
  EXPECT_FALSE(b.read(v));
  EXPECT_FALSE(b.write(4));
  ASSERT_TRUE(b.read(v));
  EXPECT_EQ(v, 4);
}

TEST(LatestValue, ConcurrentWritesNeverTearAndTheLastOneArrives) {
  struct Pair {
    long a, b;
  };
  LatestValue<Pair> buf;
  constexpr long kN = 100000;
  std::thread producer([&] {
    for (long i = 1; i <= kN; ++i) buf.write({i, -i});
  });
  long torn = 0, last = 0, backwards = 0;
  Pair p{};
  while (last != kN) {
    if (buf.read(p)) {
      if (p.a != -p.b) ++torn;
      if (p.a < last) ++backwards;
      last = p.a;
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  std::printf("triple buffer: %ld writes, torn reads %ld, backwards %ld (expected 0, 0), last %ld\n", kN, torn,
              backwards, last);
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
}
