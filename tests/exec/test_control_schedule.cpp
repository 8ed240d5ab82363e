// Injector schedules against their definitions: doublet and 3211 levels and areas, the sweep's zero
// crossings against the closed-form phase, CSV sample-and-hold (relative / absolute) and CSV errors.
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/control_schedule.hpp"

#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace rotorsim::exec;

namespace {
double area(const ScheduleSpec& s, double t_end) {
  const double h = 1e-4;
  double a = 0.0;
  for (double t = h / 2; t < t_end; t += h) a += schedule_offset_pct(s, t) * h;
  return a;
}
}  // namespace

TEST(ControlSchedule, DoubletAnd3211HaveTheirLevelsAndAreas) {
  ScheduleSpec d;
  d.kind = ScheduleKind::Doublet;
  d.amplitude_pct = 8.0;
  d.start_s = 1.0;
  d.pulse_s = 0.5;
  EXPECT_EQ(schedule_offset_pct(d, 0.99), 0.0);
  EXPECT_EQ(schedule_offset_pct(d, 1.2), 8.0);
  EXPECT_EQ(schedule_offset_pct(d, 1.7), -8.0);
  EXPECT_EQ(schedule_offset_pct(d, 2.1), 0.0);
  EXPECT_NEAR(area(d, 3.0), 0.0, 1e-9);
  ScheduleSpec s = d;
  s.kind = ScheduleKind::ThreeTwoOneOne;
  const double mid[7] = {1.25, 1.75, 2.25, 2.75, 3.25, 3.75, 4.25};
  const double level[7] = {8, 8, 8, -8, -8, 8, -8};  // 3 units +, 2 units -, 1 +, 1 -
  for (int i = 0; i < 7; ++i) EXPECT_EQ(schedule_offset_pct(s, mid[i]), level[i]) << i;
  EXPECT_EQ(schedule_offset_pct(s, 4.6), 0.0);
  // Area: (3 - 2 + 1 - 1) T A = 0.5 s x 8 %.
  std::printf("3211 area %.6f %%s (expected 4, tol 1e-6); doublet area %.2e (expected 0)\n", area(s, 6.0), area(d, 3.0));
  EXPECT_NEAR(area(s, 6.0), 4.0, 1e-6);
  EXPECT_EQ(schedule_end_s(s), 4.5);
}

TEST(ControlSchedule, SweepZeroCrossingsFollowTheLinearChirpPhase) {
  ScheduleSpec s;
  s.kind = ScheduleKind::Sweep;
  s.amplitude_pct = 5.0;
  s.start_s = 0.0;
  s.f0_Hz = 0.2;
  s.f1_Hz = 3.0;
  s.sweep_s = 10.0;
  // Zero crossings where f0 tau + (f1 - f0) tau^2 / (2 T) = n / 2: tau_n from the quadratic.
  const double k = (s.f1_Hz - s.f0_Hz) / (2.0 * s.sweep_s);
  double worst = 0.0;
  int n = 1;
  double prev = schedule_offset_pct(s, 1e-6);
  const double h = 1e-5;
  for (double t = 2e-6 + h; t < s.sweep_s; t += h) {
    const double v = schedule_offset_pct(s, t);
    if ((prev > 0) != (v > 0)) {
      const double exact = (-s.f0_Hz + std::sqrt(s.f0_Hz * s.f0_Hz + 4.0 * k * n / 2.0)) / (2.0 * k);
      worst = std::max(worst, std::abs(t - exact));
      ++n;
    }
    prev = v;
  }
  std::printf("sweep 0.2-3 Hz over 10 s: %d zero crossings, worst time error %.2e s (tol 2e-5 s, two samples)\n", n - 1,
              worst);
  // Phase at the end 2 pi (f0 T + (f1 - f0) T / 2) = 32 pi: 31 crossings inside (0, T).
  EXPECT_EQ(n - 1, 31);
  EXPECT_LT(worst, 2e-5);
  EXPECT_EQ(schedule_offset_pct(s, 10.5), 0.0);
}

TEST(ControlSchedule, CsvIsSampleAndHoldRelativeOrAbsolute) {
  const std::string p = test::temp_path("sched.csv");
  std::ofstream(p) << "time_s,control,value_pct\n# comment\n0.5,lateral,10\n1.0,pedal,-5\n2.0,lateral,0\n";
  ScheduleSpec s;
  s.kind = ScheduleKind::Csv;
  s.csv = read_schedule_csv(p);
  ControlInputs base;
  base.collective_pct = 54.0;
  EXPECT_EQ(schedule_controls(s, base, 0.4).lateral_pct, 50.0);
  EXPECT_EQ(schedule_controls(s, base, 0.5).lateral_pct, 60.0);
  EXPECT_EQ(schedule_controls(s, base, 1.5).pedal_pct, 45.0);
  EXPECT_EQ(schedule_controls(s, base, 1.5).collective_pct, 54.0);
  EXPECT_EQ(schedule_controls(s, base, 2.5).lateral_pct, 50.0);
  s.absolute = true;
  EXPECT_EQ(schedule_controls(s, base, 0.7).lateral_pct, 10.0);
  EXPECT_EQ(schedule_end_s(s), 2.0);
  std::ofstream(p) << "0.5,lateral,10\n0.2,lateral,5\n";
  try {
    read_schedule_csv(p);
    ADD_FAILURE() << "out-of-order CSV accepted";
  } catch (const rotorsim::InputError& e) {
    std::printf("  error: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("sched.csv:2: expected times in increasing order"), std::string::npos);
  }
}
