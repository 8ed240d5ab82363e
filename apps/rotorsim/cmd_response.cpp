// `rotorsim response` (issue 16 item 2, docs/response_cli.md): the nonlinear control response of the paper's section
// 3.5 (Figs 16-17). A scenario file names the trim speed, the duration, piecewise-linear control schedules (% of travel
// from trim), the model switches and the variants (default Fig. 17's three: with fuselage, without fuselage, without
// wake distortion). Each variant is built, trimmed and flown by the session `rotorsim fly` runs (fly_session.hpp);
// DIR/<scenario>_<variant>.csv holds fly's columns; --plot draws p and q of every variant in one figure.
#include "command_registry.hpp"
#include "data_paths.hpp"
#include "fly_session.hpp"
#include "python_tools.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/config_node.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using config::ConfigNode;
using config::Range;
using math::rad_to_deg;

struct Variant {
  std::string name;
  config::AircraftSwitches switches;
};

struct Scenario {
  std::string path, name;  // name: the file's stem, the outputs' prefix
  std::string config_path;
  double speed_kt = 0, duration_s = 0;
  Schedule schedule;
  std::vector<Variant> variants;
};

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

Scenario read_scenario(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(fmt::format("rotorsim response: --scenario: expected a readable YAML file, got '{}'", path));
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

struct ResponseOptions {
  std::string scenario, out = ".";
  bool plot = false;
};

void run_response(const ResponseOptions& o) {
  const Scenario sc = read_scenario(o.scenario);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (!std::filesystem::is_directory(o.out))
    throw InputError(fmt::format("rotorsim response: --out: expected a directory (made when missing), got '{}'", o.out));
  const config::AircraftConfig cfg = config::load_aircraft_config(sc.config_path);
  fmt::print(stderr, "rotorsim response: scenario {} ({} s from the {:g} kt trim, {} schedule points), {} variants\n", sc.path,
             sc.duration_s, sc.speed_kt, sc.schedule.count(), sc.variants.size());

  std::vector<std::string> plot_args;
  std::string first_divergence;
  for (std::size_t i = 0; i < sc.variants.size(); ++i) {
    const Variant& v = sc.variants[i];
    const std::string csv = (std::filesystem::path(o.out) / (sc.name + "_" + v.name + ".csv")).string();
    fmt::print(stderr, "rotorsim response: variant {} of {}: {} ({})\n", i + 1, sc.variants.size(), v.name, describe(v.switches));
    FlightSpec spec;
    spec.command = "response";
    spec.config_path = sc.config_path;
    spec.out = csv;
    spec.run_line = fmt::format("--scenario {} variant {} ({}), config {}, {:g} kt, {:g} s", sc.path, v.name, describe(v.switches),
                                sc.config_path, sc.speed_kt, sc.duration_s);
    spec.schedule_source = sc.path;
    spec.speed_kt = sc.speed_kt;
    spec.duration_s = sc.duration_s;
    spec.schedule = &sc.schedule;
    const FlightResult r = trim_and_fly(spec, cfg, v.switches);
    if (r.diverged) {
      if (first_divergence.empty()) first_divergence = r.message;
      fmt::print(stderr, "{}\n", r.message);
      if (r.rows > 1) plot_args.push_back(v.name + "=" + csv);
      continue;
    }
    plot_args.push_back(v.name + "=" + csv);
    const aircraft::PilotControls& k = r.trim.point.controls;
    const aircraft::RigidBodyState& b = r.end;
    fmt::print("rotorsim response: {}: trim collective {:.3f} %, longitudinal {:.3f} %, lateral {:.3f} %, pedal {:.3f} %; at "
               "{:g} s p, q, r {:.3f}, {:.3f}, {:.3f} deg/s; {} rows to {}; time ratio {:.3f} (trim {:.2f} s)\n", v.name,
               k.collective_pct, k.longitudinal_pct, k.lateral_pct, k.pedal_pct, r.simulated_s, rad_to_deg(b.pqr_rad_s.x()),
               rad_to_deg(b.pqr_rad_s.y()), rad_to_deg(b.pqr_rad_s.z()), r.rows, csv, r.compute_s / r.simulated_s, r.trim_s);
    fmt::print("rotorsim response: {}: largest rate before the input {:.4f} deg/s; after it roll peak |p| {:.3f} deg/s at t = "
               "{:.2f} s, q there {:.3f} deg/s (off-axis q/p {:.3f})\n", v.name, rad_to_deg(r.max_rate_before_input_rad_s),
               rad_to_deg(r.peak_abs_p_rad_s), r.peak_p_time_s, rad_to_deg(r.q_at_peak_p_rad_s),
               r.peak_abs_p_rad_s > 0 ? r.q_at_peak_p_rad_s / r.peak_abs_p_rad_s : 0.0);
  }
  if (o.plot && !plot_args.empty()) {
    const std::string png = (std::filesystem::path(o.out) / (sc.name + "_pq.png")).string();
    std::vector<std::string> args = {"--title", sc.name, "-o", png};
    args.insert(args.end(), plot_args.begin(), plot_args.end());
    if (run_python_tool("plot_response.py", args) != 0) {
      if (first_divergence.empty()) {
        set_exit_code(kExitFailure);
        return;
      }
    } else {
      fmt::print(stderr, "rotorsim response: wrote {}\n", png);
    }
  }
  if (!first_divergence.empty()) throw DivergenceError(first_divergence);
  set_exit_code(kExitOk);
}

const CommandRegistration kResponse{"response", 49, [](CLI::App& app) {
  auto o = std::make_shared<ResponseOptions>();
  auto* c = app.add_subcommand("response", "Nonlinear control response (paper Figs 16-17): trim, then fly a scenario's control "
                                           "schedule for each model variant; one CSV per variant (docs/response_cli.md)");
  c->add_option("--scenario", o->scenario, "Scenario YAML: config, speed_kt (kt), duration_s (s), controls (per control a list "
                                           "of [time_s, pct_from_trim] points, % of travel), switches, variants "
                                           "(e.g. config/scenarios/fig16_lateral_doublet_response.yaml)")->required();
  c->add_option("--out", o->out, "Output directory for <scenario>_<variant>.csv (made when missing; default .)");
  c->add_flag("--plot", o->plot, "Also write <scenario>_pq.png: p and q in deg/s of every variant (tools/plot_response.py: "
                                 "numpy, matplotlib)");
  c->callback([o] { run_response(*o); });
}};

}  // namespace
}  // namespace rotorsim::cli
