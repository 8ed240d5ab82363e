// Issue 14's step-size validation items on the assembled rotor (label validation; each test prints what it
// compared, the error and the tolerance): 2 ms vs 0.5 ms (a RotorModel built at each dt), hub loads over a
// revolution within 2 % of their range; a step of 20 deg of azimuth stays bounded for 10 s.
#include "rotor_test_support.hpp"
#include "alloc_counter.hpp"

#include "rotorsim/analysis/wind_tunnel.hpp"
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace rotorsim::rotor {
namespace {

using math::deg_to_rad;
using math::kPi;

RotorInputs forward_flight(const RotorOptions& o) {
  RotorInputs in;
  in.theta0_rad = deg_to_rad(8.0);
  in.theta1c_rad = deg_to_rad(1.5);
  in.theta1s_rad = deg_to_rad(-5.0);
  in.wind_body_m_s = test::tunnel_wind_body_m_s(o, 0.3, deg_to_rad(-5.0));
  return in;
}

// Hover at theta0 8 deg (no cyclic, no wind) or the mu = 0.3 flight above.
RotorInputs hover_or_forward(const RotorOptions& o, bool hover) {
  if (!hover) return forward_flight(o);
  RotorInputs in;
  in.theta0_rad = deg_to_rad(8.0);
  return in;
}

std::array<double, 6> hub_loads(const RotorOutputs& r) {
  return {r.body.force_N.x(), r.body.force_N.y(), r.body.force_N.z(), r.body.moment_about_cg_N_m.x(),
          r.body.moment_about_cg_N_m.y(), r.body.moment_about_cg_N_m.z()};
}

// 1a. 2 ms vs 0.5 ms. Bo105 elastic (6 modes per DOF, full L-B, Peters-He 33 states), mu = 0.3, alpha_s = -5 deg,
// theta0 8, theta1c 1.5, theta1s -5 deg (untrimmed). Both runs start from the same state and fly 3 s; then the hub
// force and moment in body axes are compared over the next revolution at the 2 ms run's instants (every 4th
// 0.5 ms frame: the same times). Tolerance: the 2 % of each component's range over the revolution (the
// 0.5 ms run's), REPORTED, not asserted. RESULT (2026-12-17): NOT MET. With the inflow forcing projected at the
// mid-frame azimuth (RotorOptions::inflow_forcing_mid_frame, the default since the seventh session): Fz 11 %, Fy 16 %,
// Fx 9 %, Mx 4 %, My 4 %, Mz 2 %. With it at t_n (the default before, printed row): Fz 95 % of its range, Fy 16 %,
// Fx 9 %, My 15 %, Mx 9 %, Mz 6 %. Not widened: the criterion stands as the open gap (docs/rotor.md).
// The same comparison on simpler rotors shows where the step size enters (printed rows):
//  - rigid blades, quasi-steady aerofoil, uniform inflow: no memory anywhere, so the step size cannot matter:
//    ASSERTED to 1e-9 of the range (the harness' check: same instants, same loads);
//  - rigid, L-B attached flow, uniform inflow: the L-B impulsive (non-circulatory) recursions with T_I = c/a =
//    0.8 ms are not converged at 2 ms (Fz 5 %, Fx 21 %);
//  - rigid, quasi-steady aerofoil, Peters-He: the inflow forcing (blade lift) is held over the frame (one RK4
//    step per frame on the lift at t_n). Projected on the harmonics at the blades' azimuths of t_n, it lagged the
//    m-th harmonic by m Omega dt / 2 (10 deg for the 4th at 2 ms): Fz 53 % (printed). At the mid-frame azimuth
//    (inflow_forcing_mid_frame, the held lift's time average over the frame): Fz 1.8 %, ASSERTED below 5 % (it
//    guards that option's projection);
//  - the elastic rotor adds the modes (Fz 130 %).
struct StepSizeResult {
  std::array<double, 6> range, worst;
};
StepSizeResult compare_step_sizes(const RotorOptions& base, const RotorInputs& in) {
  RotorOptions fine = base, coarse = base;
  fine.dt_s = 0.0005;
  const RotorModel m_coarse(coarse), m_fine(fine);
  RotorState s_coarse = make_rotor_state(m_coarse), s_fine = make_rotor_state(m_fine);
  RotorWorkspace w_coarse(m_coarse), w_fine(m_fine);
  const int settle = static_cast<int>(std::lround(3.0 / coarse.dt_s));
  for (int n = 0; n < settle; ++n) {
    rotor_step(m_coarse, in, coarse.dt_s, s_coarse, w_coarse);
    for (int k = 0; k < 4; ++k) rotor_step(m_fine, in, fine.dt_s, s_fine, w_fine);
  }
  std::array<double, 6> lo, hi;
  StepSizeResult r{};
  lo.fill(1e300), hi.fill(-1e300);
  const int rev = test::frames_per_revolution(coarse);
  for (int n = 0; n < rev; ++n) {
    const std::array<double, 6> a = hub_loads(rotor_step(m_coarse, in, coarse.dt_s, s_coarse, w_coarse));
    const std::array<double, 6> b = hub_loads(rotor_step(m_fine, in, fine.dt_s, s_fine, w_fine));
    for (int k = 0; k < 3; ++k) rotor_step(m_fine, in, fine.dt_s, s_fine, w_fine);
    for (std::size_t c = 0; c < 6; ++c) {
      lo[c] = std::min(lo[c], b[c]), hi[c] = std::max(hi[c], b[c]);
      r.worst[c] = std::max(r.worst[c], std::abs(a[c] - b[c]));
    }
  }
  for (std::size_t c = 0; c < 6; ++c) r.range[c] = hi[c] - lo[c];
  return r;
}

TEST(RotorValidationStepSize, TwoMillisecondsAgainstHalfAMillisecondReportedAgainstTheTwoPercentCriterion) {
  const char* name[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  const RotorOptions elastic = test::bo105_elastic_options();
  const RotorInputs in = forward_flight(elastic);
  auto rigid = [&](aero::LbMode mode, bool peters_he) {
    RotorOptions o = elastic;
    o.modes_per_dof = {0, 0, 0};
    o.blade_description.reset();
    o.mass_per_length_kg_m = 6.0;
    o.lb.mode = mode;
    if (!peters_he) o.inflow = InflowChoice::PrescribedUniform, o.prescribed_inflow_ratio = 0.03;
    return o;
  };
  struct Row {
    const char* what;
    RotorOptions o;
  };
  const auto mid_frame = [](RotorOptions o) {
    o.inflow_forcing_mid_frame = true;
    return o;
  };
  const auto frame_start = [](RotorOptions o) {
    o.inflow_forcing_mid_frame = false;
    return o;
  };
  const Row rows[] = {{"rigid, quasi-steady, uniform inflow", rigid(aero::LbMode::QuasiSteady, false)},
                      {"rigid, L-B attached, uniform inflow", rigid(aero::LbMode::AttachedOnly, false)},
                      {"rigid, quasi-steady, Peters-He, forcing at mid-frame", mid_frame(rigid(aero::LbMode::QuasiSteady, true))},
                      {"Bo105 elastic, full L-B, Peters-He (the issue's case; forcing at mid-frame, the default)", elastic},
                      {"rigid, quasi-steady, Peters-He, forcing at t_n (the default until 2026-12-17)",
                       frame_start(rigid(aero::LbMode::QuasiSteady, true))},
                      {"Bo105 elastic, full L-B, Peters-He, forcing at t_n (the default until 2026-12-17)", frame_start(elastic)}};
  for (const Row& row : rows) {
    const StepSizeResult r = compare_step_sizes(row.o, in);
    std::printf("step size 2 ms vs 0.5 ms, mu 0.3, %s: |difference| max over a revolution in %% of the range:", row.what);
    for (std::size_t c = 0; c < 6; ++c) std::printf(" %s %.2f %% (of %.0f)", name[c], 100.0 * r.worst[c] / r.range[c], r.range[c]);
    bool met = true;
    for (std::size_t c = 0; c < 6; ++c) met = met && r.worst[c] < 0.02 * r.range[c];
    std::printf("%s\n", &row == &rows[3] ? (met ? " (issue: 2 %, met)" : " (issue: 2 %, NOT MET: reported)")
                         : &row == &rows[0] ? " (tol 1e-7 %)" : &row == &rows[2] ? " (Fz tol 5 %)" : " (reported)");
    for (std::size_t c = 0; c < 6; ++c) {
      if (&row == &rows[0]) {
        EXPECT_LT(r.worst[c], 1e-9 * r.range[c]) << name[c];
      }
      if (&row == &rows[2] && c == 2) {
        EXPECT_LT(r.worst[c], 0.05 * r.range[c]) << "the inflow forcing's projection azimuth (mid-frame)";
      }
    }
  }
}

// The held lift against an extrapolated one, 2 ms against 0.5 ms (compare_step_sizes), each component printed; where
// max_ratio(c) > 0 the extrapolated error is asserted below max_ratio(c) times the held one.
template <class MaxRatio>
void expect_error_ratios(const char* label, const RotorOptions& held, const RotorOptions& extrapolated,
                         const RotorInputs& in, MaxRatio max_ratio) {
  static constexpr const char* kName[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  const StepSizeResult off = compare_step_sizes(held, in), on = compare_step_sizes(extrapolated, in);
  for (std::size_t c = 0; c < 6; ++c) {
    const double e_off = 100.0 * off.worst[c] / off.range[c], e_on = 100.0 * on.worst[c] / on.range[c];
    const double r = max_ratio(c);
    char tol[32];
    std::snprintf(tol, sizeof tol, r > 0.0 ? "%.2f" : "none, reported", r);
    std::printf("step size 2 ms vs 0.5 ms, %s, %s: held lift %.2f %%, extrapolated %.2f %% of the range (ratio %.2f; "
                "tol %s)\n", label, kName[c], e_off, e_on, e_on / e_off, tol);
    if (r > 0.0) {
      EXPECT_LT(e_on, r * e_off) << kName[c] << ", " << label;
    }
  }
}

// 1e. The held lift extrapolated to mid-frame (RotorOptions::inflow_forcing_extrapolated), 2 ms against 0.5 ms, both
// with the option (the scheme's own convergence), the Bo105 elastic rotor with the cyclic of 1a at mu 0.1 and 0.3,
// over one revolution as 1a. Holding the frame's lift delays the lift-wake loop by half a frame (first order in the
// step); the extrapolation makes it second order, so the error of the loads the wake feeds back on (thrust, hub
// roll and pitch) falls. ASSERTED: at mu 0.1 Fz, Mx and My each at most half of the held lift's; at mu 0.3 Fz and
// Mx at most 3/4 of it. Measured 2026-12-18 (held -> extrapolated, % of the range): mu 0.1 Fz 6.8 -> 2.0, Mx 18.7 ->
// 1.9, My 16.2 -> 2.2; mu 0.3 Fz 9.4 -> 5.6, Mx 4.9 -> 3.1, My 4.9 -> 3.8. Printed, not asserted: the in-plane forces
// (mu 0.3 Fx 7.9 -> 8.5, Fy 13.6 -> 12.3: the inboard reversed-flow loads of docs/rotor.md, not the wake) and Mz.
// The 2 % stays not met at mu 0.3.
TEST(RotorValidationStepSize, TheLiftExtrapolatedToMidFrameTakesTheLiftWakeLoopToSecondOrder) {
  RotorOptions held = test::bo105_elastic_options();
  held.inflow_forcing_extrapolated = false;
  RotorOptions extrapolated = held;
  extrapolated.inflow_forcing_extrapolated = true;
  extrapolated.inflow_forcing_extrapolated_max_radial_index = 99;  // every state: the scheme's order (33 states)
  for (const double mu : {0.1, 0.3}) {
    RotorInputs in = forward_flight(held);
    in.wind_body_m_s = test::tunnel_wind_body_m_s(held, mu, deg_to_rad(-5.0));
    const std::string label = "mu " + std::to_string(mu).substr(0, 3);
    // The asserted ratio (0: printed only): mu 0.1 Fz, Mx, My; mu 0.3 Fz, Mx.
    expect_error_ratios(label.c_str(), held, extrapolated, in, [mu](std::size_t c) {
      return mu < 0.2 ? (c >= 2 && c <= 4 ? 0.5 : 0.0) : (c == 2 || c == 3 ? 0.75 : 0.0);
    });
  }
}

// 1f. The default on the rotor the aircraft flies: config/bo105.yaml's (NACA 23012, full L-B, Peters-He 62 states),
// the lift extrapolated to mid-frame for the wake states (r, j) with j <= 5 and held for the faster ones
// (RotorOptions::inflow_forcing_extrapolated_max_radial_index), against the held lift for every state; 2 ms against
// 0.5 ms as 1a, with 1a's cyclic, in hover and at mu 0.2. ASSERTED: the hub roll and pitch moments' errors at most
// half the held lift's. Measured 2026-12-18 (scratch, four revolutions; held -> default, % of the range): hover Mx
// 9.6 -> 2.9, My 14.4 -> 1.5; mu 0.2 Mx 3.2 -> 1.1, My 5.4 -> 1.0 (the forces are printed: hover Fz 7.9 -> 7.6).
TEST(RotorValidationStepSize, TheDefaultExtrapolationHalvesTheHubMomentErrorOfTheFlownWake) {
  const RotorOptions flown = config::wind_tunnel_rotor_options(
      config::load_rotor_config(rotorsim::test::bo105_source_file("/config/bo105.yaml")), 62);
  ASSERT_TRUE(flown.inflow_forcing_extrapolated);
  ASSERT_EQ(flown.inflow_forcing_extrapolated_max_radial_index, 5);
  RotorOptions held = flown;
  held.inflow_forcing_extrapolated = false;
  for (const double mu : {0.0, 0.2}) {
    RotorInputs in = forward_flight(flown);
    in.wind_body_m_s = test::tunnel_wind_body_m_s(flown, mu, deg_to_rad(-5.0));
    const std::string label = "config rotor, 62 states, the default, mu " + std::to_string(mu).substr(0, 3);
    expect_error_ratios(label.c_str(), held, flown, in, [](std::size_t c) { return c == 3 || c == 4 ? 0.5 : 0.0; });
  }
}

// 1g. Why the fast wake states keep the held lift: with every state of the 62-state wake extrapolated, the rotor of
// config/bo105.yaml diverges in hover from rest within a second at 2 ms (on y' = lambda y with its forcing from the
// state, Adams-Bashforth 2 is stable for h lambda in (-1, 0), half the held forcing's interval); with the default
// (j <= 5) it stays bounded for the same 4 s, and its last revolution's mean thrust is the held lift's (every state
// held, the scheme before the option) within 0.1 % (measured 1.2e-5). ASSERTED all three. Measured 2026-12-18:
// every state, divergence at 0.50 s; j <= 7, bounded in hover but divergence at mu 0.3 after 1.5 s (scratch).
TEST(RotorValidationStepSize, EveryWakeStateExtrapolatedDivergesAtSixtyTwoStatesTheDefaultStaysBounded) {
  const RotorOptions flown = config::wind_tunnel_rotor_options(
      config::load_rotor_config(rotorsim::test::bo105_source_file("/config/bo105.yaml")), 62);
  struct Run {
    long diverged_at_frame = -1;
    double last_revolution_thrust_N = 0.0;
  };
  const auto hover_from_rest = [](const RotorOptions& o) {
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    RotorInputs in;
    in.theta0_rad = deg_to_rad(8.0);
    const long frames = std::lround(4.0 / o.dt_s), per_rev = test::frames_per_revolution(o);
    Run r;
    for (long n = 0; n < frames; ++n) {
      double thrust_N = 0.0;
      try {
        thrust_N = rotor_step(m, in, o.dt_s, st, ws).performance.thrust_N;
      } catch (const std::exception&) {
        r.diverged_at_frame = n;
        return r;
      }
      if (!(std::abs(thrust_N) < 1e6)) {  // a runaway before the first non-finite value
        r.diverged_at_frame = n;
        return r;
      }
      if (n >= frames - per_rev) r.last_revolution_thrust_N += thrust_N / static_cast<double>(per_rev);
    }
    return r;
  };
  RotorOptions held = flown, every = flown;
  held.inflow_forcing_extrapolated = false;
  every.inflow_forcing_extrapolated_max_radial_index = 99;
  const Run r_held = hover_from_rest(held), r_every = hover_from_rest(every), r_default = hover_from_rest(flown);
  const auto said = [&](const char* what, const Run& r) {
    if (r.diverged_at_frame < 0)
      std::printf("62 states, hover from rest, 2 ms, %s: bounded for 4 s, last revolution's thrust %.1f N\n", what,
                  r.last_revolution_thrust_N);
    else
      std::printf("62 states, hover from rest, 2 ms, %s: diverged at %.3f s\n", what,
                  static_cast<double>(r.diverged_at_frame) * flown.dt_s);
  };
  said("held lift", r_held);
  said("every state extrapolated (expected: divergence)", r_every);
  said("j <= 5 extrapolated (the default)", r_default);
  ASSERT_EQ(r_held.diverged_at_frame, -1);
  EXPECT_GE(r_every.diverged_at_frame, 0);
  ASSERT_EQ(r_default.diverged_at_frame, -1);
  const double dT = std::abs(r_default.last_revolution_thrust_N / r_held.last_revolution_thrust_N - 1.0);
  std::printf("  the default's mean thrust against the held lift's: %.3e (tol 1e-3)\n", dT);
  EXPECT_LT(dT, 1e-3);
}

// 1d. The mean hub loads, 2 ms against 0.5 ms: the rotor of config/bo105.yaml (its elastic blade, NACA 23012, full
// L-B, Peters-He 33 states) in the tunnel at mu 0.2 and 0.3 (alpha_s -4 deg, theta0 8, theta1s -4, theta1c 1 deg),
// 4 s from rest, thrust, torque and the hub moment averaged over the last 4 revolutions. With the inflow forcing at
// mid-frame (the default): ASSERTED within 0.5 % (thrust, torque) and within the step-size band, 2 %, of
// the hub moment's magnitude (roll, pitch; a first try at 1 % failed at mu 0.3's pitch, 1.06 %, so the band is the
// issue's, not a tighter one of ours). Measured 2026-12-17 (mu 0.2 / 0.3): thrust 0.08 / 0.17 %, torque 0.12 / 0.11 %,
// roll 0.24 / 0.37 %, pitch 0.01 / 1.06 % of |M|. With the forcing at t_n (printed; the default until then): thrust
// 2.8 / 2.8 %, torque 1.4 / 1.1 %, roll 2.5 / 5.5 %, pitch 2.3 / 7.0 %: it fails every one of these bounds.
struct MeanLoads {
  double thrust_N = 0, torque_N_m = 0, roll_N_m = 0, pitch_N_m = 0;
};
MeanLoads mean_loads(double dt_s, bool mid_frame, double mu) {
  RotorOptions o = config::wind_tunnel_rotor_options(
      config::load_rotor_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"), 33);
  o.dt_s = dt_s;
  o.inflow_forcing_mid_frame = mid_frame;
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  analysis::RotorControls c;
  c.theta0_rad = deg_to_rad(8.0);
  c.theta1s_rad = deg_to_rad(-4.0);
  c.theta1c_rad = deg_to_rad(1.0);
  const RotorInputs in = analysis::wind_tunnel_inputs(analysis::condition_for_advance_ratio(m, mu, deg_to_rad(-4.0)), c);
  const long n = std::lround(4.0 / dt_s), window = 4 * std::lround(2.0 * kPi / (o.omega_rad_s * dt_s));
  MeanLoads r;
  for (long i = 0; i < n; ++i) {
    const RotorOutputs out = rotor_step(m, in, dt_s, st, ws);
    if (i < n - window) continue;
    r.thrust_N += out.performance.thrust_N / window;
    r.torque_N_m += out.performance.torque_N_m / window;
    r.roll_N_m += out.body.moment_about_cg_N_m.x() / window;
    r.pitch_N_m += out.body.moment_about_cg_N_m.y() / window;
  }
  return r;
}

TEST(RotorValidationStepSize, MeanHubLoadsAtTwoMillisecondsMatchHalfAMillisecond) {
  for (const double mu : {0.2, 0.3}) {
    const MeanLoads ref = mean_loads(0.0005, true, mu);
    const double moment = std::hypot(ref.roll_N_m, ref.pitch_N_m);
    for (const bool mid : {true, false}) {
      const MeanLoads a = mean_loads(0.002, mid, mu);
      const double dT = std::abs(a.thrust_N - ref.thrust_N) / ref.thrust_N;
      const double dQ = std::abs(a.torque_N_m - ref.torque_N_m) / ref.torque_N_m;
      const double dL = std::abs(a.roll_N_m - ref.roll_N_m) / moment, dM = std::abs(a.pitch_N_m - ref.pitch_N_m) / moment;
      std::printf("mean hub loads, mu %.1f, 2 ms (forcing %s) vs 0.5 ms: thrust %.1f vs %.1f N (%.2f %%), torque %.1f vs "
                  "%.1f N m (%.2f %%), roll %.1f vs %.1f, pitch %.1f vs %.1f N m (%.2f %%, %.2f %% of |M| %.0f N m)%s\n",
                  mu, mid ? "at mid-frame, the default" : "at t_n, printed", a.thrust_N, ref.thrust_N, 100 * dT,
                  a.torque_N_m, ref.torque_N_m, 100 * dQ, a.roll_N_m, ref.roll_N_m, a.pitch_N_m, ref.pitch_N_m, 100 * dL,
                  100 * dM, moment, mid ? " (tol 0.5 %, 0.5 %, 2 %, 2 %)" : "");
      if (mid) {
        EXPECT_LT(dT, 0.005);
        EXPECT_LT(dQ, 0.005);
        EXPECT_LT(dL, 0.02);
        EXPECT_LT(dM, 0.02);
      }
    }
  }
}


// 1b. A step of 20 deg of azimuth, dt = (20/360) 2 pi / Omega = 7.86 ms, the same rotor in hover (theta0 8 deg) and
// in the mu = 0.3 flight, for 10 s. "Bounded" numerically: every output and modal coordinate finite; tip flap
// (|beta_0| + |beta_1|) below 10 deg, tip lag below 5 deg and every torsion modal coordinate below 5 deg (the
// 2 ms test's limits, test_rotor_step.cpp); no growth: the largest |q| of every mode over the last 2 s at most 1.5
// times that over seconds 6-8. The run stops as diverged when a modal coordinate passes 1 (m or rad): past that,
// Peters-He's sub-step count (proportional to the mass flow) grows without bound and the step never returns.
// The first mode to grow is reported: the largest ratio of its max |q| between consecutive quarter seconds.
// Reported, not asserted (the claim is not met). RESULT (2026-12-17): NOT MET. Default: lag mode 2 (5.2 P, omega h = 1.81, end load held) grows x21 in 8 steps, the
// rotor diverges at 0.06 s (hover) and 0.14 s (mu 0.3). With the L-B lags on: torsion mode 2 (10.5 P, omega h =
// 3.66, held) grows at about 3 /s from 0.4 s, NaN at 1.6 s. The open gap: docs/rotor.md.
//
// Runs 4-7 add ModalResponseOptions::quasi_static_beyond_nyquist (the modes with omega h > 2, above 5.7P here, respond
// quasi-statically). With the L-B lags on as well (runs 4-5) the claim holds, and that is ASSERTED: bounded for 10 s
// in hover and at mu 0.3. With the default lags off (runs 6-7, printed) it still diverges: the lift of t_n, held over
// the step, drives the wake, a loop whose gain exceeds 1 at this step (docs/rotor.md "The 20 deg step").
// Runs 8-9, the DEFAULT options (lags off): at this step their long-step threshold (RotorOptions::
// long_step_threshold_rad, 5.5 deg) turns on the quasi-static fast modes and RotorOptions::implicit_wake_coupling (the
// lift's response to the wake taken implicitly over the step, inflow/implicit_lift_coupling.hpp) by itself (asserted:
// the model's options have both on; runs 0-7 set the threshold to infinity to fly the schemes they name). ASSERTED: bounded for 10 s in hover and at mu 0.3, and the mean thrust and
// torque over the last revolution within 1 % of the same rotor's at 2 ms with the default options (a second
// computation of the same flight; measured 2026-12-18: thrust +0.37 % hover, +0.46 % mu 0.3, torque within 0.4 %).
TEST(RotorValidationStepSize, TwentyDegreesOfAzimuthPerStepReported) {
  // The same flights at 2 ms with the default options: the mean thrust and torque of the last revolution of 10 s.
  auto reference = [](bool hover) {
    const RotorOptions o = test::bo105_elastic_options();
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    const RotorInputs in = hover_or_forward(o, hover);
    const int steps = static_cast<int>(std::lround(10.0 / o.dt_s)), rev = test::frames_per_revolution(o);
    double thrust = 0.0, torque = 0.0;
    for (int n = 0; n < steps; ++n) {
      const RotorOutputs r = rotor_step(m, in, o.dt_s, st, ws);
      if (n >= steps - rev) thrust += r.performance.thrust_N / rev, torque += r.performance.torque_N_m / rev;
    }
    return std::array<double, 2>{thrust, torque};
  };
  const std::array<double, 2> ref_hover = reference(true), ref_mu03 = reference(false);
  for (const int run : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}) {
    const bool hover = run % 2 == 0, quasi_static = run >= 4, implicit_wake = run >= 8;
    const bool lags_on = run == 2 || run == 3 || run == 4 || run == 5;  // runs 2-3 printed only; 4-5 asserted
    RotorOptions o = test::bo105_elastic_options();
    o.lb.shed_wake_lag = lags_on;
    o.quasi_static_beyond_nyquist = quasi_static;
    o.implicit_wake_coupling = implicit_wake;
    // Runs 0-7 fly the schemes they name; runs 8-9 the default options, whose long-step threshold (5.5 deg) turns the
    // long-step scheme on by itself at this step (RotorOptions::long_step_threshold_rad).
    if (run < 8) o.long_step_threshold_rad = std::numeric_limits<double>::infinity();
    else o.quasi_static_beyond_nyquist = o.implicit_wake_coupling = false;
    o.dt_s = (20.0 / 360.0) * 2.0 * kPi / o.omega_rad_s;
    const RotorModel m(o);
    ASSERT_EQ(m.options().quasi_static_beyond_nyquist, quasi_static);
    ASSERT_EQ(m.options().implicit_wake_coupling, implicit_wake);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    const RotorInputs in = hover_or_forward(o, hover);
    const int steps = static_cast<int>(std::lround(10.0 / o.dt_s)), quarter = static_cast<int>(std::lround(0.25 / o.dt_s));
    const int nm = m.modal.n_modes();
    bool bounded = true;
    double max_flap = 0.0, max_lag = 0.0, max_twist = 0.0, t_end = 0.0;
    Eigen::VectorXd q_6_8 = Eigen::VectorXd::Zero(nm), q_8_10 = q_6_8, window = q_6_8, previous = q_6_8;
    double first_growth = 0.0, first_growth_t = 0.0, mean_thrust = 0.0, mean_torque = 0.0;
    int first_mode = -1;
    const int rev = static_cast<int>(std::lround(2.0 * kPi / (o.omega_rad_s * o.dt_s)));
    Eigen::VectorXd q_early = Eigen::VectorXd::Zero(nm), q_last = q_early;
    for (int n = 0; n < steps; ++n) {
      const RotorOutputs out = rotor_step(m, in, o.dt_s, st, ws);
      t_end = (n + 1) * o.dt_s;
      const bool finite = std::isfinite(out.performance.thrust_N) && out.body.force_N.allFinite() &&
                          out.body.moment_about_cg_N_m.allFinite() && st.modal.q.allFinite();
      if (!finite || st.modal.q.cwiseAbs().maxCoeff() > 1.0 || !(std::abs(st.peters_he.lambda_m) < 0.5)) {
        bounded = false;
        break;
      }
      if (n >= steps - rev) mean_thrust += out.performance.thrust_N / rev, mean_torque += out.performance.torque_N_m / rev;
      max_flap = std::max(max_flap, std::abs(out.flap.collective) + std::hypot(out.flap.cos1, out.flap.sin1));
      max_lag = std::max(max_lag, std::abs(out.lag.collective) + std::hypot(out.lag.cos1, out.lag.sin1));
      for (int k = 0; k < m.modal.count[2]; ++k)
        max_twist = std::max(max_twist, st.modal.q.row(m.modal.first[2] + k).cwiseAbs().maxCoeff());
      const Eigen::VectorXd q_abs = st.modal.q.cwiseAbs().rowwise().maxCoeff();
      if (n == 2) q_early = q_abs;
      q_last = q_abs;
      if (t_end > 6.0) (t_end > 8.0 ? q_8_10 : q_6_8) = (t_end > 8.0 ? q_8_10 : q_6_8).cwiseMax(q_abs);
      window = window.cwiseMax(q_abs);
      if ((n + 1) % quarter == 0) {
        if (n + 1 > quarter && first_mode < 0)
          for (int k = 0; k < nm; ++k)
            if (window(k) > 1e-3 && window(k) > 2.0 * previous(k) && window(k) / previous(k) > first_growth)
              first_growth = window(k) / previous(k), first_mode = k, first_growth_t = t_end;
        previous = window;
        window.setZero();
      }
    }
    double growth = 0.0;
    for (int k = 0; k < nm && bounded; ++k) growth = std::max(growth, q_8_10(k) / q_6_8(k));
    if (!bounded && first_mode < 0)  // diverged within a quarter second: the largest growth since the third step
      for (int k = 0; k < nm; ++k)
        if (q_early(k) > 0.0 && q_last(k) > 1e-3 && q_last(k) / q_early(k) > first_growth)
          first_growth = q_last(k) / q_early(k), first_mode = k, first_growth_t = t_end;
    std::printf("20 deg azimuth step (dt %.3f ms), Bo105 elastic, %s, %s, L-B shed-wake lags %s, modes with omega h > 2 %s, "
                "wake coupling %s: bounded for 10 s: %s (stopped at %.2f s); max tip "
                "flap %.2f deg (tol 10), tip lag %.2f deg (tol 5), torsion coordinate %.2f deg (tol 5); growth max|q| "
                "8-10 s / 6-8 s %.3f (tol 1.5)\n",
                1e3 * o.dt_s, hover ? "hover" : "mu 0.3",
                run < 8 ? "long-step threshold off (the scheme as named)" : "the default options (long-step threshold 5.5 deg)",
                lags_on ? "on" : "off (the default)", quasi_static ? "quasi-static" : "exact (the 2 ms default)",
                implicit_wake ? "implicit" : "explicit (the 2 ms default)",
                bounded ? "yes" : "NO", t_end, math::rad_to_deg(max_flap), math::rad_to_deg(max_lag), math::rad_to_deg(max_twist),
                growth);
    if (first_mode >= 0) {
      const ModalParameters& wm = m.modal.modes[static_cast<std::size_t>(first_mode)];
      std::printf("  first mode to grow (x2 within a quarter second, or most since the third step): %s %d (omega %.0f rad/s = %.1f P, omega h %.2f, end "
                  "load %s), x%.1f by t = %.2f s\n",
                  blade::to_string(wm.dof), wm.number, wm.omega_rad_s, wm.omega_rad_s / o.omega_rad_s, wm.omega_rad_s * o.dt_s,
                  m.end_load_extrapolation(first_mode) > 0.0 ? "extrapolated" : "held", first_growth, first_growth_t);
    }
    // The claim (bounded for 10 s at a 20 deg step) is reported, not asserted: not met (2026-12-17).
    // Asserted: the run's bookkeeping holds, i.e. a run that is not bounded named the mode that grew.
    std::printf("  issue: bounded for 10 s at 20 deg per step: %s\n", bounded ? "met" : "NOT MET (reported)");
    EXPECT_TRUE(bounded || first_mode >= 0);
    if (implicit_wake && bounded) {
      const std::array<double, 2>& ref = hover ? ref_hover : ref_mu03;
      const double dT = (mean_thrust - ref[0]) / ref[0], dQ = (mean_torque - ref[1]) / ref[1];
      std::printf("  mean over the last revolution against 2 ms (default options): thrust %.1f N vs %.1f N (%+.2f %%, tol 1 %%), "
                  "torque %.1f N m vs %.1f N m (%+.2f %%, tol 1 %%)\n",
                  mean_thrust, ref[0], 100.0 * dT, mean_torque, ref[1], 100.0 * dQ);
      EXPECT_LT(std::abs(dT), 0.01);
      EXPECT_LT(std::abs(dQ), 0.01);
    }
    if (implicit_wake) {
      EXPECT_TRUE(bounded);
    }
    if ((quasi_static && lags_on) || implicit_wake) {  // runs 4-5 and 8-9: asserted
      EXPECT_TRUE(bounded);
      EXPECT_LT(max_flap, deg_to_rad(10.0));
      EXPECT_LT(max_lag, deg_to_rad(5.0));
      EXPECT_LT(max_twist, deg_to_rad(5.0));
      EXPECT_LT(growth, 1.5);
    }
  }
}

// 1b'. The implicit wake coupling at 2 ms in hover, where the explicit step's solution is steady in the blades' frame:
// the correction vanishes when the blade-seen inflow does not change (its (s_1 - s_0) . x_n term keeps the m = N_b
// pattern that turns with the blades from reading as a change), so the settled thrust and mean inflow equal the
// explicit run's (the two transients differ; their difference decays). Without that term the coupling biased the
// hover thrust by +0.8 % per degree of step (2026-12-18, docs/rotor.md). And the coupled step allocates nothing.
// The explicit run is the default, the wake's lift extrapolated to mid-frame (RotorOptions::inflow_forcing_extrapolated,
// which the implicit coupling ignores): its transient decays more slowly than the held lift's, so 20 s. Measured
// 2026-12-18, thrust difference to the implicit run at 5 / 10 / 20 / 30 s: extrapolated 2.3e-5, 2.9e-6, 2.6e-8,
// 1.4e-10; held 1.0e-5, 6.2e-7, 9.2e-9, 5.3e-11.
TEST(RotorValidationStepSize, ImplicitWakeCouplingKeepsTheHoverSolutionAndAllocatesNothing) {
  constexpr int kSettleFrames = 10000;  // 20 s: the transients differ (2.9e-6 of the thrust at 10 s, 2.6e-8 at 20 s)
  double thrust[2] = {0.0, 0.0}, lambda[2] = {0.0, 0.0};
  std::size_t allocations = 0;
  for (const int implicit : {0, 1}) {
    RotorOptions o = test::bo105_elastic_options();
    o.implicit_wake_coupling = implicit == 1;
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    RotorInputs in;
    in.theta0_rad = deg_to_rad(8.0);
    RotorOutputs out;
    for (int n = 0; n < kSettleFrames; ++n) out = rotor_step(m, in, o.dt_s, st, ws);
    {
      rotorsim::test::AllocationCounter c;
      out = rotor_step(m, in, o.dt_s, st, ws);
      if (implicit == 1) allocations = c.count();
    }
    thrust[implicit] = out.performance.thrust_N;
    lambda[implicit] = st.peters_he.lambda_m;
  }
  const double dT = std::abs(thrust[1] - thrust[0]) / thrust[0], dl = std::abs(lambda[1] - lambda[0]) / lambda[0];
  std::printf("hover, 2 ms, settled 20 s: thrust explicit %.6f N, implicit wake coupling %.6f N (relative difference %.2e, "
              "tol 1e-6); lambda_m %.8f vs %.8f (%.2e, tol 1e-6); allocations of a coupled step %zu\n",
              thrust[0], thrust[1], dT, lambda[0], lambda[1], dl, allocations);
  EXPECT_LT(dT, 1e-6);
  EXPECT_LT(dl, 1e-6);
  EXPECT_EQ(allocations, 0u);
}

// 1c. The frame step itself, 2 ms, with the rotor's default L-B options (shed-wake lags off, changed on 2026-12-17;
// test_rotor_step.cpp's 2 s run keeps them on): the same rotor in hover and at mu 0.3 for 10 s, bounded in the
// sense of 1b (finite, tip flap < 10 deg, lag < 5 deg, torsion coordinates < 5 deg, max |q| over 8-10 s at most
// 1.5 times that over 6-8 s).
TEST(RotorValidationStepSize, TwoMillisecondFramesWithTheDefaultOptionsStayBoundedForTenSeconds) {
  for (const bool hover : {true, false}) {
    const RotorOptions o = test::bo105_elastic_options();
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    const RotorInputs in = hover_or_forward(o, hover);
    bool bounded = true;
    double max_flap = 0.0, max_lag = 0.0, max_twist = 0.0;
    Eigen::VectorXd q_6_8 = Eigen::VectorXd::Zero(m.modal.n_modes()), q_8_10 = q_6_8;
    for (int n = 0; n < 5000 && bounded; ++n) {
      const RotorOutputs out = rotor_step(m, in, o.dt_s, st, ws);
      bounded = std::isfinite(out.performance.thrust_N) && st.modal.q.allFinite() && st.modal.q.cwiseAbs().maxCoeff() < 1.0 &&
                std::abs(st.peters_he.lambda_m) < 0.5;
      max_flap = std::max(max_flap, std::abs(out.flap.collective) + std::hypot(out.flap.cos1, out.flap.sin1));
      max_lag = std::max(max_lag, std::abs(out.lag.collective) + std::hypot(out.lag.cos1, out.lag.sin1));
      for (int k = 0; k < m.modal.count[2]; ++k)
        max_twist = std::max(max_twist, st.modal.q.row(m.modal.first[2] + k).cwiseAbs().maxCoeff());
      const double t = (n + 1) * o.dt_s;
      if (t > 6.0) (t > 8.0 ? q_8_10 : q_6_8) = (t > 8.0 ? q_8_10 : q_6_8).cwiseMax(st.modal.q.cwiseAbs().rowwise().maxCoeff());
    }
    const double growth = bounded ? q_8_10.cwiseQuotient(q_6_8).maxCoeff() : 0.0;
    std::printf("2 ms frames, default L-B options (shed-wake lags off), Bo105 elastic, %s, 10 s: bounded %s; max tip flap "
                "%.2f deg (tol 10), tip lag %.2f deg (tol 5), torsion coordinate %.2f deg (tol 5); growth %.3f (tol 1.5)\n",
                hover ? "hover" : "mu 0.3", bounded ? "yes" : "NO", math::rad_to_deg(max_flap), math::rad_to_deg(max_lag),
                math::rad_to_deg(max_twist), growth);
    EXPECT_TRUE(bounded);
    EXPECT_LT(max_flap, deg_to_rad(10.0));
    EXPECT_LT(max_lag, deg_to_rad(5.0));
    EXPECT_LT(max_twist, deg_to_rad(5.0));
    EXPECT_LT(growth, 1.5);
  }
}

}  // namespace
}  // namespace rotorsim::rotor
