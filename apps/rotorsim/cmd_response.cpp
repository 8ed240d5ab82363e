// `rotorsim response` (issue 16 item 2, docs/response_cli.md): the nonlinear control response of the paper's section
// 3.5 (Figs 16-17). A scenario file names the trim speed, the duration, piecewise-linear control schedules (% of travel
// from trim), the model switches and the variants (default Fig. 17's three: with fuselage, without fuselage, without
// wake distortion). Each variant is built, trimmed and flown by the session `rotorsim fly` runs (fly_session.hpp);
// DIR/<scenario>_<variant>.csv holds fly's columns; --plot draws p and q of every variant in one figure.
#include "command_registry.hpp"
#include "data_paths.hpp"
#include "fly_session.hpp"
#include "python_tools.hpp"
#include "response_scenario.hpp"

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

using math::rad_to_deg;

struct ResponseOptions {
  std::string scenario, out = ".";
  bool plot = false;
};

void run_response(const ResponseOptions& o) {
  const Scenario sc = read_scenario(o.scenario, "response");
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
    const std::string csv = variant_csv(sc, v, o.out);
    fmt::print(stderr, "rotorsim response: variant {} of {}: {} ({})\n", i + 1, sc.variants.size(), v.name, describe(v.switches));
    const FlightSpec spec = variant_flight(sc, v, o.out);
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
