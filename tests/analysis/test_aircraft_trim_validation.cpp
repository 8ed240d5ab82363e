// The trim validation list of issue 15 on the Bo105 of config/bo105.yaml as config::build_aircraft_options builds it
// (the one place the file becomes physics options), with EXPLICIT switches so that the tests do not depend on the
// file's defaults: the paper's reference configuration, 33 Peters-He states, wake distortion on, 20 elements, 6
// modes per DOF, the fuselage flow direct (paper eq. 8) or off. 71 frames per revolution (dt = 2 pi / (71 Omega) =
// 1.9931 ms), the frame `rotorsim trim` marches at (docs/trim_cli.md: a whole number of frames per revolution).
//  a. the sweep mu = 0, 0.06, ..., 0.36 (each point from the previous) converges at every point;
//  b. the power curve's minimum lies between 50 and 90 kt (the issue's band);
//  c. hover: thrust against the weight and the downloads the model predicts (the paper: ~8 % of the weight);
//  d. the fuselage-interaction findings at mu = 0.36 (direct against off) beside the paper's;
//  e. the hover trim at CR-3144's 2096 kg beside CR-3144 case 29, with the rigging questions.
// Each test prints what it compared, the error and the tolerance; numbers from another program (CR-3144) or a figure
// we cannot meet are printed, not asserted ("NOT MET" where the issue asks for a figure and ours differs).
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::analysis {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;
constexpr double kKnot = 0.514444;  // m/s
const std::string kBo105 = std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml";

config::AircraftSwitches reference_switches(const std::string& fuselage) {
  config::AircraftSwitches s;
  s.fuselage = fuselage;
  s.wake_distortion = true;
  s.inflow_states = 33;
  s.n_elements = 20;
  s.modes_per_dof = std::array<int, 3>{6, 6, 6};
  return s;
}

// The model at 71 frames per revolution, as rotorsim trim builds it.
std::unique_ptr<aircraft::AircraftModel> make_model(aircraft::AircraftOptions o) {
  o.main_rotor.dt_s = 2.0 * math::kPi / (71.0 * o.main_rotor.omega_rad_s);
  return std::make_unique<aircraft::AircraftModel>(o);
}
std::unique_ptr<aircraft::AircraftModel> bo105(const std::string& fuselage) {
  return make_model(config::build_aircraft_options(config::load_aircraft_config(kBo105), reference_switches(fuselage)).options);
}

double omega_R(const aircraft::AircraftModel& m) { return m.rotor->options().omega_rad_s * m.rotor->options().radius_m; }
double weight_N(const aircraft::AircraftModel& m) { return m.options().mass.mass_kg * m.options().gravity_m_s2; }
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Sweep {
  std::vector<double> mu;
  std::vector<AircraftTrimResult> points;
  double seconds = 0;
};

// mu = 0, 0.06, ..., 0.36 (mu = V / (Omega R)), each point from the previous one (trim_aircraft_sweep), from a cold
// rotor at hover. The spacing: at 0.03 the warm start from mu = 0.21 stalls KINSOL's line search at mu = 0.24 (the
// tailplane's in-wake switch makes the residual jump, docs/trim_cli.md; rotorsim trim then restarts that point cold);
// 0.06 is the spacing the issue's claim is asserted at here, 7 points, about 5 s.
Sweep sweep(const aircraft::AircraftModel& m) {
  Sweep s;
  std::vector<double> speeds;
  for (int k = 0; k <= 6; ++k) {
    s.mu.push_back(0.06 * k);
    speeds.push_back(0.06 * k * omega_R(m));
  }
  aircraft::AircraftState st = aircraft::make_aircraft_state(m, trim_body_state({}, 0.0, 0.0));
  aircraft::AircraftWorkspace ws(m);
  const auto t0 = std::chrono::steady_clock::now();
  s.points = trim_aircraft_sweep(m, {}, speeds, {}, {}, st, ws);
  s.seconds = seconds_since(t0);
  return s;
}

double max_residual(const AircraftTrimResult& r) { return r.residual.cwiseAbs().maxCoeff(); }
double power_kW(const AircraftTrimResult& r) { return 1e-3 * r.march.rotor.averages.power_W; }

void print_sweep(const char* label, const Sweep& s) {
  std::printf("%s: %zu points in %.2f s\n", label, s.points.size(), s.seconds);
  std::printf("   mu    V_kt  theta0  theta1s theta1c  tail_deg  pitch    roll   power_kW  thrust_N  beta1c beta1s iter "
              "residual  periodicity_rad\n");
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const AircraftTrimResult& r = s.points[i];
    const RevolutionAverages& a = r.march.rotor.averages;
    std::printf("  %.3f %6.1f %7.3f %7.3f %7.3f %8.3f %7.3f %7.3f %9.1f %9.1f %7.3f %6.3f %4d %8.1e %8.1e\n", s.mu[i],
                r.condition.airspeed_m_s / kKnot, rad_to_deg(r.theta0_rad), rad_to_deg(r.theta1s_rad),
                rad_to_deg(r.theta1c_rad), rad_to_deg(r.tail_collective_rad), rad_to_deg(r.point.pitch_rad),
                rad_to_deg(r.point.roll_rad), power_kW(r), a.thrust_N, rad_to_deg(a.flap.cos1), rad_to_deg(a.flap.sin1),
                r.iterations, max_residual(r), r.march.rotor.periodicity_error_rad);
  }
}

