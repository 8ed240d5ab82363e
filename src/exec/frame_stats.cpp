// Fixed-bucket duration histograms and the per-run timing statistics (see frame_stats.hpp).
#include "rotorsim/exec/frame_stats.hpp"

#include <algorithm>
#include <cmath>

namespace rotorsim::exec {

int DurationHistogram::bucket_of(std::int64_t ns) {
  if (ns < 0) ns = 0;
  if (ns < 1'000'000) return static_cast<int>(ns / 1'000);
  if (ns < 10'000'000) return 1000 + static_cast<int>((ns - 1'000'000) / 10'000);
  if (ns < 100'000'000) return 1900 + static_cast<int>((ns - 10'000'000) / 100'000);
  if (ns < 1'000'000'000) return 2800 + static_cast<int>((ns - 100'000'000) / 1'000'000);
  return kBuckets - 1;
}

std::int64_t DurationHistogram::upper_edge_ns(int b) {
  if (b < 1000) return (b + 1) * std::int64_t{1'000};
  if (b < 1900) return 1'000'000 + (b - 1000 + 1) * std::int64_t{10'000};
  if (b < 2800) return 10'000'000 + (b - 1900 + 1) * std::int64_t{100'000};
  if (b < 3700) return 100'000'000 + (b - 2800 + 1) * std::int64_t{1'000'000};
  return INT64_MAX;
}

void DurationHistogram::add(std::int64_t ns) {
  if (ns < 0) ns = 0;
  ++counts_[bucket_of(ns)];
  ++count_;
  max_ = std::max(max_, ns);
}

std::int64_t DurationHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0;
  // The smallest bucket holding at least ceil(q * count) samples (nearest-rank definition).
  const auto rank = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_))));
  std::int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[b];
    if (seen >= rank) return std::min(upper_edge_ns(b), max_);
  }
  return max_;
}

void FrameStats::record_frame(std::int64_t compute_ns, std::int64_t lateness_ns) {
  compute_.add(compute_ns);
  lateness_.add(lateness_ns);
  compute_total_ns_ += compute_ns;
}

void FrameStats::fill(StatsSnapshot& s, std::int64_t frames, std::int64_t frame_period_ns,
                      std::int64_t running_wall_ns) const {
  s.frame = frames;
  s.frame_period_s = static_cast<double>(frame_period_ns) * 1e-9;
  auto sec = [](std::int64_t ns) { return static_cast<double>(ns) * 1e-9; };
  s.compute_p50_s = sec(compute_.quantile_ns(0.5));
  s.compute_p99_s = sec(compute_.quantile_ns(0.99));
  s.compute_p999_s = sec(compute_.quantile_ns(0.999));
  s.compute_max_s = sec(compute_.max_ns());
  s.lateness_p50_s = sec(lateness_.quantile_ns(0.5));
  s.lateness_p99_s = sec(lateness_.quantile_ns(0.99));
  s.lateness_p999_s = sec(lateness_.quantile_ns(0.999));
  s.lateness_max_s = sec(lateness_.max_ns());
  const double sim_ns = static_cast<double>(frames) * static_cast<double>(frame_period_ns);
  s.time_ratio = sim_ns > 0 ? static_cast<double>(compute_total_ns_) / sim_ns : 0.0;
  s.pacing_ratio = sim_ns > 0 ? static_cast<double>(wall_ns_ + running_wall_ns) / sim_ns : 0.0;
}

}  // namespace rotorsim::exec
