// Fixed-bucket histograms against exact nearest-rank percentiles of the same samples (second method).
#include "rotorsim/exec/frame_stats.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace rotorsim::exec;

TEST(DurationHistogram, BucketEdgesAreContiguousAndMonotonic) {
  for (int b = 0; b + 1 < DurationHistogram::kBuckets - 1; ++b) {
    const std::int64_t edge = DurationHistogram::upper_edge_ns(b);
    ASSERT_EQ(DurationHistogram::bucket_of(edge - 1), b) << b;
    ASSERT_EQ(DurationHistogram::bucket_of(edge), b + 1) << b;
  }
  EXPECT_EQ(DurationHistogram::bucket_of(5'000'000'000), DurationHistogram::kBuckets - 1);
}

TEST(DurationHistogram, QuantilesMatchExactNearestRankWithinOneBucket) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> d(std::log(150e3), 1.2);  // ~ timer lateness: 150 us median, long tail
  std::vector<std::int64_t> samples(20000);
  DurationHistogram h;
  rotorsim::test::AllocationCounter c;
  for (auto& s : samples) {
    s = static_cast<std::int64_t>(d(rng));
    h.add(s);
  }
  EXPECT_EQ(c.count(), 0u);
  std::sort(samples.begin(), samples.end());
  for (double q : {0.5, 0.9, 0.99, 0.999, 1.0}) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * samples.size()));
    const std::int64_t exact = samples[rank - 1];
    const std::int64_t got = h.quantile_ns(q);
    // The histogram reports the upper edge of the bucket holding the exact value: never below it,
    // above it by less than one bucket width (10 % of the value at most).
    const int b = DurationHistogram::bucket_of(exact);
    const std::int64_t width = DurationHistogram::upper_edge_ns(b) - (b ? DurationHistogram::upper_edge_ns(b - 1) : 0);
    std::printf("q=%.3f exact %lld ns histogram %lld ns error %lld ns (tol: 0..%lld ns, one bucket)\n", q,
                static_cast<long long>(exact), static_cast<long long>(got), static_cast<long long>(got - exact),
                static_cast<long long>(width));
    EXPECT_GE(got, exact);
    EXPECT_LE(got - exact, width);
  }
  EXPECT_EQ(h.max_ns(), samples.back());
}

TEST(FrameStats, RatiosAreComputeAndWallOverSimulatedTime) {
  FrameStats s;
  for (int i = 0; i < 1000; ++i) s.record_frame(500'000, 0);  // 0.5 ms of a 2 ms frame
  s.add_wall_ns(2'100'000'000);
  StatsSnapshot snap;
  s.fill(snap, 1000, 2'000'000);
  EXPECT_DOUBLE_EQ(snap.time_ratio, 0.25);
  EXPECT_DOUBLE_EQ(snap.pacing_ratio, 1.05);
  EXPECT_NEAR(snap.compute_p50_s, 5e-4, 1e-5);
}
