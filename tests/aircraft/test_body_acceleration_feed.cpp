// The body accelerations the rotor sees at t_n (aircraft_model.hpp, stage 2; AircraftOptions::
// extrapolate_body_acceleration). Truth: the same flight at a quarter of the step (0.5 ms), where a one-frame lag is
// four times shorter. The case: config/bo105.yaml in hover with the blades' rigid share taken out
// (subtract_blade_rigid_share), kicked in roll by 0.01 rad/s, flown free for 20 s. Its regressing-lag/body mode
// near 3.5 Hz (lag damping 1 % [E]) grew at 2 ms when the rotor got a_{n-1}, and it is damped at 0.5 ms: a numerical
// loop through the rotor's inertial response to the lagged acceleration, not the aircraft's physics. With
// 2 a_{n-1} - a_{n-2} the 2 ms flight is damped as the 0.5 ms one. The measure: the largest |p - (its 0.25 s mean)|
// in a second, which the slow hover modes (periods of seconds) hardly reach.
#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::aircraft {
namespace {

struct Whirl {
  double at_5_s = 0.0, at_10_s = 0.0, at_20_s = 0.0;  // rad/s: the high-passed roll rate over the second ending there
};

Whirl fly_kicked_hover(double dt_s, bool extrapolate) {
  AircraftOptions opt =
      config::build_aircraft_options(config::load_aircraft_config(ROTORSIM_SOURCE_DIR "/config/bo105.yaml")).options;
  opt.main_rotor.dt_s = dt_s;
  opt.subtract_blade_rigid_share = true;
  opt.extrapolate_body_acceleration = extrapolate;
  const AircraftModel m(opt);
  AircraftWorkspace ws(m);
  AircraftState s = make_aircraft_state(m, {});
  const analysis::AircraftTrimResult trim = analysis::trim_aircraft(m, {}, {}, {}, s, ws);
  EXPECT_TRUE(trim.converged);
  s.body.pqr_rad_s.x() += 0.01;
  const int per_second = static_cast<int>(std::lround(1.0 / dt_s));
  std::vector<double> window(static_cast<std::size_t>(per_second / 4), 0.0);
  double sum = 0.0, second_max = 0.0;
  std::size_t next = 0, filled = 0;
  Whirl w;
  for (int k = 1; k <= 20 * per_second; ++k) {
    aircraft_step(m, trim.point.controls, Eigen::Vector3d::Zero(), dt_s, s, ws);
    const double p = s.body.pqr_rad_s.x();
    sum += p - window[next];
    window[next] = p;
    next = (next + 1) % window.size();
    filled = std::min(filled + 1, window.size());
    if (filled == window.size()) second_max = std::max(second_max, std::abs(p - sum / static_cast<double>(filled)));
    if (k % per_second == 0) {
      if (k == 5 * per_second) w.at_5_s = second_max;
      if (k == 10 * per_second) w.at_10_s = second_max;
      if (k == 20 * per_second) w.at_20_s = second_max;
      second_max = 0.0;
    }
  }
  std::printf("  dt %.1f ms, rotor fed %s: high-passed roll rate %.2e rad/s at 5 s, %.2e at 10 s, %.2e at 20 s\n",
              1e3 * dt_s, extrapolate ? "2 a(n-1) - a(n-2)" : "a(n-1)", w.at_5_s, w.at_10_s, w.at_20_s);
  return w;
}

TEST(BodyAccelerationFeed, TheExtrapolatedFeedDampsTheHoverWhirlAsTheQuarterStepDoes) {
  const Whirl lagged = fly_kicked_hover(0.002, false);
  const Whirl fed = fly_kicked_hover(0.002, true);
  const Whirl reference = fly_kicked_hover(0.0005, true);
  // Measured 2026-12-17: lagged 3.4e-4, 3.8e-4, 1.2e-3 (grows); extrapolated 1.6e-4, 2.7e-5, 2.5e-5; the 0.5 ms
  // reference 1.6e-4, 3.1e-5, 2.6e-5.
  std::printf("  at 20 s: extrapolated / reference %.2f (tolerance 2), lagged / reference %.1f (the lag's growth, "
              "expected > 10)\n", fed.at_20_s / reference.at_20_s, lagged.at_20_s / reference.at_20_s);
  EXPECT_LT(fed.at_20_s, 2.0 * reference.at_20_s);
  EXPECT_LT(fed.at_20_s, fed.at_5_s);  // decays after the kick
  EXPECT_LT(reference.at_20_s, reference.at_5_s);
  // The lag's numerical whirl, which this feed exists to remove: it must still show without it (else the case
  // no longer tests the feed).
  EXPECT_GT(lagged.at_20_s, 10.0 * reference.at_20_s);
  EXPECT_GT(lagged.at_20_s, lagged.at_10_s);
}

}  // namespace
}  // namespace rotorsim::aircraft
