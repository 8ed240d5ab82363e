// Per-frame timing statistics without allocation: fixed-bucket histograms of compute time and start
// lateness (p50, p99, p99.9, max), overrun counts and streaks, time and pacing ratios.
#pragma once

#include <array>
#include <cstdint>

namespace rotorsim::exec {

// Durations in ns, buckets 1 us wide below 1 ms, 10 us to 10 ms, 100 us to 100 ms, 1 ms to 1 s,
// one overflow bucket: quantiles are the upper edge of their bucket (at most 10 % high), capped at max.
class DurationHistogram {
 public:
  static constexpr int kBuckets = 3701;
  void add(std::int64_t ns);
  std::int64_t count() const { return count_; }
  std::int64_t max_ns() const { return max_; }
  std::int64_t quantile_ns(double q) const;  // q in [0, 1]
  static int bucket_of(std::int64_t ns);
  static std::int64_t upper_edge_ns(int bucket);

 private:
  std::array<std::int64_t, kBuckets> counts_{};
  std::int64_t count_ = 0;
  std::int64_t max_ = 0;
};

// What is published on the stats channel and printed at the end of a run.
struct StatsSnapshot {
  std::int64_t frame = 0;
  double frame_period_s = 0.0;
  double compute_p50_s = 0, compute_p99_s = 0, compute_p999_s = 0, compute_max_s = 0;
  double lateness_p50_s = 0, lateness_p99_s = 0, lateness_p999_s = 0, lateness_max_s = 0;
  std::int64_t overruns = 0, longest_overrun_streak = 0, skipped_slots = 0, debt_clamps = 0;
  double time_ratio = 0.0;    // compute wall time / simulated time
  double pacing_ratio = 0.0;  // wall time (holds excluded) / simulated time
  std::int64_t inputs_received = 0, inputs_malformed = 0, inputs_clamped = 0, inputs_coalesced = 0;
  std::int64_t inputs_late = 0, publish_drops = 0;
  std::int64_t inputs_dropped = 0;  // stamped commands the latch had no room for (a flood)
  std::int64_t record_drops = 0;    // records the recorder had no room for (a stalled consumer)
  bool input_stale = false;
  bool held = false;
};

class FrameStats {
 public:
  void record_frame(std::int64_t compute_ns, std::int64_t lateness_ns);
  void add_wall_ns(std::int64_t ns) { wall_ns_ += ns; }
  const DurationHistogram& compute() const { return compute_; }
  const DurationHistogram& lateness() const { return lateness_; }
  std::int64_t compute_total_ns() const { return compute_total_ns_; }
  // Fills the timing part of `s` for `frames` simulated frames of `frame_period_ns`; `running_wall_ns`
  // is wall time of the current stretch not yet added (a snapshot taken during the run).
  void fill(StatsSnapshot& s, std::int64_t frames, std::int64_t frame_period_ns, std::int64_t running_wall_ns = 0) const;

 private:
  DurationHistogram compute_, lateness_;
  std::int64_t compute_total_ns_ = 0;
  std::int64_t wall_ns_ = 0;
};

}  // namespace rotorsim::exec
