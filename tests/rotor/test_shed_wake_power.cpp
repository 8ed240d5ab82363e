// Issue 14's rotor validation items (label validation; each test prints what it compared, the error and the
// tolerance):
//  1. the shed wake counted once: the thrust response to a collective ramp in hover with Peters-He in the loop,
//     L-B's shed-wake lags off (Peters-He alone carries the shed wake: the rotor's default) against on (both), with
//     the delay predicted from the L-B indicial (Wagner-type) function at the 0.75 R section;
//  2. power split and figure of merit in hover: induced power sum lambda Omega R dT plus profile power sum D U
//     against the shaft power, the figure of merit against the momentum ideal C_T^1.5 / sqrt 2;
//  3. the wake's induced-flow change kept out of L-B's impulsive loads (RotorOptions::impulsive_excludes_wake_rate,
//     docs/rotor.md "Decisions"): the Bo105's elastic rotor with the 62- and 96-state wakes stays bounded and
//     settles in hover, against the alternative (the change in the impulsive terms), reported.
#include "rotor_test_support.hpp"

#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/core/errors.hpp"

#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::rotor {
namespace {

using math::deg_to_rad;
using math::kPi;

// A Bo105-sized rotor with rigid blades (the blade dynamics would add their own lags), flat plate, Peters-He.
RotorOptions rigid_hover(double dt_s, bool shed_wake_lag) {
  RotorOptions o;
  o.n_blades = 4;
  o.radius_m = 4.91;
  o.root_offset_m = 0.37;
  o.root_cutout_m = 0.2 * 4.91;
  o.chord_m = 0.27;
  o.linear_twist_rad = deg_to_rad(-8.0);
  o.omega_rad_s = 44.4;
  o.mass_per_length_kg_m = 6.0;
  o.modes_per_dof = {0, 0, 0};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = {aero::LbMode::Full, shed_wake_lag};
  o.inflow = InflowChoice::PetersHe;
  o.peters_he.max_harmonic = 4;  // 33 states
  o.peters_he.max_power = 8;
  o.dt_s = dt_s;
  return o;
}

// The indicial circulatory response of L-B (leishman_beddoes.md section 2b: phi(s) = 1 - A1 e^{-b1 beta^2 s}
// - A2 e^{-b2 beta^2 s}, s = 2 V t / c semichords) to a ramp of duration tau_r: y(t) = (1/tau_r) int over
// [max(0, t - tau_r), t] of phi(u) du, with int_0^u phi = u - sum A_i T_i (1 - e^{-u/T_i}), T_i = c/(2 V b_i beta^2).
double indicial_ramp_response(const aero::LbParameters& p, double V, double a, double c, double tau_r, double t) {
  const double M = V / a, beta2 = 1.0 - M * M;
  const double T1 = c / (2.0 * V * p.b1 * beta2), T2 = c / (2.0 * V * p.b2 * beta2);
  auto integral = [&](double u) {
    return u <= 0.0 ? 0.0 : u - p.A1 * T1 * (1.0 - std::exp(-u / T1)) - p.A2 * T2 * (1.0 - std::exp(-u / T2));
  };
  return (integral(t) - integral(t - tau_r)) / tau_r;
}

struct StepResponse {
  double T0, Tf, t63;                  // thrust before and long after, time of 63 % of the step from the ramp start
  std::vector<double> t_s, thrust_N;   // the first 50 ms
};

StepResponse collective_ramp(const RotorOptions& o, double theta0, double theta1, double tau_r) {
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  RotorInputs in;
  in.theta0_rad = theta0;
  const int rev = test::frames_per_revolution(o);
  const int settle = static_cast<int>(std::lround(3.0 / o.dt_s));
  StepResponse r{0.0, 0.0, -1.0, {}, {}};
  for (int n = 0; n < settle; ++n) {
    const double T = rotor_step(m, in, o.dt_s, st, ws).performance.thrust_N;
    if (n >= settle - rev) r.T0 += T / rev;
  }
  // Thrust at t_n (the state's instant) with the collective held over the frame at its value at t_n.
  const int after = static_cast<int>(std::lround(2.0 / o.dt_s));
  std::vector<double> T(static_cast<std::size_t>(after));
  for (int n = 0; n < after; ++n) {
    const double t = n * o.dt_s;
    in.theta0_rad = theta0 + (theta1 - theta0) * std::min(1.0, t / tau_r);
    T[static_cast<std::size_t>(n)] = rotor_step(m, in, o.dt_s, st, ws).performance.thrust_N;
    if (n >= after - rev) r.Tf += T[static_cast<std::size_t>(n)] / rev;
    if (t < 0.05) r.t_s.push_back(t), r.thrust_N.push_back(T[static_cast<std::size_t>(n)]);
  }
  const double target = r.T0 + 0.63 * (r.Tf - r.T0);
  for (int n = 1; n < after && r.t63 < 0.0; ++n)
    if (T[static_cast<std::size_t>(n)] >= target) {  // linear interpolation between frames
      const double a = T[static_cast<std::size_t>(n - 1)], b = T[static_cast<std::size_t>(n)];
      r.t63 = (n - 1 + (target - a) / (b - a)) * o.dt_s;
    }
  return r;
}

// 1. Hover, rigid blades, Peters-He 33 states, full L-B on the flat plate, dt 0.5 ms (the delay is a few ms):
// collective 6 -> 8 deg as a 10 ms ramp (a step would be met first by L-B's impulsive lift, which both settings
// share and which alone exceeds 63 % of the final increment). With the shed-wake lags on, the circulatory lift
// follows the ramp through the indicial function, so the thrust reaches 63 % of its final increment later.
// Prediction X: at the 0.75 R section (V = 0.75 Omega R, M = V/a), the ramp response of the indicial function
// (indicial_ramp_response above) reaches the level the lag-free case reaches at its measured t63 (the ramp
// fraction t63/tau_r) X later. ASSERTED: the measured delay within [0.5, 1.5] X (the thrust is a span integral:
// inboard sections are slower, so their indicial times longer, outboard ones shorter; the inflow's growth and the
// impulsive part are common to both to first order); the final increments agree to 0.2 % (the lags vanish in a
// steady state); and the thrust 2 ms into the ramp is lower with the lags (they can only delay the circulatory
// rise). Printed: the final increment against the blade-element closed form with uniform-inflow momentum feedback
// Delta C_T = (sigma a/2) Delta theta (1 - e^3)/3 / (1 + (sigma a/2)(1 - e^2)/(8 lambda)) (reported: Peters-He's
// inflow is not uniform).
TEST(RotorValidationShedWake, CollectiveRampThrustIsDelayedByTheIndicialLagOnlyWhenItIsCountedTwice) {
  const double dt = 0.0005, tau_r = 0.010, th0 = deg_to_rad(6.0), th1 = deg_to_rad(8.0);
  const StepResponse once = collective_ramp(rigid_hover(dt, false), th0, th1, tau_r);
  const StepResponse twice = collective_ramp(rigid_hover(dt, true), th0, th1, tau_r);
  const RotorOptions o = rigid_hover(dt, true);
  const double V = 0.75 * o.omega_rad_s * o.radius_m;
  // X: solve y(t1) = t63_once / tau_r by bisection (y increases with t).
  const double level = std::min(1.0, once.t63 / tau_r);
  double lo = 0.0, hi = 0.2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (indicial_ramp_response(o.airfoil.params, V, o.speed_of_sound_m_s, o.chord_m, tau_r, mid) < level ? lo : hi) = mid;
  }
  const double X = 0.5 * (lo + hi) - once.t63, delay = twice.t63 - once.t63;
  const double dT_once = once.Tf - once.T0, dT_twice = twice.Tf - twice.T0;
  const double rho = o.density_kg_m3, A = kPi * o.radius_m * o.radius_m, WR = o.omega_rad_s * o.radius_m;
  const double ct_f = once.Tf / (rho * A * WR * WR), lambda = std::sqrt(ct_f / 2.0), e = o.root_cutout_m / o.radius_m;
  const double sigma_a_2 = 0.5 * (o.n_blades * o.chord_m / (kPi * o.radius_m)) * 2.0 * kPi;
  const double dct_closed = sigma_a_2 * (th1 - th0) * (1.0 - e * e * e) / 3.0 / (1.0 + sigma_a_2 * (1.0 - e * e) / (8.0 * lambda));
  const double dct_once = dT_once / (rho * A * WR * WR);
  std::printf("shed wake, hover, collective 6 -> 8 deg over 10 ms, dt 0.5 ms: thrust %.0f -> %.0f N (Peters-He only) "
              "and %.0f -> %.0f N (both); t63 %.2f ms (Peters-He only) vs %.2f ms (both): delay %.2f ms, predicted "
              "from the L-B indicial function at 0.75 R (V %.0f m/s) %.2f ms (tol x0.5..x1.5)\n",
              once.T0, once.Tf, twice.T0, twice.Tf, 1e3 * once.t63, 1e3 * twice.t63, 1e3 * delay, V, 1e3 * X);
  std::printf("  final increments %.1f N vs %.1f N: rel diff %.2e (tol 2e-3); Delta C_T %.6f vs the blade-element "
              "closed form with uniform momentum feedback %.6f (%.1f %%, reported)\n",
              dT_once, dT_twice, std::abs(dT_once - dT_twice) / dT_once, dct_once, dct_closed,
              100.0 * (dct_once - dct_closed) / dct_closed);
  std::printf("  thrust in the first ms (t, Peters-He only, both):");
  for (std::size_t k = 0; k < once.t_s.size() && once.t_s[k] <= 0.0121; k += 2)
    std::printf(" (%.1f ms, %.0f, %.0f)", 1e3 * once.t_s[k], once.thrust_N[k], twice.thrust_N[k]);
  std::printf("\n");
  EXPECT_GT(delay, 0.5 * X);
  EXPECT_LT(delay, 1.5 * X);
  EXPECT_LT(std::abs(dT_once - dT_twice), 2e-3 * dT_once);
  EXPECT_LT(twice.thrust_N[4], once.thrust_N[4]);
}

