// See response_scenario.hpp. Moved here from cmd_response.cpp (issue 17 item 5) so `rotorsim batch` reads the same
// scenarios and flies each variant exactly as `rotorsim response` does.
#include "response_scenario.hpp"

#include "data_paths.hpp"

#include "rotorsim/config/config_node.hpp"
#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using config::ConfigNode;
using config::Range;

// The model switches of a `switches:` map (or a variant's), over `base`: the keys of AircraftSwitches, each checked
// here so a refusal names the file and line.
config::AircraftSwitches read_switches(const ConfigNode& n, config::AircraftSwitches s, const std::filesystem::path& dir) {
  if (!n.is_map()) n.fail("a map of model switches (fuselage, wake_distortion, states, elements, modes, mesh)");
  n.expect_keys({"fuselage", "wake_distortion", "states", "elements", "modes", "mesh"});
  if (n.has("fuselage")) s.fuselage = n.choice("fuselage", {"off", "direct", "neumann"});
  if (n.has("wake_distortion")) s.wake_distortion = n.boolean("wake_distortion");
  if (n.has("states")) {
    const std::string v = n.choice("states", {"15", "33", "47", "62", "96"});
    s.inflow_states = std::stoi(v);
  }
  if (n.has("elements")) s.n_elements = n.integer("elements", 4, 100);
  if (n.has("modes")) {
    const ConfigNode m = n.child("modes");
    if (!m.is_sequence() || m.size() != 3) m.fail("three mode counts [flap, lag, torsion], each 0 to 10");
    std::array<int, 3> c{};
    for (std::size_t i = 0; i < 3; ++i) {
      const double v = m.at(i).as_number(Range::closed(0, 10));
      if (v != static_cast<int>(v)) m.at(i).fail("a whole number of modes 0 to 10", fmt::format("{:g}", v));
      c[i] = static_cast<int>(v);
    }
    s.modes_per_dof = c;
  }
  if (n.has("mesh")) s.mesh_path = (dir / n.string("mesh")).string();
  return s;
}

// One control's points [[time_s, pct_from_trim], ...]: times in [0, 600] s, non-decreasing, at most two at one time
// (a step); offsets in [-100, 100] % of travel.
void read_points(const ConfigNode& list, std::vector<ScheduleRow>& rows) {
  if (!list.is_sequence() || list.size() == 0) list.fail("a list of [time_s, pct_from_trim] points");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode p = list.at(i);
    if (!p.is_sequence() || p.size() != 2) p.fail("a point [time_s, pct_from_trim]");
    const double t = p.at(0).as_number(Range::closed(0, kMaxFlyDuration_s));
    const double pct = p.at(1).as_number(Range::closed(-100, 100));
    if (!rows.empty() && t < rows.back().time_s)
      p.fail(fmt::format("points in time order (>= {:g} s, the point of line {})", rows.back().time_s, rows.back().line),
             fmt::format("{:g} s", t));
    if (rows.size() >= 2 && t == rows.back().time_s && t == rows[rows.size() - 2].time_s)
      p.fail("at most two points at one time (a step)", fmt::format("a third at {:g} s", t));
    rows.push_back({t, pct, p.line()});
  }
}

}  // namespace

Scenario read_scenario(const std::string& path, const std::string& command) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(fmt::format("rotorsim {}: --scenario: expected a readable YAML file, got '{}'", command, path));
  const ConfigNode root = ConfigNode::load_file(path);
  if (!root.is_map()) root.fail("a scenario map (config, speed_kt, duration_s, controls, switches, variants)");
  root.expect_keys({"description", "config", "speed_kt", "duration_s", "controls", "switches", "variants"});
  Scenario s;
  s.path = path;
  s.name = std::filesystem::path(path).stem().string();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (root.has("description")) (void)root.string("description");
  s.config_path = root.has("config") ? (dir / root.string("config")).string() : shipped_data("config/bo105.yaml").string();
  s.speed_kt = root.number("speed_kt", Range::closed(0, 200));
  s.duration_s = root.number("duration_s", Range::open_closed(0, kMaxFlyDuration_s));

  s.schedule.path = path;
  const ConfigNode controls = root.child("controls");
  if (!controls.is_map()) controls.fail("a map of control name (collective, longitudinal, lateral, pedal) to points");
  controls.expect_keys({"collective", "longitudinal", "lateral", "pedal"});
  for (int k = 0; k < kControls; ++k)
    if (controls.has(kControlNames[static_cast<std::size_t>(k)]))
      read_points(controls.child(kControlNames[static_cast<std::size_t>(k)]), s.schedule.rows[static_cast<std::size_t>(k)]);
  if (s.schedule.count() == 0) controls.fail("at least one control with points");

  config::AircraftSwitches base;
  if (const auto sw = root.optional_child("switches")) base = read_switches(*sw, base, dir);
  if (const auto vs = root.optional_child("variants")) {
    if (!vs->is_map() || vs->size() == 0) vs->fail("a map of variant name to its switches (e.g. without_fuselage: {fuselage: off})");
    for (const std::string& name : vs->keys()) {
      const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
      });
      if (!ok) vs->fail_at(name, "a variant name of letters, digits, '_' and '-' (it names a file)", "'" + name + "'");
      s.variants.push_back({name, read_switches(vs->child(name), base, dir)});
    }
  } else {
    // Fig. 17: with fuselage interaction (direct, the paper's eq. 8), without it, and without wake distortion.
    config::AircraftSwitches with = base, without = base, no_wake = base;
    with.fuselage = "direct";
    without.fuselage = "off";
    no_wake.fuselage = "direct";
    no_wake.wake_distortion = false;
    s.variants = {{"with_fuselage", with}, {"without_fuselage", without}, {"without_wake_distortion", no_wake}};
  }
  return s;
}

std::string describe(const config::AircraftSwitches& s) {
  std::string d = fmt::format("fuselage {}", s.fuselage.empty() ? "(config)" : s.fuselage);
  d += fmt::format(", wake distortion {}", s.wake_distortion ? (*s.wake_distortion ? "on" : "off") : "(config)");
  if (s.inflow_states) d += fmt::format(", {} states", s.inflow_states);
  if (s.n_elements) d += fmt::format(", {} elements", s.n_elements);
  if (s.modes_per_dof) d += fmt::format(", modes {},{},{}", (*s.modes_per_dof)[0], (*s.modes_per_dof)[1], (*s.modes_per_dof)[2]);
  if (!s.mesh_path.empty()) d += ", mesh " + s.mesh_path;
  return d;
}

std::string variant_csv(const Scenario& sc, const Variant& v, const std::string& out_dir) {
  return (std::filesystem::path(out_dir) / (sc.name + "_" + v.name + ".csv")).string();
}

FlightSpec variant_flight(const Scenario& sc, const Variant& v, const std::string& out_dir) {
  FlightSpec spec;
  spec.command = "response";
  spec.config_path = sc.config_path;
  spec.out = variant_csv(sc, v, out_dir);
  spec.run_line = fmt::format("--scenario {} variant {} ({}), config {}, {:g} kt, {:g} s", sc.path, v.name, describe(v.switches),
                              sc.config_path, sc.speed_kt, sc.duration_s);
  spec.schedule_source = sc.path;
  spec.speed_kt = sc.speed_kt;
  spec.duration_s = sc.duration_s;
  spec.schedule = &sc.schedule;
  return spec;
}

}  // namespace rotorsim::cli
