// The `executive:` section of the aircraft file: frame period, publication rates, LCM URL and
// channels, subscription queue capacity, overrun policy, input timeout and which model `rotorsim run` flies.
#pragma once

#include "rotorsim/config/config_node.hpp"

#include <cstdint>
#include <string>

namespace rotorsim::config {

struct ExecutiveChannelsConfig {
  std::string state, controls, applied_controls, blade_loads, stats;
};

enum class OverrunPolicy { CatchUp, Skip, Abort };

struct OverrunConfig {
  OverrunPolicy policy = OverrunPolicy::CatchUp;
  double max_catch_up_debt_s = 0.0;  // catch_up/abort: lateness beyond this is forgiven (schedule re-anchored)
  int abort_consecutive = 0;         // abort: this many consecutive overruns end the run
  double abort_overrun_s = 0.0;      // abort: one overrun longer than this ends the run
};

// Demonstration models (src/exec/demo_models.cpp): the executive's own tests fly them (closed-form answers).
struct RigidBodyDemoConfig {      // mass and inertia come from the aircraft's `mass:` section
  double thrust_N_per_pct;        // thrust along -z body per % collective
  double roll_moment_N_m_per_pct; // per % lateral stick away from 50 %
  double pitch_moment_N_m_per_pct;// per % longitudinal stick away from 50 % (forward = nose down)
  double yaw_moment_N_m_per_pct;  // per % pedal away from 50 %
};
struct SpringMassDemoConfig {
  double natural_frequency_Hz;
  double damping_ratio;
  double acceleration_m_s2_per_pct;  // per % collective away from 50 %
};

// bo105: the aircraft of the file, trimmed and flown (src/flight; `rotorsim run` supplies its factory).
enum class RunModel { Bo105, DemoRigidBody, DemoSpringMass };
inline const char* run_model_name(RunModel m) {
  return m == RunModel::Bo105 ? "bo105" : m == RunModel::DemoSpringMass ? "demo_spring_mass" : "demo_rigid_body";
}

struct ExecutiveConfig {
  double frame_period_s = 0.002;
  std::int64_t frame_period_ns = 2'000'000;
  // Task periods as integer numbers of frames (rates are checked to divide the frame rate).
  int state_every_frames = 5;
  int blade_loads_every_frames = 50;
  int stats_every_frames = 250;
  int trajectory_every_frames = 5;
  std::string lcm_url;
  ExecutiveChannelsConfig channels;
  int lcm_queue_capacity = 0;
  double input_timeout_s = 0.0;
  OverrunConfig overrun;
  RunModel model = RunModel::Bo105;
  RigidBodyDemoConfig rigid_body{};
  SpringMassDemoConfig spring_mass{};
};

ExecutiveConfig parse_executive(const ConfigNode& node);

}  // namespace rotorsim::config
