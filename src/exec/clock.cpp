// CLOCK_MONOTONIC clock with absolute-deadline sleeping (TIMER_ABSTIME), see clock.hpp.
#include "rotorsim/exec/clock.hpp"

#include <cerrno>
#include <ctime>

namespace rotorsim::exec {

std::int64_t MonotonicClock::now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void MonotonicClock::sleep_until_ns(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  // Signals interrupt the sleep (EINTR); the deadline is absolute, so sleeping again is exact.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace rotorsim::exec