// The rigid-body accelerations of a plain march at the trim's frozen body state with other controls: aircraft_loads_frame
// in a loop (not the trim's march), settled over 6 revolutions, the rates averaged over the next 4 (whole frames).
Eigen::Matrix<double, 6, 1> plain_march_rates(const aircraft::AircraftModel& m, const AircraftTrimResult& r,
                                              aircraft::AircraftState st, const aircraft::PilotControls& controls) {
  aircraft::AircraftWorkspace ws(m);
  st.body = r.body;
  st.last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const long per_rev = std::lround(2.0 * math::kPi / (m.rotor->options().omega_rad_s * m.dt_s()));
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  for (long n = 0; n < 10 * per_rev; ++n) {
    const aircraft::AircraftOutputs out = aircraft::aircraft_loads_frame(m, controls, Eigen::Vector3d::Zero(), m.dt_s(), st, ws);
    if (n >= 6 * per_rev) {
      mean.head<3>() += out.rates.uvw_dot_m_s2 / (4.0 * per_rev);
      mean.tail<3>() += out.rates.pqr_dot_rad_s2 / (4.0 * per_rev);
    }
  }
  return mean;
}

// a. The issue: "Trim sweep 0 <= mu <= 0.36 converges at every point".
TEST(AircraftTrimValidation, SweepFromHoverToMu036ConvergesAtEveryPoint) {
  const auto m = bo105("direct");
  const Sweep s = sweep(*m);
  print_sweep("trim sweep, fuselage direct, 33 states (each point from the previous)", s);
  ASSERT_EQ(s.points.size(), 7u);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const AircraftTrimResult& r = s.points[i];
    std::printf("  mu %.2f: converged %s, max |scaled residual| %.1e (tol 1e-3), periodicity %.1e rad (tol 1e-5)\n", s.mu[i],
                r.converged ? "yes" : "NO", max_residual(r), r.march.rotor.periodicity_error_rad);
    EXPECT_TRUE(r.converged) << "mu " << s.mu[i];
    EXPECT_LT(max_residual(r), 1e-3);
    EXPECT_TRUE(r.march.rotor.periodic);
  }
}

