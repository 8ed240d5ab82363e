// Loader of scenario files (see scenario.hpp).
#include "rotorsim/exec/scenario.hpp"

#include "rotorsim/config/config_node.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rotorsim::exec {

Scenario load_scenario(const std::string& path, const ControlInputs& initial, std::int64_t frame_period_ns) {
  using config::Range;
  const config::ConfigNode root = config::ConfigNode::load_file(path);
  root.expect_keys({"scenario"});
  const config::ConfigNode s = root.child("scenario");
  s.expect_keys({"description", "duration_s", "controls", "events"});
  Scenario out;
  out.description = s.string("description");
  if (s.has("duration_s")) out.duration_s = s.number("duration_s", Range::positive());
  const std::string mode = s.choice("controls", {"absolute", "relative_to_initial"});
  const bool relative = mode == "relative_to_initial";
  const config::ConfigNode events = s.child("events");
  if (!events.is_sequence() || events.size() == 0) events.fail("a non-empty list of events");
  ControlInputs u = initial;
  double last_t = 0.0;
  const double period_s = static_cast<double>(frame_period_ns) * 1e-9;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const config::ConfigNode e = events.at(i);
    e.expect_keys({"time_s", "collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct"});
    const double t = e.number("time_s", Range::non_negative());
    if (t < last_t) e.fail_at("time_s", fmt::format("events in time order (>= {:g} s)", last_t), fmt::format("{:g} s", t));
    last_t = t;
    bool any = false;
    auto set = [&](const char* key, double& dst, double base) {
      if (!e.has(key)) return;
      any = true;
      const double v = e.number(key, relative ? Range::closed(-100.0, 100.0) : Range::closed(0.0, 100.0));
      dst = relative ? base + v : v;
      if (dst < 0.0 || dst > 100.0)
        e.fail_at(key, "a control that stays within 0..100 % of travel",
                  fmt::format("{:g} % ({:g} % relative to {:g} %)", dst, v, base));
    };
    set("collective_pct", u.collective_pct, initial.collective_pct);
    set("longitudinal_pct", u.longitudinal_pct, initial.longitudinal_pct);
    set("lateral_pct", u.lateral_pct, initial.lateral_pct);
    set("pedal_pct", u.pedal_pct, initial.pedal_pct);
    if (!any) e.fail("at least one of collective_pct, longitudinal_pct, lateral_pct, pedal_pct");
    ControlCommand c;
    c.sequence = static_cast<std::int64_t>(i);
    c.source_id = kSourceScenario;
    c.values = u;
    // Simulated time lives on the frame grid: an event takes effect at the nearest frame.
    c.apply_frame = std::llround(t / period_s);
    out.commands.push_back(c);
  }
  return out;
}

}  // namespace rotorsim::exec
