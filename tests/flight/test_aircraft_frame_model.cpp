// The aircraft as the executive's FrameModel (flight/aircraft_frame_model.hpp), unit level: the flat state value
// (layout against the AircraftState's own fields; save, step n, restore, step n again bit for bit; refusals that
// name the index), no allocation in step() and outputs(), a divergence thrown before anything non-finite is
// published, and the published hub loads against the rotor's own hub-frame loads.
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/clock.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/flight/aircraft_frame_model.hpp"

#include "alloc_counter.hpp"
#include "flight_test_support.hpp"
#include "input_error_of.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace rotorsim;
using flight::AircraftFrameModel;

namespace {

std::vector<double> flatten(const exec::VehicleOutputs& y) {
  std::vector<double> v;
  for (const auto* a : {&y.velocity_body_m_s, &y.rates_body_rad_s, &y.euler_rad, &y.position_earth_m,
                        &y.hub_force_body_N, &y.hub_moment_body_N_m})
    v.insert(v.end(), a->begin(), a->end());
  for (double d : {y.main_rotor_thrust_N, y.main_rotor_torque_N_m, y.main_rotor_power_W, y.tail_rotor_thrust_N,
                   y.tail_rotor_torque_N_m, y.inflow_mean, static_cast<double>(y.n_load_stations)})
    v.push_back(d);
  for (const auto* a : {&y.flap_mbc_rad, &y.lag_mbc_rad}) v.insert(v.end(), a->begin(), a->end());
  for (const auto* a : {&y.station_r_m, &y.flap_bending_N_m, &y.lag_bending_N_m, &y.torsion_N_m})
    v.insert(v.end(), a->begin(), a->end());
  return v;
}

bool bit_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A lateral doublet of +-10 % about the trim over n frames (half each way).
exec::ControlInputs doublet(const exec::ControlInputs& trim, int k, int n) {
  exec::ControlInputs u = trim;
  u.lateral_pct += k < n / 2 ? 10.0 : -10.0;
  return u;
}

// Steps n frames from the model's current state, collecting every frame's outputs; returns the final state.
std::vector<double> fly(AircraftFrameModel& m, int n, std::vector<std::vector<double>>& outputs) {
  exec::VehicleOutputs y;
  const exec::ControlInputs trim = m.initial_controls();
  for (int k = 0; k < n; ++k) {
    m.step(doublet(trim, k, n), k * 0.002, 0.002);
    m.outputs(y);
    outputs.push_back(flatten(y));
  }
  return m.state_snapshot();
}

class AircraftFrameModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { aircraft_ = new flight::ConfiguredAircraft(flight::test::reference_aircraft()); }
  static void TearDownTestSuite() {
    delete aircraft_;
    aircraft_ = nullptr;
  }
  AircraftFrameModel& model() { return *aircraft_->model; }
  static flight::ConfiguredAircraft* aircraft_;
};
flight::ConfiguredAircraft* AircraftFrameModelTest::aircraft_ = nullptr;

}  // namespace