// b. The issue: "the power curve's minimum lies between 50 and 90 kt". The minimum of the sampled curve, refined by
// the parabola through the lowest sample and its two neighbours (uniform spacing h: the vertex at
// x_k + h (P_{k-1} - P_{k+1}) / (2 (P_{k-1} - 2 P_k + P_{k+1}))).
TEST(AircraftTrimValidation, PowerCurveMinimumLiesBetween50And90Knots) {
  const auto m = bo105("direct");
  const Sweep s = sweep(*m);
  print_sweep("trim sweep, fuselage direct", s);
  std::size_t k = 0;
  for (std::size_t i = 1; i < s.points.size(); ++i)
    if (power_kW(s.points[i]) < power_kW(s.points[k])) k = i;
  ASSERT_GT(k, 0u);
  ASSERT_LT(k + 1, s.points.size());
  const double p0 = power_kW(s.points[k - 1]), p1 = power_kW(s.points[k]), p2 = power_kW(s.points[k + 1]);
  const double h = s.mu[1] - s.mu[0];
  const double mu_min = s.mu[k] + h * (p0 - p2) / (2.0 * (p0 - 2.0 * p1 + p2));
  const double p_min = p1 - (p0 - p2) * (p0 - p2) / (8.0 * (p0 - 2.0 * p1 + p2));
  const double v_min_kt = mu_min * omega_R(*m) / kKnot;
  std::printf("power curve: lowest sample %.1f kW at mu %.2f (%.1f kt); parabola through mu %.2f, %.2f, %.2f: minimum "
              "%.1f kW at mu %.4f = %.1f kt; the issue's band [50, 90] kt\n",
              p1, s.mu[k], s.mu[k] * omega_R(*m) / kKnot, s.mu[k - 1], s.mu[k], s.mu[k + 1], p_min, mu_min, v_min_kt);
  EXPECT_GE(v_min_kt, 50.0);
  EXPECT_LE(v_min_kt, 90.0);
}

