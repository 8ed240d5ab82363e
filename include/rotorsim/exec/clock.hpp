// Clocks that decide when a frame starts: CLOCK_MONOTONIC with absolute clock_nanosleep (real and
// scaled pacing) and a fake clock for tests. Times are integer nanoseconds.
#pragma once

#include <cstdint>

namespace rotorsim::exec {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() = 0;
  // Returns at or after `deadline_ns` (immediately if it has passed).
  virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
};

// clock_gettime / clock_nanosleep(TIMER_ABSTIME) on CLOCK_MONOTONIC: a late wake-up never shifts
// the next deadline, so lateness does not accumulate.
class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() override;
  void sleep_until_ns(std::int64_t deadline_ns) override;
};

// Time moves only when the test (or the model under test) advances it, or when sleeping.
class FakeClock final : public Clock {
 public:
  explicit FakeClock(std::int64_t start_ns = 0) : now_(start_ns) {}
  std::int64_t now_ns() override { return now_; }
  void sleep_until_ns(std::int64_t deadline_ns) override {
    ++sleeps_;
    if (deadline_ns > now_) now_ = deadline_ns;
  }
  void advance_ns(std::int64_t dt_ns) { now_ += dt_ns; }
  std::int64_t sleeps() const { return sleeps_; }

 private:
  std::int64_t now_;
  std::int64_t sleeps_ = 0;
};

}  // namespace rotorsim::exec
