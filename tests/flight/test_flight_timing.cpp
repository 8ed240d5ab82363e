// The aircraft's time ratio (compute / simulated time) in `rotorsim run --mode fast` (label timing, run serially),
// at the reference configuration of issue 15: 33 Peters-He states, fuselage direct, wake distortion on, 20 elements,
// 6 modes per DOF. Goal 0.02; asserted: <= 0.04 (twice the goal). And at the file's default, 62 states: goal 0.04,
// asserted <= 0.08 (twice it). Also reported: 47 states, and the cost of one outputs() call (the blade moments'
// curvature form included).
//
// Two ratios: the executive's own (wall time of the frames; on the shared 2-core machine it includes the time the
// frame thread was preempted by other processes, visible as a p99.9 of several ms), and the frame thread's CPU time
// over the simulated time (what the aircraft costs). The assertion is on the CPU-time ratio; both are printed.
#include "rotorsim/exec/run_session.hpp"

#include "flight_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <ctime>

using namespace rotorsim;
using namespace rotorsim::exec;

namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Measured {
  double wall_ratio, cpu_ratio, p50_us, p99_us, p999_us, outputs_us;
};

Measured measure(int states, double duration_s) {
  RunOptions o;
  o.config_path = flight::test::bo105_config_path();
  o.aircraft_factory = flight::aircraft_model_factory(flight::test::reference_settings(0.0, states));
  o.lcm_url = "memq://";  // the state (100 Hz) and blade-load (10 Hz) tasks run: outputs() is in the frames
  o.mode = PacingMode::Fast;
  o.duration_s = duration_s;
  o.messages = stdout;
  RunSession s(o);
  const double c0 = thread_cpu_s();
  const RunReport r = s.run();
  const double cpu = thread_cpu_s() - c0;
  EXPECT_EQ(r.result.end, RunEnd::Completed);
  std::printf("%s", format_summary(r, o.mode).c_str());
  VehicleOutputs y;
  constexpr int kCalls = 20000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kCalls; ++i) s.model().outputs(y);
  const double outputs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kCalls;
  const double sim = static_cast<double>(r.result.frames) * r.result.stats.frame_period_s;
  return {r.result.stats.time_ratio, cpu / sim, r.result.stats.compute_p50_s * 1e6, r.result.stats.compute_p99_s * 1e6,
          r.result.stats.compute_p999_s * 1e6, outputs_s * 1e6};
}

}  // namespace

TEST(FlightTiming, AircraftTimeRatioInFastModeAtTheReferenceConfiguration) {
  const Measured m33 = measure(33, 6.0);
  const Measured m47 = measure(47, 6.0);
  const Measured m62 = measure(62, 6.0);
  for (const auto& [n, m] : {std::pair{33, m33}, std::pair{47, m47}, std::pair{62, m62}}) {
    const double goal = n == 62 ? 0.04 : 0.02;
    std::printf("bo105, %d states, fuselage direct, wake distortion on, 20 elements, 6/6/6 modes, 6 s from the hover "
                "trim in fast mode: time ratio CPU %.4f, wall %.4f (goal %.2f; asserted <= %.2f for 33 and 62 states, "
                "CPU); frame p50 %.1f us p99 %.1f us p99.9 %.1f us; one outputs() call %.2f us%s\n",
                n, m.cpu_ratio, m.wall_ratio, goal, 2.0 * goal, m.p50_us, m.p99_us, m.p999_us, m.outputs_us,
                m.cpu_ratio <= goal ? "" : "  (goal NOT MET)");
  }
  EXPECT_LE(m33.cpu_ratio, 0.04);
  EXPECT_LE(m62.cpu_ratio, 0.08);
}