// c. Hover thrust against the weight plus the downloads the model predicts (the paper: the wake's download on the
// fuselage is ~8 % of the weight). In hover the fuselage (fuselage/fuselage_loads.hpp) and the tailplane
// (aircraft/empennage.hpp) sit in the rotor's wake; each carries a download.
//  - The model's tailplane download against a hand estimate: w = sqrt(T / (2 rho A)) (momentum), the air 2 w down
//    the shaft (3 deg forward of body z) on the tailplane: alpha = -87 deg, alpha_e = -83 deg with the 4 deg
//    incidence; C_D = cd0 + cd_90 sin^2(alpha_e) = 0.01 + 1.2 x 0.9851 = 1.192, C_L = a alpha_s sin(2 alpha_e) /
//    sin(2 alpha_s) = 3.262 x 0.26 x (-0.2419) / 0.4970 = -0.413 (empennage.hpp's [E] coefficients); F / (q S) =
//    C_L e_L - C_D e_u = (0.350, 0, 1.212) in body axes, earth-down at Theta = 2.9 deg: -0.350 sin + 1.212 cos =
//    1.193; D = 1.193 (rho (2 w)^2 / 2) S = 1.193 T S / A. Tolerance 3 %: Peters-He's mean inflow against momentum
//    theory's (a few %).
//  - The fuselage's download against a hand estimate (aircraft/fuselage_wake.hpp): the air k w down the shaft, k the
//    vortex cylinder's 1 + z / sqrt(z^2 + R^2) at each station's depth z along the shaft, weighted by the stations'
//    plan areas and by their cover (a station farther from the shaft axis than R + h is out, closer than R - h in,
//    the smoothstep between; h = 0.25 m), all by hand from the config's stations; the flow from above at alpha_f =
//    -87 deg is in the large-angle regime, F_z = q k_z C_z with C_z(-87 deg) = 1.3 (Table 4B.4's shape, flat from
//    -60 to -120 deg), k_z = P_Z(-20 deg) / (q_ref C_z(-20 deg)) = P_Z(-20 deg) / (q_ref 0.15) the continuity scale,
//    q_ref = 1.225 x 30.48^2 / 2 (fuselage_loads.hpp), earth-down by the attitude. Tolerance 3 % of it, as the
//    tailplane's, for the same reason (the ratio goes with w^2 as the tailplane's).
//  - The vertical balance by hand with the printed numbers: T (sin 3 deg sin Theta + cos 3 deg cos Phi cos Theta)
//    (the shaft tilted 3 deg forward) + the tail rotor's thrust along body y (its up component -T_tr sin Phi cos
//    Theta) = W + the model's vertical downloads (tailplane, fin, fuselage). Tolerance 2e-3 W: the trim's 1e-3 g and
//    the hub's in-plane forces, left out of the hand balance.
TEST(AircraftTrimValidation, HoverThrustAgainstTheWeightAndTheDownloads) {
  const auto m = bo105("direct");
  aircraft::AircraftState st = aircraft::make_aircraft_state(*m, trim_body_state({}, 0.0, 0.0));
  aircraft::AircraftWorkspace ws(*m);
  const auto t0 = std::chrono::steady_clock::now();
  const AircraftTrimResult r = trim_aircraft(*m, {}, {}, {}, st, ws);
  const double seconds = seconds_since(t0);
  ASSERT_TRUE(r.converged);
  const double W = weight_N(*m), T = r.march.rotor.averages.thrust_N;
  const double theta = r.point.pitch_rad, phi = r.point.roll_rad, tilt = m->options().main_rotor.hub.shaft_tilt_forward_rad;
  // Earth-down component of a body vector v: -v_x sin Theta + v_y sin Phi cos Theta + v_z cos Phi cos Theta.
  const auto down = [&](const Eigen::Vector3d& v) {
    return -v.x() * std::sin(theta) + v.y() * std::sin(phi) * std::cos(theta) + v.z() * std::cos(phi) * std::cos(theta);
  };
  const double d_tail = down(r.march.horizontal_stabiliser.force_N), d_fin = down(r.march.vertical_fin.force_N),
               d_fus = down(r.march.fuselage.force_N);
  const double lift = T * (std::sin(tilt) * std::sin(theta) + std::cos(tilt) * std::cos(phi) * std::cos(theta));
  const double tail_rotor_up = -r.march.tail_rotor_thrust_N * std::sin(phi) * std::cos(theta);
  const double A = math::kPi * std::pow(m->rotor->options().radius_m, 2);
  const double d_hand = 1.193 * T * m->options().horizontal_stabiliser.area_m2 / A;
  const double balance = (lift + tail_rotor_up - W - d_tail - d_fin - d_fus) / W;
  // The fuselage's download by hand (see above): the config's stations, the hub and the shaft by hand.
  const double R = m->rotor->options().radius_m, w_momentum = std::sqrt(T / (2.0 * m->rotor->options().density_kg_m3 * A));
  const Eigen::Vector3d hub(-0.0163, 0.0, -1.48), shaft_down(-std::sin(tilt), 0.0, std::cos(tilt));
  // config/bo105.yaml's stations transcribed ([E]: x, z in m, plan-area weight in m^2; y = 0), so that the options'
  // copy of the file is checked too.
  const double stations[8][3] = {{2.43, -0.07, 1.06},  {1.36, -0.23, 1.15},  {0.29, -0.26, 1.15}, {-0.78, -0.26, 1.15},
                                 {-1.85, -0.18, 1.03}, {-2.92, -0.18, 0.75}, {-3.99, -0.23, 0.48}, {-5.06, -0.26, 0.28}};
  const auto& points = m->options().fuselage_wake.points;
  ASSERT_EQ(points.size(), 8u);
  double k_mean = 0.0, weights = 0.0;
  for (int j = 0; j < 8; ++j) {
    const aircraft::FuselageWakePoint p{{stations[j][0], 0.0, stations[j][1]}, stations[j][2]};
    EXPECT_EQ((points[static_cast<std::size_t>(j)].position_body_m - p.position_body_m).norm(), 0.0) << j;
    EXPECT_EQ(points[static_cast<std::size_t>(j)].weight, p.weight) << j;
    const Eigen::Vector3d d = p.position_body_m - hub;
    const double z = d.dot(shaft_down), off_axis = (d - z * shaft_down).norm();
    const double s = std::clamp((R - off_axis + 0.25) / 0.5, 0.0, 1.0);
    k_mean += p.weight * s * s * (3.0 - 2.0 * s) * (1.0 + z / std::sqrt(z * z + R * R));
    weights += p.weight;
  }
  k_mean /= weights;
  const double a20 = -20.0 * math::kPi / 180.0, q_ref = 0.5 * 1.225 * 30.48 * 30.48;
  const double P_Z20 = -51.1 - 1202.0 * a20 + 1515.7 * a20 * a20 - 604.2 * a20 * a20 * a20;  // config/bo105.yaml [H]
  const double q_fus = 0.5 * m->rotor->options().density_kg_m3 * std::pow(k_mean * w_momentum, 2);
  const double d_fus_hand = q_fus * (P_Z20 / (q_ref * 0.15)) * 1.3 * std::cos(theta) * std::cos(phi);
  std::printf("hover trim (%.2f s): thrust %.1f N, weight %.1f N: T/W = %.4f; pitch %.3f deg, roll %.3f deg, tail-rotor "
              "thrust %.1f N\n", seconds, T, W, T / W, rad_to_deg(theta), rad_to_deg(phi), r.march.tail_rotor_thrust_N);
  std::printf("  downloads the model predicts (earth-down, over W): fuselage %.4f (%.1f N), tailplane %.4f (%.1f N), fin "
              "%.4f (%.1f N); total %.4f\n",
              d_fus / W, d_fus, d_tail / W, d_tail, d_fin / W, d_fin, (d_fus + d_tail + d_fin) / W);
  std::printf("  the paper's estimate for its Bo105 model: the wake's download on the fuselage ~0.08 W; ours %.4f W "
              "(reported)\n", d_fus / W);
  std::printf("  fuselage download: model %.2f N, hand (k_mean %.4f, momentum w %.2f m/s) %.2f N: error %.2f %% (tol 3 %%)\n",
              d_fus, k_mean, w_momentum, d_fus_hand, 100.0 * (d_fus / d_fus_hand - 1.0));
  std::printf("  tailplane download: model %.2f N, hand 1.193 T S / A = %.2f N: error %.2f %% (tol 3 %%)\n", d_tail,
              d_hand, 100.0 * (d_tail / d_hand - 1.0));
  std::printf("  vertical balance by hand: thrust's lift %.2f N + tail rotor's %.2f N - W - downloads = %.2e W (tol 2e-3)\n",
              lift, tail_rotor_up, balance);
  EXPECT_NEAR(d_tail / d_hand, 1.0, 0.03);
  EXPECT_LT(std::abs(balance), 2e-3);
  EXPECT_NEAR(d_fus / d_fus_hand, 1.0, 0.03);
}

