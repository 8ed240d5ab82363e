// `rotorsim inflow`: steady Peters–He inflow over the disc for a prescribed loading, or the transient
// after a thrust step (--step); CSV out, optional plot via tools/plot_inflow.py (paper eqs 13–19).
#include "csv_pairs.hpp"
#include "command_registry.hpp"
#include "option_validators.hpp"
#include "python_tools.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/config/inflow_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/math/interpolation.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace rotorsim::cli {
namespace {

struct InflowOptions {
  int states = 0, max_harmonic = -1, max_power = -1;
  double mu = 0.0, lambda_f = 0.0, ct = 0.0, cmc = 0.0, cms = 0.0;
  double ct0 = std::nan("");
  std::string loading = "uniform";
  std::string out, plot, config;
  bool step = false;
  double duration_s = 1.0, dt_s = 0.002, omega_rad_s = 44.4, wind_azimuth_deg = 0.0;
  double pitch_rate_deg_s = 0.0, roll_rate_deg_s = 0.0;
  int radial_points = 21, azimuth_points = 37;
};

// Radial loading shape f(r/R) from a CSV file "r_over_R,shape" (header line, then rows covering 0..1).
math::Table1D read_shape_file(const std::string& path) {
  const CsvPairs file = read_csv_pairs(path, "r_over_R,shape");
  std::vector<double> r, f;
  for (const CsvPair& row : file.rows) {
    if (!r.empty() && !(row.a > r.back()))
      throw InputError(fmt::format("{}:{}: expected r_over_R increasing, got {} after {}", path, row.line, row.a, r.back()));
    r.push_back(row.a);
    f.push_back(row.b);
  }
  if (r.size() < 2 || r.front() > 0.0 || r.back() < 1.0)
    throw InputError(fmt::format("{}:{}: expected at least 2 rows with r_over_R covering 0 to 1, got {} rows{}", path,
                                 file.last_line, r.size(), r.empty() ? "" : fmt::format(" over [{}, {}]", r.front(), r.back())));
  return math::Table1D(r, f, math::OutOfRange::Clamp);
}

void run_inflow(const InflowOptions& o) {
  // Truncation and wake-distortion parameters: the aircraft file's `inflow:` section if given.
  inflow::PetersHeOptions po;
  int m = 8, p = 10;
  double radius_m = 4.91;
  if (!o.config.empty()) {
    const config::AircraftConfig a = config::load_aircraft_config(o.config);
    m = a.inflow.max_harmonic;
    p = a.inflow.max_power;
    radius_m = a.main_rotor.radius_m;
    po = config::peters_he_options(a.inflow);  // the stations and truncation are set below
  }
  if (o.states != 0) {
    const inflow::StatePreset s = inflow::preset_for_state_count(o.states);
    m = s.max_harmonic;
    p = s.max_power;
  }
  if (o.max_harmonic >= 0 || o.max_power >= 0) {
    if (o.states != 0 || o.max_harmonic < 0 || o.max_power < 0)
      throw InputError("rotorsim inflow: expected either --states or both --max-harmonic and --max-power");
    m = o.max_harmonic;
    p = o.max_power;
  }
  if ((o.pitch_rate_deg_s != 0.0 || o.roll_rate_deg_s != 0.0) && !po.distortion.enabled)
    throw InputError("rotorsim inflow: expected --config with `inflow.wake_distortion: on` for --pitch-rate-deg-s/--roll-rate-deg-s, got wake distortion off");
  // Numbers from the command line are checked finite here, at the boundary: a non-finite value met inside
  // the inflow step is reported as a divergence (exit 3), not as bad input.
  for (const auto& [option, value] :
       {std::pair{"--mu", o.mu}, {"--lambda", o.lambda_f}, {"--ct", o.ct}, {"--cmc", o.cmc}, {"--cms", o.cms},
        {"--wind-azimuth-deg", o.wind_azimuth_deg}, {"--pitch-rate-deg-s", o.pitch_rate_deg_s},
        {"--roll-rate-deg-s", o.roll_rate_deg_s}, {"--duration-s", o.duration_s}, {"--dt-s", o.dt_s},
        {"--omega-rad-s", o.omega_rad_s}})
    if (!std::isfinite(value))
      throw InputError(fmt::format("rotorsim inflow: {}: expected a finite number, got {}", option, value));
  if (!(o.ct > 0.0 && o.ct < 0.1)) throw InputError(fmt::format("rotorsim inflow: --ct: expected a thrust coefficient in (0, 0.1), got {}", o.ct));

  // 16 virtual blades: sums over blades then equal the continuous disc up to harmonic 15 (> M <= 12).
  const int blades = 16, elements = 40;
  const math::GaussLegendreRule g = math::gauss_legendre(elements, 0.0, 1.0);  // the stations' rule
  {
    const inflow::PetersHeOptions stations = inflow::gauss_station_options(m, p, blades, elements, radius_m);
    po.max_harmonic = stations.max_harmonic;
    po.max_power = stations.max_power;
    po.n_blades = stations.n_blades;
    po.radius_m = stations.radius_m;
    po.element_rbar = stations.element_rbar;
    po.element_width_rbar = stations.element_width_rbar;
  }
  const inflow::PetersHeModel model = inflow::make_peters_he_model(po);
  inflow::PetersHeWorkspace ws(model);
  inflow::PetersHeState state = inflow::make_state(model);

  std::function<double(double)> shape;
  if (o.loading == "uniform") shape = [](double) { return 1.0; };
  else if (o.loading == "linear") shape = [](double r) { return r; };
  else {
    auto t = std::make_shared<math::Table1D>(read_shape_file(o.loading));
    shape = [t](double r) { return (*t)(r); };
  }
  // Pressure over rho (Omega R)^2: f(r) [a0 + a1c cos psi + a1s sin psi], with C_T = 2 a0 int f r dr and
  // C_Mc = a1c int f r^2 dr (C_Mc toward psi = 0, the tail; C_Ms toward psi = 90 deg).
  const double i1 = g.integrate([&](double r) { return shape(r) * r; });
  const double i2 = g.integrate([&](double r) { return shape(r) * r * r; });
  if (!(i1 > 0.0) || !(i2 > 0.0))
    throw InputError(fmt::format("{}: expected a loading shape with positive thrust (int f r dr > 0), got {}", o.loading, i1));
  const double rho = 1.225, tip = o.omega_rad_s * radius_m;
  auto loads = [&](double ct, double t_s, Eigen::MatrixXd& lift, Eigen::VectorXd& az) {
    for (int q = 0; q < blades; ++q) az(q) = o.omega_rad_s * t_s + math::kTwoPi * q / blades;
    const double a0 = ct / (2.0 * i1), a1c = o.cmc / i2, a1s = o.cms / i2;
    for (int q = 0; q < blades; ++q)
      for (int k = 0; k < elements; ++k) {
        const double r = model.element_rbar(k);
        const double pres = shape(r) * (a0 + a1c * std::cos(az(q)) + a1s * std::sin(az(q)));
        lift(k, q) = pres * rho * tip * tip * math::kTwoPi * radius_m * r / blades;  // N/m
      }
  };
  inflow::InflowInputs in;
  in.omega_rad_s = o.omega_rad_s;
  in.density_kg_m3 = rho;
  in.mu = o.mu;
  in.lambda_f = o.lambda_f;
  in.wind_azimuth_rad = math::deg_to_rad(o.wind_azimuth_deg);
  in.pitch_rate_bar = math::deg_to_rad(o.pitch_rate_deg_s) / o.omega_rad_s;
  in.roll_rate_bar = math::deg_to_rad(o.roll_rate_deg_s) / o.omega_rad_s;
  Eigen::MatrixXd lift(elements, blades);
  Eigen::VectorXd az(blades);

  std::FILE* f = std::fopen(o.out.c_str(), "w");
  if (!f) throw InputError(o.out + ": expected a writable output file, got an error opening it");
  if (!o.step) {
    loads(o.ct, 0.0, lift, az);
    inflow::generalized_forcing(model, lift, az, o.omega_rad_s, rho, ws);
    inflow::solve_steady(model, in, state, ws);
    std::fprintf(f, "r_over_R,psi_deg,lambda_i\n");
    for (int i = 0; i < o.radial_points; ++i)
      for (int j = 0; j < o.azimuth_points; ++j) {
        const double r = double(i) / (o.radial_points - 1);
        const double psi_deg = 360.0 * j / (o.azimuth_points - 1);
        std::fprintf(f, "%.6f,%.4f,%.9e\n", r, psi_deg, inflow::inflow_at(model, state, r, math::deg_to_rad(psi_deg)));
      }
    fmt::print("rotorsim inflow: {} states (M={}, P={}), mu = {}, lambda_f = {}, C_T = {}: lambda_m = {:.6f} "
               "(momentum C_T/(2 V_T) = {:.6f}), X = {:.4f}, wake distortion {}\n",
               model.set.total(), m, p, o.mu, o.lambda_f, o.ct, state.lambda_m,
               o.ct / (2.0 * std::hypot(o.mu, o.lambda_f + state.lambda_m)), state.distortion.skew_x,
               po.distortion.enabled ? "on" : "off");
  } else {
    const double ct0 = std::isnan(o.ct0) ? 0.5 * o.ct : o.ct0;
    if (!(ct0 > 0.0 && ct0 < 0.1)) throw InputError(fmt::format("rotorsim inflow: --ct0: expected a thrust coefficient in (0, 0.1), got {}", ct0));
    if (!(o.dt_s > 0.0 && o.dt_s <= 0.05)) throw InputError(fmt::format("rotorsim inflow: --dt-s: expected a step in (0, 0.05] s, got {}", o.dt_s));
    if (!(o.duration_s > 0.0 && o.duration_s <= 600.0)) throw InputError(fmt::format("rotorsim inflow: --duration-s: expected (0, 600] s, got {}", o.duration_s));
    loads(ct0, 0.0, lift, az);
    inflow::generalized_forcing(model, lift, az, o.omega_rad_s, rho, ws);
    inflow::solve_steady(model, in, state, ws);
    std::fprintf(f, "t_s,lambda_m,skew_x,lambda_07R_psi0,lambda_07R_psi90,lambda_07R_psi180,lambda_07R_psi270\n");
    auto row = [&](double t) {
      std::fprintf(f, "%.5f,%.9e,%.6f,%.9e,%.9e,%.9e,%.9e\n", t, state.lambda_m, state.distortion.skew_x,
                   inflow::inflow_at(model, state, 0.7, 0.0), inflow::inflow_at(model, state, 0.7, math::kPi / 2),
                   inflow::inflow_at(model, state, 0.7, math::kPi), inflow::inflow_at(model, state, 0.7, 1.5 * math::kPi));
    };
    row(0.0);
    const long n = std::lround(o.duration_s / o.dt_s);
    for (long k = 1; k <= n; ++k) {
      loads(o.ct, (k - 1) * o.dt_s, lift, az);
      inflow::step(model, in, lift, az, o.dt_s, state, ws);
      row(k * o.dt_s);
    }
    fmt::print("rotorsim inflow --step: {} states, C_T {} -> {}: lambda_m {:.6f} at t = {} s (momentum {:.6f}); "
               "V_T floors {}, X clamps {}\n",
               model.set.total(), ct0, o.ct, state.lambda_m, o.duration_s,
               o.ct / (2.0 * std::hypot(o.mu, o.lambda_f + state.lambda_m)), state.mass_flow_floor_count,
               state.skew_clamp_count);
  }
  std::fclose(f);
  fmt::print("wrote {}\n", o.out);
  if (!o.plot.empty()) {
    if (run_python_tool("plot_inflow.py", {o.step ? "step" : "disc", o.out, o.plot}) != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print("wrote {}\n", o.plot);
  }
  set_exit_code(kExitOk);
}

const CommandRegistration kInflow{"inflow", 40, [](CLI::App& app) {
  auto o = std::make_shared<InflowOptions>();
  auto* c = app.add_subcommand("inflow", "Peters–He inflow over the rotor disc for a prescribed loading (steady or thrust step)");
  c->add_option("--states", o->states, "Preset state count 15, 33, 47, 62 or 96 (default 62, or the --config file's)")->check(one_of({15, 33, 47, 62, 96}, "a preset state count, 15, 33, 47, 62 or 96"));
  c->add_option("--max-harmonic", o->max_harmonic, "Highest harmonic M, 0..12 (with --max-power instead of --states)")->check(whole_in(0, 12));
  c->add_option("--max-power", o->max_power, "Highest radial power P, M..20")->check(whole_in(0, 20));
  c->add_option("--mu", o->mu, "Advance ratio: in-plane free stream over Omega R (non-dimensional)")->required()->check(finite_in({0.0, 1.0}));
  c->add_option("--lambda", o->lambda_f, "Free-stream inflow ratio through the disc over Omega R, positive down (non-dimensional)")->required()->check(finite_in({-1.0, 1.0}));
  c->add_option("--ct", o->ct, "Thrust coefficient T/(rho pi R^2 (Omega R)^2) (non-dimensional)")->required()->check(finite_in({0.0, 0.05}));
  c->add_option("--cmc", o->cmc, "Moment coefficient weighted toward psi = 0 (the tail), over rho pi R^3 (Omega R)^2 (default 0)")->check(finite_in({-0.05, 0.05}));
  c->add_option("--cms", o->cms, "Moment coefficient weighted toward psi = 90 deg (advancing side) (default 0)")->check(finite_in({-0.05, 0.05}));
  c->add_option("--loading", o->loading, "Radial loading shape: uniform | linear | FILE.csv (columns r_over_R,shape covering 0..1)");
  c->add_option("--config", o->config, "Aircraft YAML: takes its inflow: section (truncation, wake distortion) and rotor radius");
  c->add_option("--wind-azimuth-deg", o->wind_azimuth_deg, "Shaft azimuth of the downstream in-plane wind direction in deg (default 0)")->check(finite_in({-360.0, 360.0}, "deg"));
  c->add_option("--pitch-rate-deg-s", o->pitch_rate_deg_s, "Nose-up TPP pitch rate in deg/s (needs wake distortion on via --config)")->check(finite_in({-360.0, 360.0}, "deg/s"));
  c->add_option("--roll-rate-deg-s", o->roll_rate_deg_s, "TPP roll rate moving the psi = 90 deg side down, deg/s (needs wake distortion on)")->check(finite_in({-360.0, 360.0}, "deg/s"));
  c->add_option("--radial-points", o->radial_points, "Steady grid: points in r/R from 0 to 1 (default 21)")->check(whole_in(2, 1000));
  c->add_option("--azimuth-points", o->azimuth_points, "Steady grid: points in psi from 0 to 360 deg (default 37)")->check(whole_in(2, 3600));
  c->add_flag("--step", o->step, "Transient after a thrust step from --ct0 to --ct instead of the steady disc");
  c->add_option("--ct0", o->ct0, "--step: thrust coefficient before the step (default half of --ct)")->check(finite_in({0.0, 0.05}));
  c->add_option("--duration-s", o->duration_s, "--step: simulated time in s (default 1)")->check(finite_in({0.0, 600.0, true, false}, "s"));
  c->add_option("--dt-s", o->dt_s, "--step: time step in s (default 0.002, the 2 ms frame)")->check(finite_in({0.0, 0.1, true, false}, "s"));
  c->add_option("--omega-rad-s", o->omega_rad_s, "--step: rotor speed in rad/s, sets the time scale (default 44.4, Bo105)")->check(finite_in({0.0, 1000.0, true, false}, "rad/s"));
  c->add_option("--out", o->out, "Output CSV file")->required();
  c->add_option("--plot", o->plot, "Also write a PNG plot (runs tools/plot_inflow.py)");
  c->callback([o] { run_inflow(*o); });
}};

}  // namespace
}  // namespace rotorsim::cli
