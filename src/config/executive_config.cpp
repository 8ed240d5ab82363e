// Parser of the `executive:` section (see executive_config.hpp); rates must divide the frame rate.
#include "rotorsim/config/executive_config.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/lcm_url.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rotorsim::config {
namespace {

// A task rate as an integer number of frames; anything else would make its times drift off the frame grid.
int frames_per_period(const ConfigNode& n, std::string_view key, double frame_period_s) {
  const double rate_Hz = n.number(key, Range::positive());
  const double frames = 1.0 / (rate_Hz * frame_period_s);
  const double rounded = std::round(frames);
  if (rounded < 1.0 || std::abs(frames - rounded) > 1e-9 * rounded)
    n.fail_at(key, fmt::format("a rate that divides the frame rate {:g} Hz exactly (frame rate / integer)",
                               1.0 / frame_period_s),
              fmt::format("{:g} Hz", rate_Hz));
  return static_cast<int>(rounded);
}

std::string channel(const ConfigNode& n, std::string_view key) {
  const std::string c = n.string(key);
  if (c.empty() || c.find_first_of(" \t\r\n") != std::string::npos)
    n.fail_at(key, "a non-empty LCM channel name without spaces", fmt::format("'{}'", c));
  return c;
}

}  // namespace

ExecutiveConfig parse_executive(const ConfigNode& n) {
  n.expect_keys({"frame_period_s", "state_rate_Hz", "blade_loads_rate_Hz", "stats_rate_Hz", "trajectory_rate_Hz",
                 "lcm_url", "channels", "lcm_queue_capacity", "input_timeout_s", "overrun", "model",
                 "demo_rigid_body", "demo_spring_mass"});
  ExecutiveConfig e;
  e.frame_period_s = n.number("frame_period_s", Range::closed(1e-4, 0.1));
  // Simulated time is an integer count of nanosecond frames: the period must be a whole number of ns.
  const double ns = e.frame_period_s * 1e9;
  if (std::abs(ns - std::round(ns)) > 1e-6)
    n.fail_at("frame_period_s", "a period that is a whole number of nanoseconds", fmt::format("{:.12g} s", e.frame_period_s));
  e.frame_period_ns = static_cast<std::int64_t>(std::llround(ns));
  e.state_every_frames = frames_per_period(n, "state_rate_Hz", e.frame_period_s);
  e.blade_loads_every_frames = frames_per_period(n, "blade_loads_rate_Hz", e.frame_period_s);
  e.stats_every_frames = frames_per_period(n, "stats_rate_Hz", e.frame_period_s);
  e.trajectory_every_frames = frames_per_period(n, "trajectory_rate_Hz", e.frame_period_s);
  e.lcm_url = n.string("lcm_url");
  if (const std::string problem = lcm_url_problem(e.lcm_url); !problem.empty() && e.lcm_url != "none")
    n.fail_at("lcm_url", "a valid LCM URL or none: " + problem);
  const ConfigNode c = n.child("channels");
  c.expect_keys({"state", "controls", "applied_controls", "blade_loads", "stats"});
  e.channels = {channel(c, "state"), channel(c, "controls"), channel(c, "applied_controls"),
                channel(c, "blade_loads"), channel(c, "stats")};
  e.lcm_queue_capacity = n.integer("lcm_queue_capacity", 1, 1 << 20);
  e.input_timeout_s = n.number("input_timeout_s", Range::positive());
  const ConfigNode o = n.child("overrun");
  o.expect_keys({"policy", "max_catch_up_debt_s", "abort_consecutive", "abort_overrun_s"});
  const std::string p = o.choice("policy", {"catch_up", "skip", "abort"});
  e.overrun.policy = p == "skip" ? OverrunPolicy::Skip : p == "abort" ? OverrunPolicy::Abort : OverrunPolicy::CatchUp;
  e.overrun.max_catch_up_debt_s = o.number("max_catch_up_debt_s", Range::non_negative());
  e.overrun.abort_consecutive = o.integer("abort_consecutive", 1, 1'000'000);
  e.overrun.abort_overrun_s = o.number("abort_overrun_s", Range::positive());
  const std::string m = n.choice("model", {"bo105", "demo_rigid_body", "demo_spring_mass"});
  e.model = m == "bo105" ? RunModel::Bo105 : m == "demo_spring_mass" ? RunModel::DemoSpringMass : RunModel::DemoRigidBody;
  const ConfigNode r = n.child("demo_rigid_body");
  r.expect_keys({"thrust_per_pct_N", "roll_moment_per_pct_N_m", "pitch_moment_per_pct_N_m", "yaw_moment_per_pct_N_m"});
  e.rigid_body.thrust_N_per_pct = r.number("thrust_per_pct_N", Range::positive());
  e.rigid_body.roll_moment_N_m_per_pct = r.number("roll_moment_per_pct_N_m");
  e.rigid_body.pitch_moment_N_m_per_pct = r.number("pitch_moment_per_pct_N_m");
  e.rigid_body.yaw_moment_N_m_per_pct = r.number("yaw_moment_per_pct_N_m");
  const ConfigNode s = n.child("demo_spring_mass");
  s.expect_keys({"natural_frequency_Hz", "damping_ratio", "acceleration_per_pct_m_s2"});
  e.spring_mass.natural_frequency_Hz = s.number("natural_frequency_Hz", Range::positive());
  e.spring_mass.damping_ratio = s.number("damping_ratio", Range::closed(0.0, 0.999));
  e.spring_mass.acceleration_m_s2_per_pct = s.number("acceleration_per_pct_m_s2");
  return e;
}

}  // namespace rotorsim::config