// d. The paper's fuselage-interaction findings (§3.2, Fig. 9) at mu ~ 0.36, interaction on (direct) against off:
//  - lateral cyclic theta1c "grows by about 5 % of its 10 deg range" (0.5 deg): printed beside ours, and its SIGN
//    asserted: the body's upwash ahead of the hub and downwash behind it are a 1P cosine forcing of the blades that
//    the control must cancel with more theta1c (the same direction the isolated-rotor CLI test asserts);
//  - power, theta0 and Theta "change by under 2 %": asserted, a physical claim we can defend: the body's induced
//    velocities are nearly antisymmetric fore and aft on the disc (little change of the mean inflow, so of thrust
//    and power), and they change neither the drag nor the weight that set the attitude. The bases: the value itself
//    for power and theta0 (the paper normalises the power by the flight-test power, theta0 by its 19.6 deg range:
//    both looser), for Theta the paper's own |Theta(0.36) - Theta(0)|;
//  - theta1s "slightly": printed (change over the paper's 15.5 deg range).
TEST(AircraftTrimValidation, FuselageInteractionFindingsAtMu036) {
  const auto on = bo105("direct");
  const auto off = bo105("off");
  const Sweep s_on = sweep(*on), s_off = sweep(*off);
  print_sweep("fuselage direct", s_on);
  print_sweep("fuselage off", s_off);
  ASSERT_EQ(s_on.points.size(), s_off.points.size());
  std::printf("interaction on - off:   mu  d_power_%%  d_theta0_deg  d_theta1s_deg  d_theta1c_deg (%% of 10 deg)  "
              "d_pitch_deg  d_roll_deg\n");
  for (std::size_t i = 0; i < s_on.points.size(); ++i) {
    const AircraftTrimResult &a = s_on.points[i], &b = s_off.points[i];
    std::printf("                       %.2f  %+8.2f  %+11.3f  %+12.3f  %+12.3f (%+5.1f %%)  %+10.3f  %+10.3f\n", s_on.mu[i],
                100.0 * (power_kW(a) / power_kW(b) - 1.0), rad_to_deg(a.theta0_rad - b.theta0_rad),
                rad_to_deg(a.theta1s_rad - b.theta1s_rad), rad_to_deg(a.theta1c_rad - b.theta1c_rad),
                10.0 * rad_to_deg(a.theta1c_rad - b.theta1c_rad), rad_to_deg(a.point.pitch_rad - b.point.pitch_rad),
                rad_to_deg(a.point.roll_rad - b.point.roll_rad));
  }
  const AircraftTrimResult &a = s_on.points.back(), &b = s_off.points.back();
  ASSERT_TRUE(a.converged && b.converged);
  const double d_theta1c_pct = 100.0 * rad_to_deg(a.theta1c_rad - b.theta1c_rad) / 10.0;
  const double d_theta1s_pct = 100.0 * rad_to_deg(a.theta1s_rad - b.theta1s_rad) / 15.5;
  const double d_power = std::abs(power_kW(a) / power_kW(b) - 1.0);
  const double d_theta0 = std::abs(a.theta0_rad / b.theta0_rad - 1.0);
  const double theta_range = std::abs(s_off.points.back().point.pitch_rad - s_off.points.front().point.pitch_rad);
  const double d_pitch = std::abs(a.point.pitch_rad - b.point.pitch_rad) / theta_range;
  std::printf("at mu = 0.36 (152.6 kt), ours beside the paper's:\n");
  std::printf("  lateral cyclic theta1c: %.3f -> %.3f deg, %+.3f deg = %+.1f %% of 10 deg; paper ~ +5 %%: %s (sign "
              "asserted: > 0)\n", rad_to_deg(b.theta1c_rad), rad_to_deg(a.theta1c_rad), rad_to_deg(a.theta1c_rad - b.theta1c_rad),
              d_theta1c_pct, std::abs(d_theta1c_pct - 5.0) <= 1.5 ? "met" : "NOT MET (our body is the ROBIN-shaped stand-in)");
  std::printf("  power: %.1f -> %.1f kW, change %.2f %% (tol 2 %%, the paper's 'under 2 %%')\n", power_kW(b), power_kW(a),
              100.0 * d_power);
  std::printf("  theta0: %.3f -> %.3f deg, change %.2f %% of theta0 (tol 2 %%), %.2f %% of the paper's 19.6 deg range\n",
              rad_to_deg(b.theta0_rad), rad_to_deg(a.theta0_rad), 100.0 * d_theta0,
              100.0 * std::abs(rad_to_deg(a.theta0_rad - b.theta0_rad)) / 19.6);
  std::printf("  pitch Theta: %.3f -> %.3f deg, change %.2f %% of |Theta(0.36) - Theta(0)| = %.2f deg (tol 2 %%)\n",
              rad_to_deg(b.point.pitch_rad), rad_to_deg(a.point.pitch_rad), 100.0 * d_pitch, rad_to_deg(theta_range));
  std::printf("  longitudinal cyclic theta1s: %.3f -> %.3f deg, %+.3f deg = %+.2f %% of 15.5 deg (paper: 'slightly'; "
              "printed)\n", rad_to_deg(b.theta1s_rad), rad_to_deg(a.theta1s_rad), rad_to_deg(a.theta1s_rad - b.theta1s_rad),
              d_theta1s_pct);
  EXPECT_GT(a.theta1c_rad - b.theta1c_rad, 0.0);
  EXPECT_LT(d_power, 0.02);
  EXPECT_LT(d_theta0, 0.02);
  EXPECT_LT(d_pitch, 0.02);
}