// The layout of the flat state, read against the AircraftState's own fields (the header's table).
TEST_F(AircraftFrameModelTest, StateLayoutIsTheDocumentedOne) {
  AircraftFrameModel& m = model();
  m.reset();
  std::vector<std::vector<double>> ys;
  fly(m, 40, ys);  // away from the trim: every block has its own non-zero values
  const aircraft::AircraftState& s = m.state();
  const rotor::RotorModel& r = *m.model().rotor;
  const std::size_t nm = static_cast<std::size_t>(r.modal.n_modes()), nb = 4, ne = 20;
  const std::size_t n_cos = static_cast<std::size_t>(s.rotor.peters_he.alpha.size());
  const std::size_t n_sin = static_cast<std::size_t>(s.rotor.peters_he.beta.size());
  ASSERT_EQ(nm, 18u);
  ASSERT_EQ(n_cos + n_sin, 33u);  // the 33-state preset
  // The header's table: 1 + 12 + 12 + 1 + 2 nm nb + nm nb + 1 + 17 nb ne + n_cos + n_sin + 10 + 2 (ne nb + 1) + 1 +
  // 20 + 7.
  const std::size_t expected =
      1 + 12 + 12 + 1 + 2 * nm * nb + nm * nb + 1 + 17 * nb * ne + n_cos + n_sin + 10 + 2 * (ne * nb + 1) + 1 + 20 + 7;
  std::printf("state size %zu (18 modes x 4 blades, 80 elements x 17 L-B fields, 33 inflow states), expected %zu\n",
              m.state_size(), expected);
  ASSERT_EQ(m.state_size(), expected);
  const std::vector<double> x = m.state_snapshot();
  const auto at = [&](std::size_t i, double v, const std::string& label) {
    EXPECT_EQ(x[i], v) << i;
    EXPECT_EQ(m.state_label(i), label) << i;
  };
  at(0, s.time_s, "time_s");
  at(2, s.body.uvw_m_s(1), "body.uvw_m_s[1]");
  at(9, s.body.euler_rad(2), "body.euler_rad[2]");
  at(12, s.body.position_ned_m(2), "body.position_ned_m[2]");
  at(17, s.last_rates.pqr_dot_rad_s2(1), "last_rates.pqr_dot_rad_s2[1]");
  at(25, s.rotor.psi_rad, "rotor.psi_rad");
  const std::size_t q0 = 26;
  at(q0 + 1 * nm + 7, s.rotor.modal.q(7, 1), "rotor.modal.q[lag 2, blade 2]");  // modes: 6 flap, 6 lag, 6 torsion
  at(q0 + nm * nb + 3 * nm + 12, s.rotor.modal.q_dot(12, 3), "rotor.modal.q_dot[torsion 1, blade 4]");
  const std::size_t Q0 = q0 + 2 * nm * nb;
  at(Q0 + 2 * nm + 5, s.rotor.Q_previous(5, 2), "rotor.Q_previous[flap 6, blade 3]");
  at(Q0 + nm * nb, s.rotor.has_Q_previous ? 1.0 : 0.0, "rotor.has_Q_previous");
  const std::size_t lb0 = Q0 + nm * nb + 1;
  const std::size_t e = 2 * ne + 13;  // blade 3, element 14
  at(lb0 + 17 * e + 3, s.rotor.lb.state(e).x1, "rotor.lb[blade 3, element 14].x1");
  at(lb0 + 17 * e + 16, s.rotor.lb.state(e).tau_v, "rotor.lb[blade 3, element 14].tau_v");
  const std::size_t ph0 = lb0 + 17 * nb * ne;
  at(ph0 + 4, s.rotor.peters_he.alpha(4), "rotor.peters_he.alpha[4]");
  at(ph0 + n_cos + 2, s.rotor.peters_he.beta(2), "rotor.peters_he.beta[2]");
  at(ph0 + n_cos + n_sin, s.rotor.peters_he.lambda_m, "rotor.peters_he.lambda_m");
  at(ph0 + n_cos + n_sin + 4, s.rotor.peters_he.distortion.kappa_s, "rotor.peters_he.distortion.kappa_s");
  at(ph0 + n_cos + n_sin + 6, s.rotor.peters_he.factored ? 1.0 : 0.0, "rotor.peters_he.factored");
  const std::size_t lp0 = ph0 + n_cos + n_sin + 10;
  at(lp0 + 2 * ne + 13, s.rotor.lambda_previous(13, 2), "rotor.lambda_previous[blade 3, element 14]");
  at(lp0 + ne * nb, s.rotor.has_lambda_previous ? 1.0 : 0.0, "rotor.has_lambda_previous");
  const std::size_t lift0 = lp0 + ne * nb + 1;  // the wake forcing's last lift (on in the config; save/restore below)
  ASSERT_TRUE(s.rotor.has_lift_previous);
  at(lift0 + 2 * ne + 13, s.rotor.lift_previous_N_m(13, 2), "rotor.lift_previous_N_m[blade 3, element 14]");
  at(lift0 + ne * nb, s.rotor.has_lift_previous ? 1.0 : 0.0, "rotor.has_lift_previous");
  const std::size_t tail = lift0 + ne * nb + 1;
  at(tail, s.tail_rotor.lambda0, "tail_rotor.lambda0");
  at(tail + 1, m.published().thrust_N, "published.thrust_N");
  at(tail + 20, m.published().hub_moment_body_N_m[2], "published.hub_moment_body_N_m[2]");
  at(tail + 21, s.uvw_dot_before_m_s2(0), "rates_before.uvw_dot_m_s2[0]");
  at(tail + 26, s.pqr_dot_before_rad_s2(2), "rates_before.pqr_dot_rad_s2[2]");
  at(tail + 27, s.has_rates_before ? 1.0 : 0.0, "has_rates_before");
  EXPECT_EQ(m.state_label(m.state_size()), "");
}

