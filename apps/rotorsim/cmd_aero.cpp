// `rotorsim aero`: drives one blade section through a harmonic pitch oscillation about the quarter
// chord (or an alpha step) with the Leishman-Beddoes model (src/aero); CSV out, optional loop plot
// through tools/plot_aero_loops.py.
#include "command_registry.hpp"
#include "option_validators.hpp"
#include "data_paths.hpp"
#include "python_tools.hpp"

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <algorithm>
#include <string>

namespace rotorsim::cli {
namespace {

struct AeroOptions {
  std::string airfoil, airfoil_dir = shipped_data("config/airfoils").string();
  std::string alpha, alpha_step, mode = "full", out, plot;
  double k = std::nan(""), mach = std::nan(""), dt_s = 0.002, chord_m = 0.27, speed_of_sound_m_s = 340.294;
  double semichords = 100.0;
  int cycles = 3;
  bool no_shed_wake = false;
};

double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw InputError(fmt::format("rotorsim aero: {}: expected a number, got '{}'", what, text));
  return v;
}

// "MEAN+AMP*sin" or "MEAN-AMP*sin" (degrees), or "MEAN" alone.
void parse_harmonic(std::string s, double& mean_deg, double& amp_deg) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  const std::string bad = fmt::format("rotorsim aero: --alpha: expected \"MEAN+AMP*sin\" in deg (e.g. \"10+10*sin\"), got '{}'", s);
  const std::string tail = "*sin";
  if (s.size() < tail.size() || s.compare(s.size() - tail.size(), tail.size(), tail) != 0) {
    if (s.find("sin") != std::string::npos) throw InputError(bad);
    mean_deg = parse_number(s, "--alpha mean");
    amp_deg = 0.0;
    return;
  }
  s.resize(s.size() - tail.size());
  // The sign that separates MEAN from AMP: the last + or - not at the start nor after an exponent e.
  std::size_t cut = std::string::npos;
  for (std::size_t i = 1; i < s.size(); ++i)
    if ((s[i] == '+' || s[i] == '-') && s[i - 1] != 'e' && s[i - 1] != 'E') cut = i;
  if (cut == std::string::npos) throw InputError(bad);
  mean_deg = parse_number(s.substr(0, cut), "--alpha mean");
  amp_deg = parse_number(s.substr(cut), "--alpha amplitude");
}

aero::AirfoilData load(const AeroOptions& o) {
  if (o.airfoil == "flat_plate") return aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  if (o.airfoil == "flat_plate_jones") return aero::flat_plate_airfoil(aero::IndicialForm::IncompressibleWagner);
  std::filesystem::path p = o.airfoil;
  if (p.extension() != ".yaml") p = std::filesystem::path(o.airfoil_dir) / (o.airfoil + "_lb.yaml");
  if (!std::filesystem::is_regular_file(p))
    throw InputError(fmt::format("rotorsim aero: --airfoil: expected naca0012, naca23012, flat_plate, flat_plate_jones "
                                 "or a *_lb.yaml file, got '{}' (no file {})", o.airfoil, p.string()));
  return config::load_airfoil(p.string());
}