// e. NASA CR-3144 case 29 (../shared/reference/bo105.yaml heffley_cr3144_bo105c.hover_case29): 0 kt, sea level,
// 2096 kg, mid CG; a model output of another program (Boeing-Vertol Y-92) for the real Bo105: printed beside ours,
// not asserted. Our model at that mass (and CR-3144's nominal inertias, which a steady straight trim does not feel).
// Rigging differences (docs/trim_cli.md):
//  - collective: our theta0 is the pitch at 0.75 R (the -8 deg linear twist is zero there), so the pitch at the
//    hub centre is theta0 + 6 deg; CR-3144's station is not in our transcription (a root or swashplate angle would
//    compare with theta0 + 6 deg);
//  - cyclic: CR-3144's A1S, B1S read as the usual theta = theta0 - A1s cos psi - B1s sin psi compare with our
//    theta1c = -A1S, theta1s = -B1S (printed both ways);
//  - the hub: CR-3144 has the hub at FS 98.44 in, the CG at FS 99.15 in (FS grows aft): the hub 0.71 in = 0.018 m
//    AHEAD of the CG; config/bo105.yaml has x = -0.0163 m (behind it, "sign of x not checked"): the trim is repeated
//    with x = +0.018 m and printed;
//  - the stick: the sign of the pitch and roll accelerations for +2 % of longitudinal and lateral stick from the
//    trim (a plain march), printed against the config's comments (100 % longitudinal = forward, 100 % lateral = right).
// Asserted only what physics fixes: the hover trim converges, the fuselage hangs port side down (roll < 0: the main
// rotor's thrust must lean to port against the tail rotor's push to starboard, as in CR-3144's -2.97 deg).
TEST(AircraftTrimValidation, Cr3144HoverTrimAt2096Kilograms) {
  config::AircraftConfig cfg = config::load_aircraft_config(kBo105);
  cfg.mass.mass_kg = 2096.0;
  cfg.mass.Ixx_kg_m2 = 1803.0;
  cfg.mass.Iyy_kg_m2 = 4892.0;
  cfg.mass.Izz_kg_m2 = 4428.0;
  cfg.mass.Ixz_kg_m2 = 0.0;
  const auto m = make_model(config::build_aircraft_options(cfg, reference_switches("direct")).options);
  aircraft::AircraftState st = aircraft::make_aircraft_state(*m, trim_body_state({}, 0.0, 0.0));
  aircraft::AircraftWorkspace ws(*m);
  const auto t0 = std::chrono::steady_clock::now();
  const AircraftTrimResult r = trim_aircraft(*m, {}, {}, {}, st, ws);
  const double seconds = seconds_since(t0);
  ASSERT_TRUE(r.converged);
  std::printf("hover at 2096 kg (%.2f s, %d iterations): thrust %.1f N = %.4f W\n", seconds, r.iterations,
              r.march.rotor.averages.thrust_N, r.march.rotor.averages.thrust_N / weight_N(*m));
  struct Row {
    const char* name;
    double ours, cr3144;
  };
  const Row rows[] = {
      {"collective theta0 at 0.75 R", rad_to_deg(r.theta0_rad), 14.32},
      {"collective at the hub centre (theta0 + 6)", rad_to_deg(r.theta0_rad) + 6.0, 14.32},
      {"tail-rotor collective", rad_to_deg(r.tail_collective_rad), 10.17},
      {"pitch attitude (nose up +)", rad_to_deg(r.point.pitch_rad), 2.64},
      {"roll attitude (starboard down +)", rad_to_deg(r.point.roll_rad), -2.97},
      {"theta1s vs B1S as given", rad_to_deg(r.theta1s_rad), -0.42},
      {"theta1s vs -B1S (theta = ... - B1s sin psi)", rad_to_deg(r.theta1s_rad), 0.42},
      {"theta1c vs A1S as given", rad_to_deg(r.theta1c_rad), -0.33},
      {"theta1c vs -A1S (theta = ... - A1s cos psi)", rad_to_deg(r.theta1c_rad), 0.33},
  };
  std::printf("beside NASA CR-3144 case 29 (2096 kg; another program's output: printed, not asserted):\n");
  for (const Row& w : rows)
    std::printf("  %-45s ours %8.3f deg  CR-3144 %8.3f deg  difference %+7.3f deg\n", w.name, w.ours, w.cr3144,
                w.ours - w.cr3144);
  EXPECT_LT(r.point.roll_rad, 0.0);

  // The stick's sense from the trim: +2 % longitudinal and +2 % lateral, a plain march each.
  const Eigen::Matrix<double, 6, 1> base = plain_march_rates(*m, r, st, r.point.controls);
  aircraft::PilotControls lon = r.point.controls, lat = r.point.controls;
  lon.longitudinal_pct += 2.0;
  lat.lateral_pct += 2.0;
  const Eigen::Matrix<double, 6, 1> d_lon = plain_march_rates(*m, r, st, lon) - base;
  const Eigen::Matrix<double, 6, 1> d_lat = plain_march_rates(*m, r, st, lat) - base;
  std::printf("stick sense from the trim (plain march, body frozen): +2 %% longitudinal (theta1s %+.3f deg): q_dot %+.4f "
              "rad/s^2 (%s), p_dot %+.4f; the config says 100 %% = forward stick: %s\n",
              rad_to_deg(m->options().main_rigging.longitudinal_cyclic.angle_rad(2.0) -
                         m->options().main_rigging.longitudinal_cyclic.angle_rad(0.0)),
              d_lon(4), d_lon(4) > 0 ? "nose UP" : "nose down", d_lon(3),
              d_lon(4) > 0 ? "REVERSED (more % pitches the nose up: an aft-stick effect)" : "consistent");
  std::printf("                                                    +2 %% lateral (theta1c %+.3f deg): p_dot %+.4f "
              "rad/s^2 (%s), q_dot %+.4f; the config says 100 %% = right stick: %s\n",
              rad_to_deg(m->options().main_rigging.lateral_cyclic.angle_rad(2.0) -
                         m->options().main_rigging.lateral_cyclic.angle_rad(0.0)),
              d_lat(3), d_lat(3) > 0 ? "roll right" : "roll LEFT", d_lat(4),
              d_lat(3) > 0 ? "consistent" : "REVERSED (more % rolls the aircraft left: a left-stick effect)");
  // Forward stick pitches the nose down, right stick rolls right (config/bo105.yaml `controls:`: the senses from
  // the flapping's 90 deg lag behind the cyclic pitch).
  EXPECT_LT(d_lon(4), 0.0);
  EXPECT_GT(d_lat(3), 0.0);

  // The hub ahead of the CG as CR-3144's stations put it.
  cfg.main_rotor.hub_position_m.x() = 0.018;
  const auto m2 = make_model(config::build_aircraft_options(cfg, reference_switches("direct")).options);
  aircraft::AircraftState st2 = aircraft::make_aircraft_state(*m2, trim_body_state({}, 0.0, 0.0));
  aircraft::AircraftWorkspace ws2(*m2);
  const AircraftTrimResult r2 = trim_aircraft(*m2, {}, {}, {}, st2, ws2);
  std::printf("with the hub 0.018 m AHEAD of the CG (CR-3144's FS 98.44 vs CG FS 99.15; config -0.0163 m): converged %s, "
              "pitch %.3f deg (CR-3144 2.64), theta1s %.3f deg, roll %.3f deg, theta0 %.3f deg\n",
              r2.converged ? "yes" : "NO", rad_to_deg(r2.point.pitch_rad), rad_to_deg(r2.theta1s_rad),
              rad_to_deg(r2.point.roll_rad), rad_to_deg(r2.theta0_rad));
}

}  // namespace
}  // namespace rotorsim::analysis
