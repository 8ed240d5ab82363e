// FrameModel's state value (frame_model.hpp): save, step, restore, step again gives bit-identical states
// and outputs, also in a second instance of the model (what trim and derivatives need to perturb and put
// back the aircraft without the executive); bad values are refused at restore with the index named.
#include "exec_test_support.hpp"
#include "input_error_of.hpp"

#include "rotorsim/exec/demo_models.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace rotorsim::exec;

// Controls that move every state: a lateral-longitudinal-pedal-collective wobble.
ControlInputs controls_at(int k) {
  const double t = 0.002 * k;
  return {55.0 + 5.0 * std::sin(3.0 * t), 50.0 + 8.0 * std::sin(2.0 * t), 50.0 + 10.0 * std::cos(1.3 * t),
          50.0 + 4.0 * std::sin(0.7 * t)};
}

// Steps frames [k0, k1) and returns the bits of every output field of every frame.
std::vector<std::uint64_t> fly(FrameModel& m, int k0, int k1) {
  std::vector<std::uint64_t> bits;
  for (int k = k0; k < k1; ++k) {
    m.step(controls_at(k), 0.002 * k, 0.002);
    VehicleOutputs y;
    m.outputs(y);
    for (const auto* v : {&y.velocity_body_m_s, &y.rates_body_rad_s, &y.euler_rad, &y.position_earth_m})
      for (double c : *v) bits.push_back(std::bit_cast<std::uint64_t>(c));
    bits.push_back(std::bit_cast<std::uint64_t>(y.main_rotor_thrust_N));
    for (double v : y.hub_moment_body_N_m) bits.push_back(std::bit_cast<std::uint64_t>(v));
  }
  for (double v : m.state_snapshot()) bits.push_back(std::bit_cast<std::uint64_t>(v));
  return bits;
}

std::vector<std::uint64_t> output_bits(const FrameModel& m) {
  VehicleOutputs y;
  m.outputs(y);
  std::vector<std::uint64_t> bits;
  for (const auto* v : {&y.velocity_body_m_s, &y.rates_body_rad_s, &y.euler_rad, &y.position_earth_m,
                        &y.hub_force_body_N, &y.hub_moment_body_N_m})
    for (double c : *v) bits.push_back(std::bit_cast<std::uint64_t>(c));
  bits.push_back(std::bit_cast<std::uint64_t>(y.main_rotor_thrust_N));
  return bits;
}

void check_round_trip(FrameModel& a, FrameModel& b) {
  fly(a, 0, 500);
  const std::vector<double> saved = a.state_snapshot();
  const std::vector<std::uint64_t> outputs_at_save = output_bits(a);
  const std::vector<std::uint64_t> first = fly(a, 500, 1000);
  a.restore_state(saved);
  const std::vector<std::uint64_t> again = fly(a, 500, 1000);
  b.reset();
  b.restore_state(saved);  // a second instance, from the value alone
  EXPECT_EQ(output_bits(b), outputs_at_save) << "outputs right after a restore (before any step) must match";
  const std::vector<std::uint64_t> other = fly(b, 500, 1000);
  std::size_t bad_again = 0, bad_other = 0;
  for (std::size_t i = 0; i < first.size(); ++i) bad_again += first[i] != again[i], bad_other += first[i] != other[i];
  std::printf("%s: state of %zu values saved at frame 500; 500 frames replayed from it: %zu of %zu output/state "
              "values differ in the same instance, %zu in a second instance (tolerance: none, bitwise)\n",
              std::string(a.name()).c_str(), saved.size(), bad_again, first.size(), bad_other);
  EXPECT_EQ(bad_again, 0u);
  EXPECT_EQ(bad_other, 0u);
  a.restore_state(saved);
  fly(a, 500, 501);
  EXPECT_NE(a.state_snapshot(), saved) << "one frame must move the state, or the comparison shows nothing";
}

TEST(ModelState, RigidBodySaveStepRestoreStepIsBitIdentical) {
  RigidBodyDemo a(rotorsim::exec::test::rigid_body_model(), RigidBodyDemoState::Zero());
  RigidBodyDemo b(rotorsim::exec::test::rigid_body_model(), RigidBodyDemoState::Zero());
  EXPECT_EQ(a.state_size(), 16u);
  check_round_trip(a, b);
}

TEST(ModelState, SpringMassSaveStepRestoreStepIsBitIdentical) {
  SpringMassDemo a(rotorsim::exec::test::spring_mass_model(), SpringMassDemoState::Zero());
  SpringMassDemo b(rotorsim::exec::test::spring_mass_model(), SpringMassDemoState::Zero());
  EXPECT_EQ(a.state_size(), 2u);
  check_round_trip(a, b);
}

TEST(ModelState, RestoreRefusesAWrongSizeOrANonFiniteValueAndKeepsTheState) {
  RigidBodyDemo a(rotorsim::exec::test::rigid_body_model(), RigidBodyDemoState::Zero());
  fly(a, 0, 50);
  const std::vector<double> before = a.state_snapshot();
  std::vector<double> shorter(15, 0.0);
  std::vector<double> nan_at_9 = before;
  nan_at_9[9] = std::numeric_limits<double>::quiet_NaN();
  const std::string m1 = rotorsim::test::input_error_message([&] { a.restore_state(shorter); });
  const std::string m2 = rotorsim::test::input_error_message([&] { a.restore_state(nan_at_9); });
  std::printf("wrong size: %s\nnon-finite: %s\n", m1.c_str(), m2.c_str());
  EXPECT_NE(m1.find("expected 16 values, got 15"), std::string::npos);
  EXPECT_NE(m2.find("at index 9"), std::string::npos);
  EXPECT_EQ(a.state_snapshot(), before);
  std::vector<double> too_small(3);
  EXPECT_THROW(a.save_state(too_small), std::invalid_argument);
}

}  // namespace
