// The aircraft's frame step (aircraft/aircraft_model.hpp): its stages against the pieces called on their own (the
// rotor step with the same body motion, the rigid body's RK4 with the summed loads), the sum of the component
// loads, no allocation, bit-identical reruns and state restores, and the refusal of bad controls.
#include "alloc_counter.hpp"
#include "bo105_aircraft.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace rotorsim::aircraft {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The Bo105 of config/bo105.yaml with the 6-state inflow to keep the test short (tests/support/bo105_aircraft.hpp).
AircraftOptions bo105() { return test::bo105_aircraft_options(); }

RigidBodyState cruise() {
  RigidBodyState s;
  s.uvw_m_s = {40.0, 1.0, 2.0};
  s.pqr_rad_s = {0.02, -0.03, 0.01};
  s.euler_rad = {2.0 * kDeg, -3.0 * kDeg, 0.5};
  return s;
}

// One frame against its pieces: the main rotor's loads equal a rotor_step called with the same inputs (body motion
// at t_n with the previous frame's rates, the wind in body axes, the control angles of the rigging), the total is
// the sum of the five components, and the body state is the rigid body's RK4 with that total. Same arithmetic:
// bit-identical (memcmp).
TEST(AircraftStep, AFrameIsItsStagesInOrder) {
  const AircraftModel m(bo105());
  AircraftState st = make_aircraft_state(m, cruise());
  AircraftWorkspace ws(m);
  const PilotControls c{55.0, 40.0, 52.0, 45.0};
  const Eigen::Vector3d wind(3.0, -2.0, 0.5);
  for (int n = 0; n < 20; ++n) aircraft_step(m, c, wind, m.dt_s(), st, ws);
  const AircraftState before = st;
  const AircraftOutputs out = aircraft_step(m, c, wind, m.dt_s(), st, ws);

  rotor::RotorState rs = before.rotor;
  rotor::RotorWorkspace rw(*m.rotor);
  rotor::RotorInputs ri;
  // Stage 2's body accelerations: extrapolated from the last two frames (the 20 frames above give both).
  ASSERT_TRUE(before.has_rates_before);
  ri.body = {before.body.uvw_m_s, 2.0 * before.last_rates.uvw_dot_m_s2 - before.uvw_dot_before_m_s2, before.body.pqr_rad_s,
             2.0 * before.last_rates.pqr_dot_rad_s2 - before.pqr_dot_before_rad_s2};
  ri.theta0_rad = 0.55 * 22.0 * kDeg;
  ri.theta1s_rad = 11.0 * kDeg - 0.40 * 22.0 * kDeg;  // 40 % of 11..-11 deg
  ri.theta1c_rad = 7.0 * kDeg - 0.52 * 14.0 * kDeg;   // 52 % of 7..-7 deg
  ri.wind_body_m_s = body_from_earth(before.body.euler_rad) * wind;
  const rotor::RotorOutputs ro = rotor::rotor_step(*m.rotor, ri, m.dt_s(), rs, rw);
  EXPECT_NEAR(out.theta0_rad, ri.theta0_rad, 1e-15);
  EXPECT_NEAR(out.theta1s_rad, ri.theta1s_rad, 1e-15);
  EXPECT_NEAR(out.theta1c_rad, ri.theta1c_rad, 1e-15);
  // The main rotor's loads: the rotor step's (less the blades' rigid share when asked: aircraft/rotor_rigid_inertia.hpp).
  BodyForces rigid;
  if (m.options().subtract_blade_rigid_share)
    rigid = rigid_rotor_dalembert_load(m.rotor_rigid, ri.body.uvw_body_m_s, ri.body.uvw_dot_body_m_s2,
                                       ri.body.pqr_body_rad_s, ri.body.pqr_dot_body_rad_s2);
  EXPECT_NEAR((out.main_rotor.force_N - (ro.body.force_N - rigid.force_N)).norm(), 0.0, 1e-9 * ro.body.force_N.norm());
  EXPECT_NEAR((out.main_rotor.moment_N_m - (ro.body.moment_about_cg_N_m - rigid.moment_N_m)).norm(), 0.0,
              1e-9 * (1.0 + ro.body.moment_about_cg_N_m.norm()));

  const Eigen::Vector3d F = out.main_rotor.force_N + out.tail_rotor.force_N + out.horizontal_stabiliser.force_N +
                            out.vertical_fin.force_N + out.fuselage.force_N;
  const Eigen::Vector3d M = out.main_rotor.moment_N_m + out.tail_rotor.moment_N_m + out.horizontal_stabiliser.moment_N_m +
                            out.vertical_fin.moment_N_m + out.fuselage.moment_N_m;
  EXPECT_NEAR((out.total.force_N - F).norm(), 0.0, 1e-9);
  EXPECT_NEAR((out.total.moment_N_m - M).norm(), 0.0, 1e-9);
  RigidBodyState body = before.body;
  rigid_body_rk4_step(m.body, out.total, m.dt_s(), body);
  EXPECT_EQ(std::memcmp(body.uvw_m_s.data(), st.body.uvw_m_s.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(body.pqr_rad_s.data(), st.body.pqr_rad_s.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(body.euler_rad.data(), st.body.euler_rad.data(), 3 * sizeof(double)), 0);
  std::printf("aircraft frame at 40 m/s: main rotor F (%.0f %.0f %.0f) N, tail rotor T %.0f N, tailplane Z %.1f N, fin Y %.1f "
              "N, fuselage X %.1f N; total F (%.0f %.0f %.0f) N\n", out.main_rotor.force_N.x(), out.main_rotor.force_N.y(),
              out.main_rotor.force_N.z(), out.tail.thrust_N, out.horizontal_stabiliser.force_N.z(),
              out.vertical_fin.force_N.y(), out.fuselage.force_N.x(), out.total.force_N.x(), out.total.force_N.y(),
              out.total.force_N.z());
  EXPECT_GT(out.tail.thrust_N, 0.0);
  EXPECT_LT(out.fuselage.force_N.x(), 0.0);  // drag
}

bool same_state(const AircraftState& a, const AircraftState& b) {
  return std::memcmp(a.body.uvw_m_s.data(), b.body.uvw_m_s.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.body.pqr_rad_s.data(), b.body.pqr_rad_s.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.body.euler_rad.data(), b.body.euler_rad.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.body.position_ned_m.data(), b.body.position_ned_m.data(), 3 * sizeof(double)) == 0 &&
         a.rotor.modal.q == b.rotor.modal.q && a.tail_rotor.lambda0 == b.tail_rotor.lambda0;
}

TEST(AircraftStep, NoAllocationBitIdenticalRerunsAndStateRestore) {
  const AircraftModel m(bo105());
  AircraftState a = make_aircraft_state(m, cruise()), b = a;
  AircraftWorkspace wa(m), wb(m);
  const PilotControls c{55.0, 40.0, 52.0, 45.0};
  for (int n = 0; n < 20; ++n) {
    aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), a, wa);
    aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), b, wb);
  }
  std::size_t allocations = 0;
  {
    test::AllocationCounter counter;
    for (int n = 0; n < 50; ++n) aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), a, wa);
    allocations = counter.count();
  }
  for (int n = 0; n < 50; ++n) aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), b, wb);
  const AircraftState saved = a;
  for (int n = 0; n < 30; ++n) aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), a, wa);
  const AircraftState first = a;
  a = saved;
  for (int n = 0; n < 30; ++n) aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), a, wa);
  std::printf("aircraft_step: %zu allocations in 50 frames; two runs identical %d; restored state replays %d\n", allocations,
              same_state(saved, b), same_state(first, a));
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(same_state(saved, b));
  EXPECT_TRUE(same_state(first, a));
}

TEST(AircraftStep, BadControlsAndStepAreRefused) {
  const AircraftModel m(bo105());
  AircraftState st = make_aircraft_state(m, cruise());
  AircraftWorkspace ws(m);
  EXPECT_THROW(aircraft_step(m, {50.0, 50.0, 50.0, 120.0}, Eigen::Vector3d::Zero(), m.dt_s(), st, ws), InputError);
  EXPECT_THROW(aircraft_step(m, {std::nan(""), 50.0, 50.0, 50.0}, Eigen::Vector3d::Zero(), m.dt_s(), st, ws), InputError);
  EXPECT_THROW(aircraft_step(m, {50.0, 50.0, 50.0, 50.0}, Eigen::Vector3d::Zero(), 0.001, st, ws), InputError);
  AircraftOptions o = bo105();
  o.pedal = {0.1, 0.1};
  EXPECT_THROW(AircraftModel{o}, InputError);
}

}  // namespace
}  // namespace rotorsim::aircraft
