// `rotorsim modes`: natural frequencies of the rotating blade (flap, lag, torsion; paper §2.1) over a range
// of rotor speeds, as a CSV table and an optional fan plot (tools/plot_fan.py).
#include "command_registry.hpp"
#include "option_validators.hpp"
#include "python_tools.hpp"

#include "rotorsim/blade/blade_integrals.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/atmosphere.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

namespace rotorsim::cli {
namespace {

struct ModesOptions {
  std::string config, blade, omega_ratio = "0:1.2:0.05", out, plot;
  int modes = 6;
  int functions = 20;
};

// "START:STOP:STEP" or a single ratio; rotor speed as a fraction of the nominal speed.
std::vector<double> parse_ratios(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    throw InputError(fmt::format("--omega-ratio: expected START:STOP:STEP (0 <= START <= STOP <= 10, STEP > 0, at most "
                                 "1000 speeds) or one ratio in [0, 10], got '{}' ({})", text, why));
  };
  std::vector<double> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t colon = text.find(':', begin);
    const std::string piece = text.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin);
    double v = 0.0;
    if (!parse_double(piece, v)) bad("'" + piece + "' is not a finite number");
    parts.push_back(v);
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  if (parts.size() == 1) {
    if (parts[0] < 0.0 || parts[0] > 10.0) bad("one ratio in [0, 10]");
    return parts;
  }
  if (parts.size() != 3) bad("need 1 or 3 fields");
  const double start = parts[0], stop = parts[1], step = parts[2];
  if (start < 0.0 || stop < start || stop > 10.0 || !(step > 0.0)) bad("need 0 <= START <= STOP <= 10 and STEP > 0");
  const double count = std::floor((stop - start) / step + 1e-9) + 1.0;
  if (count > 1000.0) bad(fmt::format("{:.0f} speeds", count));
  std::vector<double> ratios;
  for (int i = 0; i < static_cast<int>(count); ++i) ratios.push_back(start + i * step);
  return ratios;
}

void write_csv(std::ostream& os, const std::vector<double>& ratios, const blade::ModalAnalysis& analysis, int modes) {
  const double nominal = analysis.blade().omega_rad_s;
  os << "omega_ratio,omega_rad_s,dof,mode,frequency_rad_s,frequency_per_rev\n";
  for (double ratio : ratios) {
    const blade::BladeModes m = analysis.solve(ratio * nominal, modes);
    for (blade::Dof d : {blade::Dof::Flap, blade::Dof::Lag, blade::Dof::Torsion})
      for (const blade::Mode& mode : m[d].modes())
        os << fmt::format("{:.6g},{:.9g},{},{},{:.9g},{:.9g}\n", ratio, ratio * nominal, blade::to_string(d),
                          mode.number, mode.frequency_rad_s, mode.frequency_per_rev);
  }
}

void print_summary(const blade::ModalAnalysis& analysis, int modes, const config::AircraftConfig* aircraft) {
  const blade::BladeDescription& b = analysis.blade();
  const blade::BladeIntegrals I = blade::blade_integrals(b);
  fmt::print("blade: R = {:g} m, root offset e.R = {:g} m, nominal Omega = {:g} rad/s; {} assumed functions per dof\n",
             b.radius_m, b.root_offset_m, b.omega_rad_s, analysis.n_functions());
  fmt::print("  blade mass {:.2f} kg, flapping inertia about the rotor centre I_beta {:.2f} kg m^2\n", I.mass_kg,
             I.flap_inertia_kg_m2);
  if (aircraft) {
    const auto& r = aircraft->main_rotor;
    const double rho = math::isa_atmosphere(aircraft->environment.altitude_m,
                                            aircraft->environment.isa_temperature_offset_K).density_kg_m3;
    fmt::print("  Lock number rho a c R^4 / I_beta = {:.3f} (rho {:.4f} kg/m^3, a {:g} /rad, c {:g} m)\n",
               blade::lock_number(rho, r.lift_slope_per_rad, r.chord_m, r.radius_m, I.flap_inertia_kg_m2), rho,
               r.lift_slope_per_rad, r.chord_m);
  }
  const blade::BladeModes m = analysis.solve(b.omega_rad_s, modes);
  fmt::print("  frequencies at the nominal speed, per rev (Hz):\n");
  for (blade::Dof d : {blade::Dof::Flap, blade::Dof::Lag, blade::Dof::Torsion}) {
    std::string line;
    for (const blade::Mode& mode : m[d].modes())
      line += fmt::format("  {:.3f} ({:.2f})", mode.frequency_per_rev, mode.frequency_rad_s / (2.0 * M_PI));
    fmt::print("    {:<8}{}\n", blade::to_string(d), line);
  }
  // Convergence: the highest requested mode with n and 2n assumed functions (or n/2 and n at the limit).
  const int n = analysis.n_functions();
  const int fine_n = 2 * n <= blade::kMaxAssumedFunctions ? 2 * n : n;
  const int coarse_n = fine_n == n ? std::max(modes, n / 2) : n;
  if (coarse_n < fine_n) {
    const blade::BladeModes coarse = blade::ModalAnalysis(b, coarse_n).solve(b.omega_rad_s, modes);
    const blade::BladeModes fine = blade::ModalAnalysis(b, fine_n).solve(b.omega_rad_s, modes);
    std::string line;
    for (blade::Dof d : {blade::Dof::Flap, blade::Dof::Lag, blade::Dof::Torsion}) {
      const double w1 = coarse[d].mode(modes - 1).frequency_rad_s, w2 = fine[d].mode(modes - 1).frequency_rad_s;
      line += fmt::format("  {} {:.1e}", blade::to_string(d), std::abs(w1 - w2) / w2);
    }
    fmt::print("  convergence: relative change of mode {} from {} to {} functions:{}\n", modes, coarse_n, fine_n, line);
  }
}