// 2. Power split in hover. Rigid blades (no flapping, no radial flow), NACA 0012 (config/airfoils/naca0012_lb.yaml,
// so the profile drag is real), quasi-steady L-B (a steady state), 8 deg collective, -8 deg twist; Peters-He 33 states
// and, second, a prescribed uniform inflow. Per element, with u the air velocity relative to the section and
// F = L + D along u/|u| the aerodynamic force (L normal to u): F . u = D |u|, and u = (0, -Omega r, -v_i) in the
// (out, lead, up) axes, so the shaft power per span Omega r (-F_y) = v_i F_z + D |u| exactly:
//   P_shaft = sum w (lambda Omega R dT/dr) + sum w (D U)   (induced + profile),
// dT/dr the aerodynamic force along the shaft (RotorWorkspace::lift_N_m), lambda the element's inflow
// (lambda_elements or the prescribed one), D = q c c_d and U = |u| from the section stage. The shaft power comes from
// the hub loads (eq 80 summed, rotor_performance), another path. Tolerance 1e-9 relative (round-off of sums of
// 80 terms; the inertial loads of rigid unflapped blades in hover are radial and add no torque). Also asserted:
// profile power > 0, figure of merit FM = (C_T^1.5/sqrt 2) / C_P below 1 and the induced factor
// kappa = P_i / (T sqrt(T / (2 rho A))) at least 1 - 1e-3 for Peters-He (uniform inflow is the minimum-induced-power
// distribution for a given thrust, momentum theory) and equal to lambda / sqrt(C_T/2) for the uniform inflow.
TEST(RotorValidationPower, HoverInducedPlusProfilePowerIsTheShaftPowerAndTheFigureOfMerit) {
  for (const bool peters_he : {true, false}) {
    RotorOptions o = rigid_hover(0.002, false);
    o.airfoil = config::load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca0012_lb.yaml");
    o.lb = {aero::LbMode::QuasiSteady, false};
    if (!peters_he) o.inflow = InflowChoice::PrescribedUniform, o.prescribed_inflow_ratio = 0.055;
    const RotorModel m(o);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    RotorInputs in;
    in.theta0_rad = deg_to_rad(8.0);
    const int rev = test::frames_per_revolution(o);
    for (int n = 0; n < 25 * rev; ++n) rotor_step(m, in, o.dt_s, st, ws);
    double P = 0.0, Pi = 0.0, P0 = 0.0, T = 0.0, worst = 0.0;
    const double WR = o.omega_rad_s * o.radius_m;
    for (int n = 0; n < rev; ++n) {
      const RotorOutputs out = rotor_step(m, in, o.dt_s, st, ws);
      double pi = 0.0, p0 = 0.0;
      for (int i = 0; i < o.n_blades; ++i)
        for (int j = 0; j < o.n_elements; ++j) {
          const std::size_t p = static_cast<std::size_t>(i * o.n_elements + j);
          const double w = m.width_m[static_cast<std::size_t>(j)];
          const double lambda = peters_he ? ws.lambda_elements(j, i) : o.prescribed_inflow_ratio;
          pi += w * lambda * WR * ws.lift_N_m(j, i);
          const double U = std::sqrt(ws.u_air_b.x[p] * ws.u_air_b.x[p] + ws.u_air_b.y[p] * ws.u_air_b.y[p] +
                                     ws.u_air_b.z[p] * ws.u_air_b.z[p]);
          p0 += w * ws.sections.dynamic_pressure_Pa[p] * o.chord_m * ws.sections.cd[p] * U;
        }
      worst = std::max(worst, std::abs(out.performance.power_W - (pi + p0)) / out.performance.power_W);
      P += out.performance.power_W / rev, Pi += pi / rev, P0 += p0 / rev, T += out.performance.thrust_N / rev;
    }
    const double rho = o.density_kg_m3, A = kPi * o.radius_m * o.radius_m;
    const double ct = T / (rho * A * WR * WR), cp = P / (rho * A * WR * WR * WR);
    const double fm = std::pow(ct, 1.5) / std::sqrt(2.0) / cp, kappa = Pi / (T * std::sqrt(T / (2.0 * rho * A)));
    std::printf("hover power, rigid, NACA 0012 quasi-steady, theta0 8 deg, %s: C_T %.5f, shaft %.1f kW = induced %.1f "
                "+ profile %.1f kW; |P - (P_i + P_0)| / P max over a revolution %.1e (tol 1e-9); kappa %.4f; C_P %.6f; "
                "figure of merit %.3f (ideal C_T^1.5/sqrt2 = %.6f)\n",
                peters_he ? "Peters-He 33 states" : "uniform inflow 0.055", ct, 1e-3 * P, 1e-3 * Pi, 1e-3 * P0, worst,
                kappa, cp, fm, std::pow(ct, 1.5) / std::sqrt(2.0));
    EXPECT_LT(worst, 1e-9);
    EXPECT_GT(P0, 0.0);
    EXPECT_LT(fm, 1.0);
    if (peters_he) {
      EXPECT_GT(kappa, 1.0 - 1e-3);
    } else {
      EXPECT_NEAR(kappa, o.prescribed_inflow_ratio / std::sqrt(ct / 2.0), 1e-9);
    }
  }
}