TEST_F(AircraftFrameModelTest, SaveStepRestoreStepIsBitIdentical) {
  AircraftFrameModel& m = model();
  m.reset();
  std::vector<std::vector<double>> warm;
  fly(m, 60, warm);  // start from a manoeuvring state, not the trim
  std::vector<double> saved(m.state_size());
  m.save_state(saved);
  exec::VehicleOutputs y0;
  m.outputs(y0);

  std::vector<std::vector<double>> first, second;
  const std::vector<double> end1 = fly(m, 150, first);
  // The state moved: the comparison below is not trivially true.
  ASSERT_FALSE(bit_equal(end1, saved));
  m.restore_state(saved);
  exec::VehicleOutputs y1;
  m.outputs(y1);
  EXPECT_TRUE(bit_equal(flatten(y0), flatten(y1))) << "outputs right after restore differ from those at save";
  const std::vector<double> end2 = fly(m, 150, second);
  int differing_frames = 0;
  for (std::size_t k = 0; k < first.size(); ++k) differing_frames += bit_equal(first[k], second[k]) ? 0 : 1;
  std::printf("save, 150 frames of a +-10 %% lateral doublet, restore, the same 150 frames: %d frames with differing "
              "outputs (expected 0), final states (%zu values) %s\n",
              differing_frames, end1.size(), bit_equal(end1, end2) ? "bit-identical" : "DIFFER");
  EXPECT_EQ(differing_frames, 0);
  EXPECT_TRUE(bit_equal(end1, end2));

  // reset() is the trim: the same run from reset twice is bit-identical too.
  m.reset();
  std::vector<std::vector<double>> a, b;
  const std::vector<double> ra = fly(m, 30, a);
  m.reset();
  const std::vector<double> rb = fly(m, 30, b);
  EXPECT_TRUE(bit_equal(ra, rb));
}

// With RotorOptions::inflow_forcing_extrapolated (off in the config), the lift of the last frame that the wake's
// forcing extrapolates from is part of the state value: at its documented place, and carried through save and
// restore (without it the first frame after a restore would extrapolate from zero lift and differ).
TEST_F(AircraftFrameModelTest, TheWakeForcingsLastLiftIsCarriedBySaveAndRestore) {
  aircraft::AircraftOptions o = model().model().options();
  o.main_rotor.inflow_forcing_extrapolated = true;
  model().reset();
  const exec::ControlInputs u = model().initial_controls();
  AircraftFrameModel m(std::make_unique<const aircraft::AircraftModel>(o), model().state(),
                       aircraft::PilotControls{u.collective_pct, u.longitudinal_pct, u.lateral_pct, u.pedal_pct}, {2.0});
  std::vector<std::vector<double>> warm, first, second;
  fly(m, 60, warm);
  const aircraft::AircraftState& s = m.state();
  ASSERT_TRUE(s.rotor.has_lift_previous);
  const std::size_t ne = 20, nb = 4;
  const std::size_t lift0 = m.state_size() - (ne * nb + 1) - 1 - 20 - 7;  // before the tail rotor, published, rates_before
  const std::vector<double> saved = m.state_snapshot();
  EXPECT_EQ(m.state_label(lift0 + 2 * ne + 13), "rotor.lift_previous_N_m[blade 3, element 14]");
  EXPECT_EQ(saved[lift0 + 2 * ne + 13], s.rotor.lift_previous_N_m(13, 2));
  EXPECT_GT(std::abs(saved[lift0 + 2 * ne + 13]), 10.0);  // a lift per span, N/m
  EXPECT_EQ(saved[lift0 + ne * nb], 1.0);
  const std::vector<double> end1 = fly(m, 150, first);
  m.restore_state(saved);
  const std::vector<double> end2 = fly(m, 150, second);
  int differing_frames = 0;
  for (std::size_t k = 0; k < first.size(); ++k) differing_frames += bit_equal(first[k], second[k]) ? 0 : 1;
  std::printf("inflow forcing extrapolated: lift_previous[blade 3, element 14] %.3f N/m at index %zu; save, 150 "
              "frames, restore, 150 frames: %d frames with differing outputs (expected 0)\n",
              saved[lift0 + 2 * ne + 13], lift0 + 2 * ne + 13, differing_frames);
  EXPECT_EQ(differing_frames, 0);
  EXPECT_TRUE(bit_equal(end1, end2));
}

