// The main-rotor wake on the fuselage (aircraft/fuselage_wake.hpp): the vortex cylinder's axial factor against the
// Biot-Savart sum of its rings, the column's cover against the hand rule, the set-up's refusals, and the hover
// download of the aircraft against the large-angle Z table evaluated by hand.
#include "alloc_counter.hpp"
#include "bo105_aircraft.hpp"
#include "input_error_of.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/aircraft/fuselage_wake.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::aircraft {
namespace {

constexpr double kDeg = M_PI / 180.0;

panel::RotorDiscGrid disc(double tilt_rad) {
  panel::RotorDiscGrid g;
  g.radial_stations_m = {4.91};
  g.rotor_radius_m = 4.91;
  g.hub_position_m = {-0.0163, 0.0, -1.48};
  g.shaft_tilt_forward_rad = tilt_rad;
  return g;
}

// On the axis of a semi-infinite vortex cylinder (rings of strength gamma ds from the disc, s >= 0, down), a ring
// at s induces gamma ds R^2 / (2 (R^2 + (s - z)^2)^(3/2)) at depth z. Summed by Simpson's rule on s = R x / (1 - x),
// x in [0, 1), and divided by the value at the disc: an independent evaluation of k(z) = 1 + z / sqrt(z^2 + R^2).
double ring_sum(double z, double R) {
  const int n = 200000;  // even
  const double h = 1.0 / n;
  const auto f = [&](double x) {
    if (x >= 1.0) return 0.0;
    const double s = R * x / (1.0 - x), ds_dx = R / ((1.0 - x) * (1.0 - x)), d = s - z;
    return R * R / (2.0 * std::pow(R * R + d * d, 1.5)) * ds_dx;
  };
  double sum = f(0.0) + f(1.0);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return sum * h / 3.0;
}

TEST(FuselageWake, AxialFactorIsTheVortexCylindersRingSum) {
  const double R = 4.91, at_disc = ring_sum(0.0, R);
  EXPECT_NEAR(at_disc, 0.5, 1e-9);  // half the far-wake value gamma
  double worst = 0.0;
  for (const double z : {0.3, 1.28, 4.91, 15.0}) {
    const double k_sum = ring_sum(z, R) / at_disc, k = vortex_cylinder_axial_factor(z, R);
    std::printf("depth %.2f m: k = %.9f, ring sum %.9f\n", z, k, k_sum);
    worst = std::max(worst, std::abs(k - k_sum));
  }
  std::printf("vortex cylinder k(z) against the ring sum: largest difference %.2e (tol 1e-7)\n", worst);
  EXPECT_LT(worst, 1e-7);
  EXPECT_EQ(vortex_cylinder_axial_factor(-0.5, R), 1.0);  // above the disc
  EXPECT_NEAR(vortex_cylinder_axial_factor(1e6, R), 2.0, 1e-10);  // far wake
}

// Set-up: the weights normalised, each point's factor at its depth along the tilted shaft (hub axes by hand:
// the shaft tilted forward by gamma has its downward unit vector (-sin gamma, 0, cos gamma) in body axes).
TEST(FuselageWake, SetUpNormalisesTheWeightsAndTakesEachPointsDepthAlongTheShaft) {
  const double tilt = 3.0 * kDeg;
  FuselageWakeOptions o;
  o.enabled = true;
  o.points = {{{1.0, 0.0, -0.2}, 3.0}, {{-3.0, 0.5, 0.1}, 1.0}};
  const FuselageWakeModel m = make_fuselage_wake(o, disc(tilt));
  ASSERT_EQ(m.weight.size(), 2u);
  EXPECT_NEAR(m.weight[0], 0.75, 1e-15);
  EXPECT_NEAR(m.weight[1], 0.25, 1e-15);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d d = o.points[i].position_body_m - Eigen::Vector3d(-0.0163, 0.0, -1.48);
    const double depth = -std::sin(tilt) * d.x() + std::cos(tilt) * d.z();
    EXPECT_NEAR(m.wake_factor[i], 1.0 + depth / std::sqrt(depth * depth + 4.91 * 4.91), 1e-14) << i;
  }
}

// The column's cover (shaft tilt 0): a point at depth d, a ahead of the hub and b to starboard is inside iff
// (a + d tan chi)^2 + b^2 <= R^2. At chi = 70 deg a point 3 m aft at 1.5 m depth is inside (1.12 m from the axis),
// the one 3 m ahead outside (7.12 m); both are more than a shear-layer half width from the edge.
TEST(FuselageWake, TheSkewedColumnCoversTheAftPointAndNotTheForwardOne) {
  FuselageWakeOptions o;
  o.enabled = true;
  const Eigen::Vector3d hub(-0.0163, 0.0, -1.48);
  o.points = {{hub + Eigen::Vector3d(-3.0, 0.0, 1.5), 1.0}, {hub + Eigen::Vector3d(3.0, 0.0, 1.5), 3.0}};
  const panel::RotorDiscGrid g = disc(0.0);
  const FuselageWakeModel m = make_fuselage_wake(o, g);
  const double w = 10.0, k = vortex_cylinder_axial_factor(1.5, 4.91);
  const double chi = 70.0 * kDeg;
  EXPECT_NEAR(-3.0 + 1.5 * std::tan(chi), 1.12, 0.01);  // the hand rule's distance from the axis
  const FuselageWakeAir skewed = fuselage_wake_air(m, {&g, w, chi});
  EXPECT_NEAR(skewed.covered_fraction, 0.25, 1e-12);
  EXPECT_NEAR((skewed.velocity_body_m_s - Eigen::Vector3d(0.0, 0.0, 0.25 * k * w)).norm(), 0.0, 1e-12);
  const FuselageWakeAir hover = fuselage_wake_air(m, {&g, w, 0.0});  // both inside (3 m < R)
  EXPECT_NEAR(hover.covered_fraction, 1.0, 1e-12);
  EXPECT_NEAR(hover.velocity_body_m_s.z(), k * w, 1e-12);
  const FuselageWakeAir edge_on = fuselage_wake_air(m, {&g, w, 89.9 * kDeg});  // the column leaves both
  EXPECT_EQ(edge_on.covered_fraction, 0.0);
  EXPECT_EQ(edge_on.velocity_body_m_s.norm(), 0.0);
  FuselageWakeOptions off = o;
  off.enabled = false;
  EXPECT_EQ(fuselage_wake_air(make_fuselage_wake(off, g), {&g, w, 0.0}).velocity_body_m_s.norm(), 0.0);
}