// Hover from rest at 8 deg collective, the rotor of config/bo105.yaml (its elastic blade, NACA 23012, precone, 6
// modes per DOF, full L-B, shed-wake lags off) at the state preset: the mean thrust of each revolution of `seconds`
// and the frame of a DivergenceError (-1: none).
struct HoverRun {
  long diverged_at_frame = -1;
  std::vector<double> revolution_thrust_N;
};
HoverRun hover_from_rest(int states, bool excludes_wake_rate, double seconds) {
  RotorOptions o = config::wind_tunnel_rotor_options(
      config::load_rotor_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"), states);
  o.impulsive_excludes_wake_rate = excludes_wake_rate;
  const RotorModel model(o);
  RotorState st = make_rotor_state(model);
  RotorWorkspace ws(model);
  RotorInputs in;
  in.theta0_rad = deg_to_rad(8.0);
  const long frames = std::lround(seconds / o.dt_s);
  const long per_rev = std::lround(2.0 * kPi / (o.omega_rad_s * o.dt_s));  // 71 frames of 2 ms
  HoverRun run;
  double sum = 0.0;
  for (long n = 0; n < frames; ++n) {
    try {
      sum += rotor_step(model, in, o.dt_s, st, ws).performance.thrust_N;
    } catch (const DivergenceError&) {
      run.diverged_at_frame = n;
      return run;
    }
    if ((n + 1) % per_rev == 0) {
      run.revolution_thrust_N.push_back(sum / static_cast<double>(per_rev));
      sum = 0.0;
    }
  }
  return run;
}

TEST(RotorValidationImpulsiveLoads, HighOrderWakesStayBoundedWhenTheWakesInflowChangeIsKeptOutOfTheImpulsiveLoads) {
  // 8 s of hover: with the decision, the revolution-mean thrust settles (the last two revolutions within 0.1 %:
  // the wake's slowest time constant at this loading is ~0.3 s, so 8 s is ~25 of them); the alternative is
  // reported (it diverged within 4 s at 62 and 96 states when this was written: an explicit added-mass loop).
  for (const int states : {62, 96}) {
    const HoverRun chosen = hover_from_rest(states, true, 8.0);
    ASSERT_EQ(chosen.diverged_at_frame, -1) << states << " states diverged at frame " << chosen.diverged_at_frame;
    const std::size_t n = chosen.revolution_thrust_N.size();
    ASSERT_GE(n, 3u);
    const double last = chosen.revolution_thrust_N[n - 1], before = chosen.revolution_thrust_N[n - 2];
    const double change = std::abs(last - before) / last;
    std::printf("%d states, wake change out of the impulsive loads: thrust %.1f N, last revolution change %.2e "
                "(tolerance 1e-3)\n", states, last, change);
    EXPECT_LT(change, 1e-3);
    const HoverRun alternative = hover_from_rest(states, false, 4.0);
    if (alternative.diverged_at_frame >= 0)
      std::printf("%d states, wake change in the impulsive loads (the alternative): diverged at %.3f s\n", states,
                  alternative.diverged_at_frame * 0.002);
    else
      std::printf("%d states, wake change in the impulsive loads (the alternative): bounded for 4 s, thrust %.1f N\n",
                  states, alternative.revolution_thrust_N.back());
  }
}


// The rotor's own step (RotorOptions::steps_per_frame, config rotor_model.steps_per_frame). The rotor of
// config/bo105.yaml with the 96-state wake, (M, P) = (8, 14), in forward flight (alpha_s -3 deg, theta0 8 deg, no
// cyclic) from rest for 10 s: with the steps the config resolves for that wake (2 per 2 ms frame) it stays bounded
// and its revolution-mean thrust settles (last two revolutions within 0.1 %); with one step per frame (printed,
// the alternative) it diverged at every mu tried when this was written (2-4 s: the blade loads drive the wake one
// step late and that loop grows at 2 ms; docs/rotor.md "96 states: the rotor's own step").
struct ForwardRun {
  double diverged_at_s = -1.0;
  double last_thrust_N = 0.0, last_change = 1.0;
};
ForwardRun forward_from_rest(double mu, int steps_per_frame, double seconds) {
  RotorOptions o = config::wind_tunnel_rotor_options(
      config::load_rotor_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"), 96);
  if (steps_per_frame > 0) o.steps_per_frame = steps_per_frame;
  const RotorModel model(o);
  RotorState st = make_rotor_state(model);
  RotorWorkspace ws(model);
  const double V = mu * o.omega_rad_s * o.radius_m / std::cos(deg_to_rad(-3.0));
  RotorInputs in;
  in.theta0_rad = deg_to_rad(8.0);
  in.wind_body_m_s = V * Eigen::Vector3d(-std::cos(deg_to_rad(-3.0)), 0.0, -std::sin(deg_to_rad(-3.0)));
  const long frames = std::lround(seconds / o.dt_s);
  const long per_rev = std::lround(2.0 * kPi / (o.omega_rad_s * o.dt_s));
  ForwardRun run;
  double sum = 0.0, before = 0.0;
  for (long n = 0; n < frames; ++n) {
    try {
      const RotorOutputs out = rotor_step(model, in, o.dt_s, st, ws);
      if (!std::isfinite(out.performance.thrust_N) || !st.modal.q.allFinite()) throw DivergenceError("non-finite");
      sum += out.performance.thrust_N;
    } catch (const DivergenceError&) {
      run.diverged_at_s = n * o.dt_s;
      return run;
    }
    if ((n + 1) % per_rev == 0) {
      const double mean = sum / static_cast<double>(per_rev);
      run.last_change = before > 0.0 ? std::abs(mean - before) / mean : 1.0;
      run.last_thrust_N = before = mean;
      sum = 0.0;
    }
  }
  return run;
}

TEST(RotorValidationOwnStep, NinetySixStateWakeInForwardFlightIsBoundedWithTheStepsItsTruncationNeeds) {
  const RotorOptions resolved = config::wind_tunnel_rotor_options(
      config::load_rotor_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"), 96);
  std::printf("96 states: the config resolves %d rotor steps per %.0f ms frame\n", resolved.steps_per_frame,
              1e3 * resolved.dt_s);
  for (const double mu : {0.05, 0.2, 0.36}) {
    const ForwardRun chosen = forward_from_rest(mu, 0, 10.0);
    ASSERT_LT(chosen.diverged_at_s, 0.0) << "mu " << mu << ": diverged at " << chosen.diverged_at_s << " s";
    std::printf("mu %.2f, %d rotor steps per frame: bounded for 10 s, thrust %.1f N, last revolution change %.2e "
                "(tolerance 1e-3)\n", mu, resolved.steps_per_frame, chosen.last_thrust_N, chosen.last_change);
    EXPECT_LT(chosen.last_change, 1e-3);
    const ForwardRun alternative = forward_from_rest(mu, 1, 10.0);
    if (alternative.diverged_at_s >= 0.0)
      std::printf("mu %.2f, 1 rotor step per frame (the alternative): diverged at %.3f s\n", mu, alternative.diverged_at_s);
    else
      std::printf("mu %.2f, 1 rotor step per frame (the alternative): bounded for 10 s, thrust %.1f N\n", mu,
                  alternative.last_thrust_N);
  }
}

}  // namespace
}  // namespace rotorsim::rotor