TEST_F(AircraftFrameModelTest, RestoreRefusesAWrongSizeOrANonFiniteValueNamingTheIndex) {
  AircraftFrameModel& m = model();
  m.reset();
  const std::vector<double> good = m.state_snapshot();
  std::vector<double> shorter(good.begin(), good.end() - 1);
  std::string msg = test::input_error_message([&] { m.restore_state(shorter); });
  EXPECT_NE(msg.find("expected " + std::to_string(good.size()) + " values, got " + std::to_string(good.size() - 1)),
            std::string::npos)
      << msg;

  // A NaN in an L-B state: refused with the index and its label; the state is unchanged.
  const std::size_t nm = 18, nb = 4;
  const std::size_t i_lb = 26 + 3 * nm * nb + 1 + 17 * 45 + 3;  // element 45 (zero-based) = blade 3, element 6; field 3 = x1
  std::vector<double> bad = good;
  bad[i_lb] = std::numeric_limits<double>::quiet_NaN();
  msg = test::input_error_message([&] { m.restore_state(bad); });
  EXPECT_NE(msg.find("at index " + std::to_string(i_lb) + " (rotor.lb[blade 3, element 6].x1)"), std::string::npos) << msg;
  EXPECT_TRUE(bit_equal(m.state_snapshot(), good));
  bad[i_lb] = good[i_lb];
  bad[4] = std::numeric_limits<double>::infinity();
  msg = test::input_error_message([&] { m.restore_state(bad); });
  EXPECT_NE(msg.find("at index 4 (body.pqr_rad_s[0])"), std::string::npos) << msg;

  // Flags must be 0 or 1, counters whole numbers >= 0.
  bad = good;
  const std::size_t i_flag = 26 + 3 * nm * nb;
  bad[i_flag] = 0.5;
  msg = test::input_error_message([&] { m.restore_state(bad); });
  EXPECT_NE(msg.find("index " + std::to_string(i_flag) + " (rotor.has_Q_previous)"), std::string::npos) << msg;
  bad = good;
  const std::size_t i_count = 26 + 3 * nm * nb + 1 + 17 * 80 + 33 + 7;
  bad[i_count] = -1.0;
  msg = test::input_error_message([&] { m.restore_state(bad); });
  EXPECT_NE(msg.find("(rotor.peters_he.mass_flow_floor_count)"), std::string::npos) << msg;
  EXPECT_TRUE(bit_equal(m.state_snapshot(), good));
}

TEST_F(AircraftFrameModelTest, StepAndOutputsAllocateNothing) {
  AircraftFrameModel& m = model();
  m.reset();
  exec::VehicleOutputs y;
  std::vector<double> x(m.state_size());
  const exec::ControlInputs trim = m.initial_controls();
  m.step(trim, 0.0, 0.002);  // the first step of a run may size nothing either, but is excluded as the executive's start-up
  test::AllocationCounter c;
  for (int k = 1; k < 500; ++k) {
    m.step(doublet(trim, k, 500), k * 0.002, 0.002);
    m.outputs(y);
  }
  m.save_state(x);
  m.restore_state(x);
  std::printf("499 frames of step() + outputs(), save_state, restore_state: %zu allocations (expected 0)\n", c.count());
  EXPECT_EQ(c.count(), 0u);
}