void run(const AeroOptions& o) {
  const bool step = !o.alpha_step.empty();
  if (step == !o.alpha.empty())
    throw InputError("rotorsim aero: expected exactly one of --alpha \"MEAN+AMP*sin\" and --alpha-step FROM:TO");
  if (!(o.mach >= 0.0 && o.mach < 0.95)) throw InputError(fmt::format("rotorsim aero: --mach: expected 0 <= M < 0.95, got {}", o.mach));
  if (!(o.dt_s > 0.0 && o.dt_s <= 0.1)) throw InputError(fmt::format("rotorsim aero: --dt: expected 0 < dt <= 0.1 s, got {}", o.dt_s));
  if (!(o.chord_m > 0.0)) throw InputError(fmt::format("rotorsim aero: --chord-m: expected a positive chord, got {}", o.chord_m));
  if (!(o.speed_of_sound_m_s > 0.0))
    throw InputError(fmt::format("rotorsim aero: --speed-of-sound-m-s: expected a positive speed, got {}", o.speed_of_sound_m_s));
  const double V = o.mach * o.speed_of_sound_m_s;
  if (!(V > 0.0)) throw InputError("rotorsim aero: --mach: expected M > 0 (the section needs a speed)");

  aero::AirfoilData d = load(o);
  // Below this speed the model holds its unsteady terms at it, so the run would not be what was asked.
  if (V < d.params.min_speed_m_s)
    throw InputError(fmt::format("rotorsim aero: --mach: expected a speed M a >= {:g} m/s (the aerofoil's min_speed_m_s), "
                                 "got {:g} m/s", d.params.min_speed_m_s, V));
  aero::LbOptions opt;
  opt.mode = o.mode == "full" ? aero::LbMode::Full
                              : (o.mode == "attached_only" ? aero::LbMode::AttachedOnly : aero::LbMode::QuasiSteady);
  opt.shed_wake_lag = !o.no_shed_wake;
  const std::string table_file = d.params.table_file;
  const aero::LbModel model(std::move(d.table), std::move(d.params), opt);

  double mean_deg = 0.0, amp_deg = 0.0, omega = 0.0, a_from = 0.0, a_to = 0.0;
  long n_steps = 0;
  if (step) {
    const auto colon = o.alpha_step.find(':');
    if (colon == std::string::npos)
      throw InputError(fmt::format("rotorsim aero: --alpha-step: expected FROM:TO in deg, got '{}'", o.alpha_step));
    a_from = parse_number(o.alpha_step.substr(0, colon), "--alpha-step FROM");
    a_to = parse_number(o.alpha_step.substr(colon + 1), "--alpha-step TO");
    if (!(o.semichords > 0.0)) throw InputError("rotorsim aero: --semichords: expected a positive distance");
    n_steps = std::lround(o.semichords * o.chord_m / (2.0 * V * o.dt_s));
  } else {
    parse_harmonic(o.alpha, mean_deg, amp_deg);
    if (!(o.k > 0.0 && o.k <= 5.0)) throw InputError(fmt::format("rotorsim aero: --k: expected 0 < k <= 5, got {}", o.k));
    if (o.cycles < 1 || o.cycles > 1000) throw InputError(fmt::format("rotorsim aero: --cycles: expected 1..1000, got {}", o.cycles));
    omega = 2.0 * o.k * V / o.chord_m;
    n_steps = std::lround(o.cycles * math::kTwoPi / omega / o.dt_s);
  }
  if (n_steps < 1 || n_steps > 50'000'000) throw InputError(fmt::format("rotorsim aero: expected 1..5e7 steps, got {}", n_steps));

  std::FILE* f = std::fopen(o.out.c_str(), "w");
  if (!f) throw InputError(fmt::format("rotorsim aero: --out: expected a writable file, got '{}'", o.out));
  std::fprintf(f, "# rotorsim aero: airfoil %s (%s), mode %s%s, M %.4g, V %.4g m/s, chord %.4g m, dt %.6g s\n",
               o.airfoil.c_str(), model.table().name().c_str(), o.mode.c_str(), o.no_shed_wake ? " (no shed-wake lag)" : "",
               o.mach, V, o.chord_m, o.dt_s);
  if (step)
    std::fprintf(f, "# alpha step %g -> %g deg at t = 0\n", a_from, a_to);
  else
    std::fprintf(f, "# alpha = %g + %g sin(omega t) deg, k = %g, omega = %.6g rad/s, %d cycles\n", mean_deg, amp_deg, o.k,
                 omega, o.cycles);
  if (!table_file.empty()) std::fprintf(f, "# table: %s\n", table_file.c_str());
  std::fprintf(f, "t_s,alpha_deg,cn,cc,cm,cl,cd\n");

  aero::LbInput in{math::deg_to_rad(step ? a_from : mean_deg), step ? 0.0 : math::deg_to_rad(amp_deg) * omega, o.mach, V,
                   o.chord_m, o.dt_s};
  aero::LbState s = aero::lb_steady_state(model, in);
  for (long i = 1; i <= n_steps; ++i) {
    const double t = static_cast<double>(i) * o.dt_s;
    if (step) {
      in.alpha_rad = math::deg_to_rad(a_to);
      in.pitch_rate_rad_s = 0.0;  // the step is a plunge-like change of incidence, no rotation rate
    } else {
      in.alpha_rad = math::deg_to_rad(mean_deg + amp_deg * std::sin(omega * t));
      in.pitch_rate_rad_s = math::deg_to_rad(amp_deg) * omega * std::cos(omega * t);
    }
    const aero::LbOutput r = aero::lb_step(model, s, in);
    std::fprintf(f, "%.6f,%.5f,%.6f,%.6f,%.6f,%.6f,%.6f\n", t, math::rad_to_deg(in.alpha_rad), r.cn, r.cc, r.cm, r.cl, r.cd);
  }
  std::fclose(f);
  fmt::print("{}: {} steps of {} s written\n", o.out, n_steps, o.dt_s);
  if (!o.plot.empty()) {
    const int rc = run_python_tool("plot_aero_loops.py", {o.out, "--out", o.plot});
    if (rc != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print("{}: plot written\n", o.plot);
  }
  set_exit_code(kExitOk);
}

const CommandRegistration kAero{"aero", 40, [](CLI::App& app) {
  auto o = std::make_shared<AeroOptions>();
  auto* c = app.add_subcommand("aero", "Leishman-Beddoes section response to a harmonic pitch about c/4 or an alpha step (CSV, loop plot)");
  c->add_option("--airfoil", o->airfoil, "naca0012 | naca23012 | flat_plate | flat_plate_jones, or a *_lb.yaml parameter file")->required();
  c->add_option("--airfoil-dir", o->airfoil_dir, "Directory of <name>_lb.yaml files (default: config/airfoils of the source tree, else of the install's share/rotorsim)");
  c->add_option("--alpha", o->alpha, "Angle of attack \"MEAN+AMP*sin\" in deg, e.g. \"10+10*sin\" (pitch about the quarter chord)");
  c->add_option("--alpha-step", o->alpha_step, "Instead of --alpha: step FROM:TO in deg at t = 0, then held");
  c->add_option("--k", o->k, "Reduced frequency omega c / (2 V), non-dimensional (with --alpha)")->check(finite_in({0.0, 2.0, true, false}));
  c->add_option("--mach", o->mach, "Mach number of the section (non-dimensional); speed V = M a")->required()->check(finite_in({0.0, 0.95}));
  c->add_option("--speed-of-sound-m-s", o->speed_of_sound_m_s, "Speed of sound a in m/s (default 340.294, ISA sea level)")->check(finite_in({100.0, 500.0}, "m/s"));
  c->add_option("--chord-m", o->chord_m, "Chord in m (default 0.27, Bo105)")->check(finite_in({0.0, 10.0, true, false}, "m"));
  c->add_option("--dt", o->dt_s, "Time step in s (default 0.002, the 2 ms frame)")->check(finite_in({0.0, 0.1, true, false}, "s"));
  c->add_option("--cycles", o->cycles, "Number of oscillation cycles (default 3)")->check(whole_in(1, 1000));
  c->add_option("--semichords", o->semichords, "--alpha-step: distance travelled in semichords (default 100)")->check(finite_in({0.0, 100000.0, true, false}));
  c->add_option("--mode", o->mode, "full | attached_only | quasi_steady (default full)")
      ->check(CLI::IsMember({"full", "attached_only", "quasi_steady"}));
  c->add_flag("--no-shed-wake", o->no_shed_wake, "Drop the shed-wake lags X1, X2 (when a dynamic inflow carries the shed wake)");
  c->add_option("--out", o->out, "Output CSV: t_s, alpha_deg, cn, cc, cm, cl, cd per step")->required();
  c->add_option("--plot", o->plot, "Also plot the loops (cn, cm, cd against alpha, static table overlaid) to this PNG");
  c->callback([o] { run(*o); });
}};

}  // namespace
}  // namespace rotorsim::cli
