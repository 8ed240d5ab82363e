// The trim `rotorsim bench` runs (issue 17, start-up): KINSOL with the Jacobian re-formed every 10 iterations
// (AircraftTrimOptions.max_setup_calls = 10, modified Newton) instead of at each (the default, full Newton). On
// config/bo105.yaml as the file builds it (62 states, the 1678-panel body `direct`, 6 modes per DOF, 20 elements,
// wake distortion on, the 2 ms frame), at 80 kt level flight, from the cold guess: both trims converge, the reused
// Jacobian's in fewer frames; and its point is a trim by the trim's own definition, checked by a second, independent
// evaluation: a fresh march at the trimmed controls and attitudes (continuing from the trimmed state, to the full
// periodicity tolerance 1e-5 rad) whose six scaled accelerations are all below the tolerance 1e-3 (header of
// analysis/aircraft_trim.hpp: 1e-3 g and 2e-3 rad/s^2). The two trims' differences are printed, not asserted (each
// is a trim to within the tolerance; they differ by what the tolerance lets through).
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::analysis {
namespace {

const std::string kBo105 = std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml";

struct Trimmed {
  AircraftTrimResult result;
  double recheck_max = 0.0;  // max |scaled residual| of the second march
  bool recheck_periodic = false;
};

Trimmed trim_at_80_kt(const aircraft::AircraftModel& model, int max_setup_calls) {
  aircraft::AircraftState state = aircraft::make_aircraft_state(model, {});
  aircraft::AircraftWorkspace ws(model);
  FlightCondition c;
  c.airspeed_m_s = math::kt_to_m_s(80.0);
  AircraftTrimOptions o;
  o.max_setup_calls = max_setup_calls;
  Trimmed t;
  t.result = trim_aircraft(model, c, o, {}, state, ws);
  // The second evaluation: the trim's body state frozen, zero last rates (as a residual evaluation sets them).
  state.body = trim_body_state(c, t.result.point.pitch_rad, t.result.point.roll_rad);
  state.last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const AircraftTrimOptions defaults;
  const AircraftMarchResult m = march_aircraft_to_periodic(model, t.result.point.controls, defaults.march, state, ws);
  t.recheck_max = aircraft_trim_residual(model, m, defaults).cwiseAbs().maxCoeff();
  t.recheck_periodic = m.rotor.periodic;
  return t;
}

TEST(TrimJacobianReuse, TheBenchTrimIsATrimWithinTheToleranceInFewerFrames) {
  const auto build = config::build_aircraft_options(config::load_aircraft_config(kBo105), {});
  const aircraft::AircraftModel model(build.options);
  const Trimmed full = trim_at_80_kt(model, 1), reuse = trim_at_80_kt(model, 10);
  const double tol = AircraftTrimOptions{}.relative_tolerance;
  for (const auto* t : {&full, &reuse}) {
    const AircraftTrimResult& r = t->result;
    std::printf("max_setup_calls %d: %d iterations, %d marches, %ld frames; collective %.4f %%, longitudinal %.4f %%, "
                "lateral %.4f %%, pedal %.4f %%, pitch %.5f deg, roll %.5f deg; residual max %.3g; second march: residual "
                "max %.3g (tolerance %g), %s\n", t == &full ? 1 : 10, r.iterations, r.residual_evaluations, r.frames,
                r.point.controls.collective_pct, r.point.controls.longitudinal_pct, r.point.controls.lateral_pct,
                r.point.controls.pedal_pct, math::rad_to_deg(r.point.pitch_rad), math::rad_to_deg(r.point.roll_rad),
                r.residual.cwiseAbs().maxCoeff(), t->recheck_max, tol, t->recheck_periodic ? "periodic" : "NOT periodic");
    EXPECT_TRUE(r.converged);
    EXPECT_LT(t->recheck_max, tol);
    EXPECT_TRUE(t->recheck_periodic);
  }
  const auto& a = full.result.point;
  const auto& b = reuse.result.point;
  std::printf("reuse - full: collective %+.4f %%, longitudinal %+.4f %%, lateral %+.4f %%, pedal %+.4f %%, pitch %+.5f deg, "
              "roll %+.5f deg; frames %ld -> %ld (%.1f %% fewer)\n", b.controls.collective_pct - a.controls.collective_pct,
              b.controls.longitudinal_pct - a.controls.longitudinal_pct, b.controls.lateral_pct - a.controls.lateral_pct,
              b.controls.pedal_pct - a.controls.pedal_pct, math::rad_to_deg(b.pitch_rad - a.pitch_rad),
              math::rad_to_deg(b.roll_rad - a.roll_rad), full.result.frames, reuse.result.frames,
              100.0 * (1.0 - static_cast<double>(reuse.result.frames) / static_cast<double>(full.result.frames)));
  EXPECT_LT(reuse.result.frames, full.result.frames);
}

}  // namespace
}  // namespace rotorsim::analysis