const CommandRegistration kModes{"modes", 40, [](CLI::App& app) {
  auto o = std::make_shared<ModesOptions>();
  auto* c = app.add_subcommand("modes", "Rotating-blade natural frequencies (flap, lag, torsion) and fan plot");
  c->add_option("--config", o->config, "Aircraft YAML file; its `blade:` section is analysed (e.g. config/bo105.yaml)");
  c->add_option("--blade", o->blade, "Stand-alone blade YAML file (config/blades/*.yaml); overrides the aircraft's blade");
  c->add_option("--omega-ratio", o->omega_ratio,
                "Rotor speeds as fractions of the nominal omega_rad_s (dimensionless): START:STOP:STEP or one value "
                "(default 0:1.2:0.05)");
  c->add_option("--modes", o->modes, "Modes per degree of freedom, 1..8 (default 6)")->check(whole_in(1, 8));
  c->add_option("--functions", o->functions,
                fmt::format("Assumed functions per degree of freedom, 1..{} (default 20); must be >= --modes",
                            blade::kMaxAssumedFunctions))
      ->check(whole_in(1, blade::kMaxAssumedFunctions));
  c->add_option("--out", o->out,
                "CSV: omega_ratio, omega_rad_s (rad/s), dof, mode, frequency_rad_s (rad/s), frequency_per_rev "
                "(frequency over the NOMINAL rotor speed, the fan-plot convention)");
  c->add_option("--plot", o->plot, "Fan plot PNG: frequency per nominal rev against rotor-speed ratio, with 1P..8P");
  c->callback([o] {
    if (o->config.empty() && o->blade.empty()) throw InputError("modes: expected --config FILE or --blade FILE, got neither");
    if (o->functions < 1 || o->functions > blade::kMaxAssumedFunctions)
      throw InputError(fmt::format("--functions: expected an integer in [1, {}], got {}", blade::kMaxAssumedFunctions,
                                   o->functions));
    if (o->functions < o->modes)
      throw InputError(fmt::format("--functions: expected at least as many assumed functions as --modes = {}, got {}",
                                   o->modes, o->functions));
    const std::vector<double> ratios = parse_ratios(o->omega_ratio);
    std::optional<config::AircraftConfig> aircraft;
    if (!o->config.empty()) aircraft = config::load_aircraft_config(o->config);
    const blade::BladeDescription b =
        o->blade.empty() ? aircraft->blade.description : config::load_blade_file(o->blade).description;
    const blade::ModalAnalysis analysis(b, o->functions);
    print_summary(analysis, o->modes, o->blade.empty() ? (aircraft ? &*aircraft : nullptr) : nullptr);

    std::string csv = o->out;
    std::filesystem::path temp;
    if (csv.empty() && !o->plot.empty()) {
      temp = std::filesystem::temp_directory_path() / fmt::format("rotorsim_modes_{}.csv", ::getpid());
      csv = temp.string();
    }
    if (!csv.empty()) {
      std::ofstream os(csv);
      if (!os) throw InputError(fmt::format("--out: expected a writable file, got '{}'", csv));
      write_csv(os, ratios, analysis, o->modes);
      if (!os) throw std::runtime_error("modes: writing " + csv + " failed");
      if (!o->out.empty()) fmt::print("wrote {} ({} speeds x 3 dofs x {} modes)\n", csv, ratios.size(), o->modes);
    }
    if (!o->plot.empty()) {
      const int rc = run_python_tool("plot_fan.py", {csv, o->plot});
      if (rc != 0) {
        // The table is kept so the plot can be retried by hand with the command printed above.
        std::fprintf(stderr, "rotorsim modes: plotting failed (exit %d); the frequency table is in %s\n", rc,
                     csv.c_str());
        set_exit_code(kExitFailure);
        return;
      }
      if (!temp.empty()) std::filesystem::remove(temp);
      fmt::print("wrote {}\n", o->plot);
    }
    set_exit_code(kExitOk);
  });
}};

}  // namespace
}  // namespace rotorsim::cli