TEST(FuselageWake, BadOptionsAreRefusedByName) {
  const panel::RotorDiscGrid g = disc(0.0);
  FuselageWakeOptions o;
  o.enabled = true;
  EXPECT_NE(test::input_error_message([&] { make_fuselage_wake(o, g); }).find("at least one point"), std::string::npos);
  o.points = {{{0.0, 0.0, 0.0}, 0.0}};
  EXPECT_NE(test::input_error_message([&] { make_fuselage_wake(o, g); }).find("weight"), std::string::npos);
  o.points = {{{NAN, 0.0, 0.0}, 1.0}};
  EXPECT_NE(test::input_error_message([&] { make_fuselage_wake(o, g); }).find("position_m"), std::string::npos);
  o.points = {{{0.0, 0.0, 0.0}, 1.0}};
  o.edge_half_width_m = 0.0;
  EXPECT_NE(test::input_error_message([&] { make_fuselage_wake(o, g); }).find("edge_half_width_m"), std::string::npos);
}

// The aircraft in hover (the test Bo105, its rotor marched 0.4 s from rest at a fixed collective): the fuselage's
// loads see the wake's downwash k_mean lambda_m Omega R along the shaft, the flow from above at alpha_f = -(90 - 3)
// deg, inside the large-angle regime, so its Z force is the table's by hand: q k_z C_z(alpha_f), q = rho (k w)^2 / 2,
// C_z = 1.3 flat from -60 to -120 deg (Padfield Table 4B.4 shape), k_z the model's continuity scale. A download
// (positive Z, body axes down). Without the wake the fuselage at rest in still air has no load.
TEST(FuselageWake, HoverDownloadIsTheLargeAngleTableInTheWashByHand) {
  AircraftOptions o = test::bo105_aircraft_options();
  o.fuselage_wake.enabled = true;
  o.fuselage_wake.points = {{{1.36, 0.0, -0.23}, 1.15}, {{-0.78, 0.0, -0.26}, 1.15}, {{-2.92, 0.0, -0.18}, 0.75}};
  const AircraftModel m(o);
  AircraftState st = make_aircraft_state(m, RigidBodyState{});
  AircraftWorkspace ws(m);
  const PilotControls c{40.0, 50.0, 50.0, 50.0};
  const Eigen::Vector3d still = Eigen::Vector3d::Zero();
  for (int n = 0; n < 200; ++n) aircraft_loads_frame(m, c, still, m.dt_s(), st, ws);
  const double lambda_m = st.rotor.peters_he.lambda_m;
  ASSERT_GT(lambda_m, 0.02);
  test::AllocationCounter alloc;
  const AircraftOutputs out = aircraft_loads_frame(m, c, still, m.dt_s(), st, ws);
  EXPECT_EQ(alloc.count(), 0u);

  const rotor::RotorOptions& ro = m.rotor->options();
  const double w = lambda_m * ro.omega_rad_s * ro.radius_m;
  double k_mean = 0.0;
  for (std::size_t i = 0; i < m.fuselage_wake.weight.size(); ++i)
    k_mean += m.fuselage_wake.weight[i] * m.fuselage_wake.wake_factor[i];
  EXPECT_NEAR(out.fuselage_wake.covered_fraction, 1.0, 1e-12);
  const double q = 0.5 * ro.density_kg_m3 * (k_mean * w) * (k_mean * w);
  const double Z_hand = q * m.fuselage.kz[0] * 1.3;
  const double weight_N = 2200.0 * 9.80665;
  std::printf("hover: lambda_m %.4f, w %.2f m/s, k_mean %.4f, q %.1f Pa; fuselage Z %.1f N against %.1f N by hand "
              "(%.2f %% of the weight; the paper's estimate for the Bo105: about 8 %%)\n",
              lambda_m, w, k_mean, q, out.fuselage.force_N.z(), Z_hand, 100.0 * out.fuselage.force_N.z() / weight_N);
  EXPECT_GT(out.fuselage.force_N.z(), 0.0);
  EXPECT_NEAR(out.fuselage.force_N.z(), Z_hand, 1e-9 * Z_hand);
  EXPECT_NEAR(out.fuselage_wake.velocity_body_m_s.norm(), k_mean * w, 1e-12 * w);

  // The same frame without the wake: the fuselage at rest in still air carries nothing.
  AircraftOptions off = o;
  off.fuselage_wake.enabled = false;
  const AircraftModel m_off(off);
  AircraftState st_off = make_aircraft_state(m_off, RigidBodyState{});
  AircraftWorkspace ws_off(m_off);
  const AircraftOutputs out_off = aircraft_loads_frame(m_off, c, still, m_off.dt_s(), st_off, ws_off);
  EXPECT_EQ(out_off.fuselage.force_N.norm(), 0.0);
}

}  // namespace
}  // namespace rotorsim::aircraft