TEST_F(AircraftFrameModelTest, ANonFiniteStateThrowsDivergenceBeforeAnythingIsPublished) {
  AircraftFrameModel& m = model();
  m.reset();
  exec::VehicleOutputs y_before;
  m.outputs(y_before);
  // A finite but absurd torsion rate (1e200 rad/s): the element kinematics overflow, the loads are not finite.
  std::vector<double> x = m.state_snapshot();
  const std::size_t i = 26 + 18 * 4 + 12;  // q_dot[torsion 1, blade 1]
  ASSERT_EQ(m.state_label(i), "rotor.modal.q_dot[torsion 1, blade 1]");
  x[i] = 1e200;
  m.restore_state(x);
  bool diverged = false;
  try {
    m.step(m.initial_controls(), 0.0, 0.002);
  } catch (const DivergenceError& e) {
    diverged = true;
    std::printf("divergence: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos);
  }
  EXPECT_TRUE(diverged);  // the executive then ends the run without calling outputs() (test_run_aircraft.cpp)
  m.reset();
}

// The published main-rotor force and moment about the hub (M_cg - r_hub x F in body axes) against the rotor's own
// loads on the hub in its shaft frame O, turned into body axes with the hub's rotation (a second route).
TEST_F(AircraftFrameModelTest, PublishedHubLoadsMatchTheRotorsHubFrameLoads) {
  AircraftFrameModel& m = model();
  m.reset();
  const aircraft::AircraftModel& am = m.model();
  aircraft::AircraftState s = m.state();
  aircraft::AircraftWorkspace ws(am);
  const exec::ControlInputs u = m.initial_controls();
  double worst_F = 0.0, worst_M = 0.0, scale_F = 0.0, scale_M = 0.0;
  for (int k = 0; k < 71; ++k) {  // one revolution
    const aircraft::AircraftOutputs out = aircraft::aircraft_step(
        am, {u.collective_pct, u.longitudinal_pct, u.lateral_pct + (k < 35 ? 10.0 : 0.0), u.pedal_pct},
        Eigen::Vector3d::Zero(), 0.002, s, ws);
    const flight::PublishedLoads p = flight::published_loads(am, out);
    const Eigen::Matrix3d& R = am.rotor->hub.R_O_from_body;  // Bo105: anticlockwise, det +1 (no mirror)
    ASSERT_GT(am.rotor->hub.axial_sign, 0.0);
    // The rotor's force on the hub is the force on the body; O -> body is R^T (a proper rotation here).
    const Eigen::Vector3d F_body = R.transpose() * out.rotor.force_on_hub_O_N;
    const Eigen::Vector3d M_body = R.transpose() * out.rotor.moment_on_hub_O_N_m;
    for (int j = 0; j < 3; ++j) {
      worst_F = std::max(worst_F, std::abs(p.hub_force_body_N[j] - F_body(j)));
      worst_M = std::max(worst_M, std::abs(p.hub_moment_body_N_m[j] - M_body(j)));
    }
    scale_F = std::max(scale_F, F_body.norm());
    scale_M = std::max(scale_M, M_body.norm());
  }
  // Round-off of forming M_cg = M_hub + r x F and taking it back (|r| F ~ 1.5 m x 2.2e4 N): 1e-9 relative to |r| F.
  const double tol_F = 1e-9 * scale_F, tol_M = 1e-9 * 1.5 * scale_F;
  std::printf("hub loads, one revolution with a lateral step: |F - R^T F_O| max %.3g N (tol %.3g, |F| %.0f N), "
              "|M_hub - R^T M_O| max %.3g N m (tol %.3g, |M| up to %.0f N m)\n",
              worst_F, tol_F, scale_F, worst_M, tol_M, scale_M);
  EXPECT_LT(worst_F, tol_F);
  EXPECT_LT(worst_M, tol_M);
}

// The whole executive flying the aircraft (fake clock, every queue filled: state and blade-load publication,
// trajectory and input recording, input changes): no allocation after start-up, reset() included.
TEST_F(AircraftFrameModelTest, TheExecutiveFlyingTheAircraftAllocatesNothing) {
  AircraftFrameModel& m = model();
  exec::InputLatch latch;
  latch.set_initial(m.initial_controls());
  exec::FakeClock clock;
  exec::ExecutiveSettings s;
  s.pacing.mode = exec::PacingMode::Realtime;  // deadlines, sleeps and statistics on the fake clock
  s.publish = true;
  s.record_inputs = true;
  s.record_trajectory = true;
  s.queue_capacity = 8192;
  exec::Executive e(m, clock, latch, s);
  for (int i = 0; i < 10; ++i) {
    exec::ControlCommand c;
    c.values = m.initial_controls();
    c.values.lateral_pct += i % 2 ? 5.0 : -5.0;
    c.apply_frame = 50 * i;
    latch.offer(c);
  }
  test::AllocationCounter c;
  const exec::RunResult r = e.run(600);
  std::printf("executive flying the aircraft, 600 frames with publication, recording and 10 input changes: %zu "
              "allocations (expected 0), end %d\n", c.count(), static_cast<int>(r.end));
  EXPECT_EQ(c.count(), 0u);
  EXPECT_EQ(r.frames, 600);
  EXPECT_EQ(r.end, exec::RunEnd::Completed);
}
