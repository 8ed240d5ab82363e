// `rotorsim rotor`: the isolated elastic rotor in a wind tunnel (issue 14 item 3, docs/rotor_cli.md):
// prescribed controls or a trim to a thrust coefficient with hub moments or first-harmonic flapping; the
// optional fuselage (ROBIN or any mesh) under the rotor; the summary (or one JSON document), the time-averaged
// normal-flow ratios at given disc points, the blade moments vs azimuth with their harmonics.
// Conventions (BRIEF_S3): psi from x_O (aft, downstream) in the direction of rotation; theta(psi) = theta0 +
// theta1c cos psi + theta1s sin psi at the root; inflow ratios positive down through the disc, over Omega R;
// shaft angle alpha_s positive nose-up, the tunnel's wind in body (= shaft) axes V (-cos alpha_s, 0, -sin alpha_s).
#include "blade_loads_csv.hpp"
#include "csv_pairs.hpp"
#include "command_registry.hpp"
#include "json_text.hpp"
#include "option_numbers.hpp"
#include "option_validators.hpp"
#include "python_tools.hpp"

#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/math/harmonics.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include "rotorsim/analysis/blade_loads.hpp"
#include "rotorsim/analysis/rotor_march.hpp"
#include "rotorsim/analysis/rotor_trim.hpp"
#include "rotorsim/analysis/wind_tunnel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- strict option parsing: finite, in range; the message names option, value and range (exit 2) ----------
[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& got) {
  bad_option_of("rotor", option, expected, got);
}

double parse_number(const std::string& option, const std::string& text, const Interval& range, const char* unit = "") {
  return parse_number_of("rotor", option, text, range, unit);
}

std::vector<double> parse_list(const std::string& option, const std::string& text, std::size_t n, const Interval& range,
                               const char* unit, const char* form) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parse_number(option, item, range, unit));
  if (!text.empty() && text.back() == ',') bad_option(option, form, "'" + text + "'");
  if ((n != 0 && out.size() != n) || out.empty())
    bad_option(option, fmt::format("{} ({} comma-separated numbers)", form, n == 0 ? std::string("one or more") : std::to_string(n)),
               fmt::format("'{}' ({} value{})", text, out.size(), out.size() == 1 ? "" : "s"));
  return out;
}

struct RotorCliOptions {
  std::string config;
  std::string mu, speed, shaft_alpha_deg, omega, trim_ct, trim_moments, trim_flapping, controls_deg;
  std::string fuselage = "none";
  int states = 0;
  std::string points, inflow_out, loads_out, stations;
  bool json = false;
  std::string plot;
  std::string min_revolutions, max_revolutions, tolerance_deg, averaging_revolutions, max_iterations;
};

// ---- --points: r_over_R,psi_deg rows ------------------------------------------------------------------------
struct DiscPoint {
  double r_over_R, psi_deg;
};

std::vector<DiscPoint> read_points(const std::string& path) {
  const CsvPairs file = read_csv_pairs(path, "r_over_R,psi_deg");
  std::vector<DiscPoint> pts;
  for (const CsvPair& row : file.rows) {
    if (!(row.a >= 0.0 && row.a <= 1.2))
      throw InputError(fmt::format("{}:{}: r_over_R: expected a number in [0, 1.2], got {:g}", path, row.line, row.a));
    pts.push_back({row.a, row.b});
  }
  if (pts.empty())
    throw InputError(fmt::format("{}:{}: expected at least one point row after the header, got none", path, file.last_line));
  return pts;
}

// Time-averaged normal-flow ratios at the points over the march's averaging window (a FrameObserver: it sees
// the window's frames with their trapezoidal weights, keeps their Peters-He states and fuselage onsets, and
// evaluates the points at the end). The fuselage term: the points' operator (same body and grid as the
// rotor's, the points' radii) with the onset the rotor step used in that frame (RotorWorkspace::fuselage_onset:
// the air, the body rates, lambda_m Omega R on the covered panels at the wake-distortion skew).
class PointsObserver {
 public:
  PointsObserver(const rotor::RotorModel& m, std::vector<DiscPoint> pts, const panel::RotorPlaneOperator* op,
                 double lambda_freestream)
      : m_(m), pts_(std::move(pts)), op_(op), lambda_free_(lambda_freestream) {}
  void frame(double weight, const rotor::RotorState& st, const rotor::RotorWorkspace& ws) {
    frames_.push_back({st.peters_he.alpha, st.peters_he.beta, st.peters_he.lambda_m, ws.fuselage_onset, weight});
  }
  struct Stats {
    double mean[5], std[5];  // wake, fuselage, induced, freestream, total
  };
  std::vector<Stats> finish() const {
    const double WR = m_.options().omega_rad_s * m_.options().radius_m;
    const Eigen::Vector3d down = op_ ? panel::shaft_down_body(op_->grid()) : Eigen::Vector3d::UnitZ();
    double wsum = 0.0;
    for (const Frame& f : frames_) wsum += f.weight;
    std::vector<Stats> out(pts_.size());
    for (std::size_t k = 0; k < pts_.size(); ++k) {
      std::vector<std::array<double, 5>> values;
      const double r = pts_[k].r_over_R, psi = deg_to_rad(pts_[k].psi_deg);
      for (const Frame& f : frames_) {
        inflow::PetersHeState st;
        st.alpha = f.alpha;
        st.beta = f.beta;
        st.lambda_m = f.lambda_m;
        // Peters-He's expansion holds on the disc only: beyond the tip the wake column is not defined (NaN).
        const double wake = r <= 1.0 ? inflow::inflow_at(*m_.peters_he, st, r, psi) : kNaN;
        const double fus =
            op_ ? down.dot(op_->induced_velocity_at(f.onset, std::max(r, 1e-6) * m_.options().radius_m, psi)) / WR : 0.0;
        values.push_back({wake, fus, wake + fus, lambda_free_, wake + fus + lambda_free_});
      }
      // Weighted mean and standard deviation, two passes about the first value (a constant column: exactly 0).
      for (std::size_t q = 0; q < 5; ++q) {
        const double v0 = values.front()[q];
        double d = 0.0, v2 = 0.0;
        for (std::size_t i = 0; i < values.size(); ++i) d += frames_[i].weight * (values[i][q] - v0) / wsum;
        for (std::size_t i = 0; i < values.size(); ++i)
          v2 += frames_[i].weight * (values[i][q] - v0 - d) * (values[i][q] - v0 - d) / wsum;
        const double m = v0 + d;
        out[k].mean[q] = m;
        out[k].std[q] = std::isfinite(m) ? std::sqrt(v2) : kNaN;
      }
    }
    return out;
  }
  const std::vector<DiscPoint>& points() const { return pts_; }
  std::size_t frames() const { return frames_.size(); }

 private:
  struct Frame {
    Eigen::VectorXd alpha, beta;
    double lambda_m;
    panel::FuselageOnset onset;
    double weight;
  };
  const rotor::RotorModel& m_;
  std::vector<DiscPoint> pts_;
  const panel::RotorPlaneOperator* op_;
  double lambda_free_;
  std::vector<Frame> frames_;
};

class Observers final : public analysis::FrameObserver {
 public:
  PointsObserver* points = nullptr;
  analysis::BladeLoadRecorder* loads = nullptr;  // --loads-out (analysis/blade_loads.hpp)
  void frame(double t_s, const rotor::RotorState& st, const rotor::RotorWorkspace& ws, const rotor::RotorOutputs& out) override {
    if (points) points->frame(frame_weight, st, ws);
    if (loads) loads->frame(t_s, st, ws, out);
  }
};

// ---- writers ---------------------------------------------------------------------------------------------
std::FILE* open_out(const std::string& path, const char* option) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("rotorsim rotor: {}: expected a writable file, got an error opening '{}'", option, path));
  return f;
}

void write_points(const std::string& path, const PointsObserver& obs) {
  const auto stats = obs.finish();
  std::FILE* f = open_out(path, "--inflow-out");
  static const char* kNames[5] = {"lambda_wake", "lambda_fuselage", "lambda_induced", "lambda_freestream", "lambda_total"};
  std::fprintf(f, "r_over_R,psi_deg");
  for (const char* n : kNames) std::fprintf(f, ",%s", n);
  for (const char* n : kNames) std::fprintf(f, ",%s_std", n);
  std::fprintf(f, "\n");
  for (std::size_t k = 0; k < stats.size(); ++k) {
    std::fprintf(f, "%.6g,%.6g", obs.points()[k].r_over_R, obs.points()[k].psi_deg);
    for (double v : stats[k].mean) std::fprintf(f, ",%.9e", v);
    for (double v : stats[k].std) std::fprintf(f, ",%.9e", v);
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

struct RunSummary {
  std::string config, name, mode, fuselage;
  int states = 0;
  int steps_per_frame = 1;  // the rotor's own steps per frame (RotorOptions::steps_per_frame)
  double dt_s = 0;          // the frame
  double mu = 0, speed_m_s = 0, shaft_alpha_rad = 0, omega_rad_s = 0, radius_m = 0, lambda_freestream = 0;
  analysis::RotorControls controls;
  analysis::MarchResult march;
  // Trim only.
  bool trimmed = false, converged = false;
  int iterations = 0, residual_evaluations = 0;
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  double target_ct = 0;
  std::string target_kind;
  double target_first = 0, target_second = 0;
};

// Hub moments in body (= shaft) axes of the tunnel: O has x aft, y starboard, z up the shaft, so roll (body x,
// right side down +) = -M_x^O, pitch (body y, nose up +) = M_y^O, yaw (body z) = -M_z^O.
Eigen::Vector3d body_from_O(const Eigen::Vector3d& v_O) { return {-v_O.x(), v_O.y(), -v_O.z()}; }

void print_summary(const RunSummary& r) {
  const analysis::RevolutionAverages& a = r.march.averages;
  const Eigen::Vector3d Fb = body_from_O(a.force_on_hub_O_N), Mb = body_from_O(a.moment_on_hub_O_N_m);
  fmt::print("rotorsim rotor: {} ({}), {} states, fuselage {}, {} rotor step{} per {:g} ms frame\n", r.name, r.config, r.states,
             r.fuselage, r.steps_per_frame, r.steps_per_frame == 1 ? "" : "s", 1e3 * r.dt_s);
  fmt::print("  tunnel: V = {:.4f} m/s, alpha_s = {:.3f} deg (nose-up +), mu = {:.5f}, lambda_freestream = {:.6f} "
             "(down +), Omega = {:.4f} rad/s, R = {:.4f} m\n",
             r.speed_m_s, rad_to_deg(r.shaft_alpha_rad), r.mu, r.lambda_freestream, r.omega_rad_s, r.radius_m);
  fmt::print("  controls ({}): theta0 = {:.4f} deg, theta1s = {:.4f} deg, theta1c = {:.4f} deg\n", r.mode,
             rad_to_deg(r.controls.theta0_rad), rad_to_deg(r.controls.theta1s_rad), rad_to_deg(r.controls.theta1c_rad));
  fmt::print("  hub force, O axes (x aft, y starboard, z up the shaft): {:.4f}, {:.4f}, {:.4f} N\n", a.force_on_hub_O_N.x(),
             a.force_on_hub_O_N.y(), a.force_on_hub_O_N.z());
  fmt::print("  hub moment, O axes: {:.4f}, {:.4f}, {:.4f} N m; body axes: roll {:.4f} N m (right down +), pitch "
             "{:.4f} N m (nose up +), yaw {:.4f} N m\n",
             a.moment_on_hub_O_N_m.x(), a.moment_on_hub_O_N_m.y(), a.moment_on_hub_O_N_m.z(), Mb.x(), Mb.y(), Mb.z());
  (void)Fb;
  fmt::print("  thrust {:.4f} N (C_T = {:.6f}), torque {:.4f} N m, power {:.4f} W; C_roll = {:.3e}, C_pitch = {:.3e}; "
             "mean inflow lambda_m = {:.6f}\n",
             a.thrust_N, a.thrust_coefficient, a.torque_N_m, a.power_W, a.roll_moment_coefficient,
             a.pitch_moment_coefficient, a.lambda_mean);
  fmt::print("  flap (tip, eq 61): beta0 = {:.4f} deg, beta1c = {:.4f} deg, beta1s = {:.4f} deg, betad = {:.4f} deg\n",
             rad_to_deg(a.flap.collective), rad_to_deg(a.flap.cos1), rad_to_deg(a.flap.sin1), rad_to_deg(a.flap.differential));
  fmt::print("  lag  (tip, eq 61): zeta0 = {:.4f} deg, zeta1c = {:.4f} deg, zeta1s = {:.4f} deg, zetad = {:.4f} deg\n",
             rad_to_deg(a.lag.collective), rad_to_deg(a.lag.cos1), rad_to_deg(a.lag.sin1), rad_to_deg(a.lag.differential));
  fmt::print("  march: {} revolutions to 1P periodicity, error {:.3e} deg ({}); averages over the next {} frames "
             "({} rotor steps in all)\n",
             r.march.revolutions, rad_to_deg(r.march.periodicity_error_rad), r.march.periodic ? "periodic" : "NOT periodic",
             r.march.averaging_frames, r.march.frames);
  if (r.trimmed)
    fmt::print("  trim to C_T = {} with {} ({:g}, {:g}): {} after {} iterations ({} residual evaluations), residuals "
               "{:.3e}, {:.3e}, {:.3e}\n",
               r.target_ct, r.target_kind, r.target_first, r.target_second, r.converged ? "converged" : "NOT converged",
               r.iterations, r.residual_evaluations, r.residual(0), r.residual(1), r.residual(2));
}

void print_json(const RunSummary& r) {
  const analysis::RevolutionAverages& a = r.march.averages;
  const Eigen::Vector3d Mb = body_from_O(a.moment_on_hub_O_N_m);
  auto vec = [](const Eigen::Vector3d& v) {
    return fmt::format("[{}, {}, {}]", json_number(v.x()), json_number(v.y()), json_number(v.z()));
  };
  auto mbc = [](const rotor::MultiBlade& b) {
    return fmt::format("{{\"collective_deg\": {}, \"cos1_deg\": {}, \"sin1_deg\": {}, \"differential_deg\": {}}}",
                       json_number(rad_to_deg(b.collective)), json_number(rad_to_deg(b.cos1)),
                       json_number(rad_to_deg(b.sin1)), json_number(rad_to_deg(b.differential)));
  };
  std::string s = "{\n";
  s += fmt::format("  \"config\": {}, \"name\": {}, \"mode\": {}, \"fuselage\": {}, \"states\": {},\n", json_string(r.config),
                   json_string(r.name), json_string(r.mode), json_string(r.fuselage), r.states);
  s += fmt::format("  \"frame_s\": {}, \"rotor_steps_per_frame\": {},\n", json_number(r.dt_s), r.steps_per_frame);
  s += fmt::format("  \"condition\": {{\"speed_m_s\": {}, \"shaft_alpha_deg\": {}, \"mu\": {}, \"lambda_freestream\": {}, "
                   "\"omega_rad_s\": {}, \"radius_m\": {}}},\n",
                   json_number(r.speed_m_s), json_number(rad_to_deg(r.shaft_alpha_rad)), json_number(r.mu),
                   json_number(r.lambda_freestream), json_number(r.omega_rad_s), json_number(r.radius_m));
  s += fmt::format("  \"controls\": {{\"theta0_deg\": {}, \"theta1s_deg\": {}, \"theta1c_deg\": {}}},\n",
                   json_number(rad_to_deg(r.controls.theta0_rad)), json_number(rad_to_deg(r.controls.theta1s_rad)),
                   json_number(rad_to_deg(r.controls.theta1c_rad)));
  s += fmt::format("  \"hub\": {{\"force_O_N\": {}, \"moment_O_N_m\": {}, \"moment_body_N_m\": {}, \"axes_O\": \"x aft, y "
                   "starboard, z up the shaft\", \"axes_body\": \"x forward, y starboard, z down (roll right-down +, pitch nose-up +)\"}},\n",
                   vec(a.force_on_hub_O_N), vec(a.moment_on_hub_O_N_m), vec(Mb));
  s += fmt::format("  \"performance\": {{\"thrust_N\": {}, \"torque_N_m\": {}, \"power_W\": {}, \"thrust_coefficient\": {}, "
                   "\"roll_moment_coefficient\": {}, \"pitch_moment_coefficient\": {}, \"lambda_mean\": {}}},\n",
                   json_number(a.thrust_N), json_number(a.torque_N_m), json_number(a.power_W), json_number(a.thrust_coefficient),
                   json_number(a.roll_moment_coefficient), json_number(a.pitch_moment_coefficient), json_number(a.lambda_mean));
  s += fmt::format("  \"flap\": {},\n  \"lag\": {},\n", mbc(a.flap), mbc(a.lag));
  s += fmt::format("  \"march\": {{\"revolutions\": {}, \"periodicity_error_deg\": {}, \"periodic\": {}, \"averaging_frames\": {}, "
                   "\"frames\": {}}},\n",
                   r.march.revolutions, json_number(rad_to_deg(r.march.periodicity_error_rad)), r.march.periodic ? "true" : "false",
                   r.march.averaging_frames, r.march.frames);
  if (r.trimmed)
    s += fmt::format("  \"trim\": {{\"target_thrust_coefficient\": {}, \"target\": {}, \"target_values\": [{}, {}], "
                     "\"converged\": {}, \"iterations\": {}, \"residual_evaluations\": {}, \"residual\": {}}}\n",
                     json_number(r.target_ct), json_string(r.target_kind), json_number(r.target_first),
                     json_number(r.target_second), r.converged ? "true" : "false", r.iterations, r.residual_evaluations,
                     vec(r.residual));
  else
    s += "  \"trim\": null\n";
  s += "}\n";
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}

// ---- the command -----------------------------------------------------------------------------------------
void run_rotor(const RotorCliOptions& o) {
  // 1. Options that need no configuration: strict numbers, exclusive groups.
  if (!o.mu.empty() && !o.speed.empty())
    throw InputError("rotorsim rotor: --mu and --speed-m-s: expected one of them (or neither: hover), got both");
  const double shaft_alpha_rad = deg_to_rad(parse_number("--shaft-alpha-deg", o.shaft_alpha_deg, {-90.0, 90.0, true, true}, "deg"));
  const bool have_mu = !o.mu.empty(), have_speed = !o.speed.empty();
  const double mu_in = have_mu ? parse_number("--mu", o.mu, {0.0, 1.0}) : 0.0;
  const double speed_in = have_speed ? parse_number("--speed-m-s", o.speed, {0.0, 300.0}, "m/s") : 0.0;
  const bool trim = !o.trim_ct.empty();
  if (trim == !o.controls_deg.empty())
    throw InputError(fmt::format("rotorsim rotor: --trim-ct and --controls-deg: expected exactly one of them, got {}",
                                 trim ? "both" : "neither"));
  if (!trim && (!o.trim_moments.empty() || !o.trim_flapping.empty()))
    throw InputError(fmt::format("rotorsim rotor: {}: expected only with --trim-ct, got it with --controls-deg",
                                 o.trim_moments.empty() ? "--trim-flapping" : "--trim-moments"));
  if (!o.trim_moments.empty() && !o.trim_flapping.empty())
    throw InputError("rotorsim rotor: --trim-moments and --trim-flapping: expected at most one of them, got both");
  analysis::RotorControls controls;
  double target_ct = 0.0, target_first = 0.0, target_second = 0.0;
  std::string target_kind;
  if (trim) {
    target_ct = parse_number("--trim-ct", o.trim_ct, {0.0, 0.03, true, true});
    if (!o.trim_moments.empty()) {
      const auto v = parse_list("--trim-moments", o.trim_moments, 2, {-1e7, 1e7}, "N m", "MX,MY: hub roll and pitch moments in N m");
      target_kind = "hub_moments_N_m";
      target_first = v[0];
      target_second = v[1];
    } else {
      const auto v = o.trim_flapping.empty() ? std::vector<double>{0.0, 0.0}
                                             : parse_list("--trim-flapping", o.trim_flapping, 2, {-20.0, 20.0}, "deg",
                                                          "B1C,B1S: first-harmonic flapping in deg");
      target_kind = "flapping_deg";
      target_first = v[0];
      target_second = v[1];
    }
  } else {
    const auto v = parse_list("--controls-deg", o.controls_deg, 3, {-40.0, 40.0}, "deg", "T0,T1S,T1C in deg");
    controls = {deg_to_rad(v[0]), deg_to_rad(v[2]), deg_to_rad(v[1])};  // T0, T1S, T1C -> {theta0, theta1c, theta1s}
  }
  if (o.fuselage != "none" && o.fuselage != "direct" && o.fuselage != "neumann")
    bad_option("--fuselage", "one of none | direct | neumann", "'" + o.fuselage + "'");
  if (o.points.empty() != o.inflow_out.empty())
    throw InputError(fmt::format("rotorsim rotor: {}: expected together with {}, got it alone",
                                 o.points.empty() ? "--inflow-out" : "--points", o.points.empty() ? "--points" : "--inflow-out"));
  if (o.loads_out.empty() != o.stations.empty())
    throw InputError(fmt::format("rotorsim rotor: {}: expected together with {}, got it alone",
                                 o.loads_out.empty() ? "--stations" : "--loads-out", o.loads_out.empty() ? "--loads-out" : "--stations"));
  if (!o.plot.empty() && o.loads_out.empty() && o.inflow_out.empty())
    throw InputError("rotorsim rotor: --plot: expected with --loads-out or --inflow-out (what it plots), got neither");
  analysis::MarchOptions march;
  if (!o.min_revolutions.empty()) march.min_revolutions = static_cast<int>(parse_number("--min-revolutions", o.min_revolutions, {2, 1000}));
  if (!o.max_revolutions.empty()) march.max_revolutions = static_cast<int>(parse_number("--max-revolutions", o.max_revolutions, {1, 1000}));
  if (!o.averaging_revolutions.empty())
    march.averaging_revolutions = static_cast<int>(parse_number("--averaging-revolutions", o.averaging_revolutions, {1, 100}));
  if (!o.tolerance_deg.empty())
    march.periodicity_tolerance_rad = deg_to_rad(parse_number("--periodicity-tolerance-deg", o.tolerance_deg, {0.0, 10.0, true, true}));
  for (const auto& [name, text] : {std::pair{"--min-revolutions", o.min_revolutions}, {"--max-revolutions", o.max_revolutions},
                                   {"--averaging-revolutions", o.averaging_revolutions}})
    if (!text.empty() && std::floor(std::strtod(text.c_str(), nullptr)) != std::strtod(text.c_str(), nullptr))
      bad_option(name, "an integer", "'" + text + "'");
  if (march.min_revolutions > march.max_revolutions)
    throw InputError(fmt::format("rotorsim rotor: --min-revolutions: expected at most --max-revolutions = {}, got {}",
                                 march.max_revolutions, march.min_revolutions));
  [[maybe_unused]] int max_iterations = 30;
  if (!o.max_iterations.empty()) max_iterations = static_cast<int>(parse_number("--max-iterations", o.max_iterations, {1, 200}));

  if (o.states != 0 && o.states != 15 && o.states != 33 && o.states != 47 && o.states != 62 && o.states != 96)
    bad_option("--states", "a Peters-He preset 15, 33, 47, 62 or 96", std::to_string(o.states));

  // 2. The configuration and what depends on it.
  const config::RotorConfig cfg = config::load_rotor_config(o.config);
  double omega = 0.0;
  if (!o.omega.empty()) {
    omega = parse_number("--omega-rad-s", o.omega, {0.0, 1e4, true, true}, "rad/s");
    const double tip = 340.0 / cfg.main_rotor.radius_m;
    if (!(omega > 0.0) || !(omega < tip))
      bad_option("--omega-rad-s", fmt::format("a rotor speed in (0, {:g}) rad/s (tip speed below 340 m/s at R = {:g} m)", tip,
                                              cfg.main_rotor.radius_m),
                 fmt::format("{:g}", omega));
  }
  rotor::RotorOptions options = config::wind_tunnel_rotor_options(cfg, o.states, omega);
  const double WR = options.omega_rad_s * options.radius_m;
  std::vector<double> stations_m;
  if (!o.loads_out.empty()) {
    const double lo = options.root_offset_m / options.radius_m;
    for (const double s : parse_list("--stations", o.stations, 0, {-1e9, 1e9}, "", "r1,r2,... in r/R")) {
      if (!(s >= lo && s <= 1.0))
        bad_option("--stations", fmt::format("stations on the blade, r/R in [{:g}, 1] (root offset {:g} m to the tip {:g} m)", lo,
                                             options.root_offset_m, options.radius_m),
                   fmt::format("{:g}", s));
      stations_m.push_back(s * options.radius_m);
    }
  }
  std::vector<DiscPoint> points;
  if (!o.points.empty()) points = read_points(o.points);
  if (o.fuselage != "none" && !cfg.fuselage_mesh)
    bad_option("--fuselage", fmt::format("none for a configuration without a fuselage_mesh: section ({})", o.config),
               "'" + o.fuselage + "'");

  // Wind-tunnel condition (speed from --mu at this rotor speed, or given).
  analysis::WindTunnelCondition condition;
  condition.shaft_alpha_rad = shaft_alpha_rad;
  if (have_speed) condition.speed_m_s = speed_in;
  else if (have_mu) condition.speed_m_s = mu_in * WR / std::cos(shaft_alpha_rad);  // mu = V cos(alpha_s) / (Omega R)
  if (condition.speed_m_s > 0.6 * options.speed_of_sound_m_s)
    bad_option(have_mu ? "--mu" : "--speed-m-s",
               fmt::format("a tunnel speed below 0.6 of the speed of sound ({:g} m/s)", 0.6 * options.speed_of_sound_m_s),
               fmt::format("{:g} m/s", condition.speed_m_s));

  // 3. Fuselage, model, state.
  config::RotorFuselageFlow fus;
  std::shared_ptr<const panel::RotorPlaneOperator> points_op;
  if (o.fuselage != "none") {
    fmt::print(stderr, "rotorsim rotor: building the {} fuselage-flow operator ({})...\n", o.fuselage, cfg.fuselage_mesh->mesh_path);
    // The points' own radii as a second grid (same body, hub, shaft, skew table): lookups at exact radii.
    std::vector<double> radii;
    for (const auto& p : points) radii.push_back(std::max(p.r_over_R, 1e-6) * options.radius_m);
    std::sort(radii.begin(), radii.end());
    radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
    fus = config::build_wind_tunnel_fuselage(cfg, options, o.fuselage, radii);
    points_op = fus.points_op;
    fmt::print(stderr, "rotorsim rotor: {} panels\n", fus.n_panels);
  }
  options.fuselage = fus.op;  // null: the isolated rotor (rotor_step does the per-element lookup itself)
  const rotor::RotorModel model(options);
  rotor::RotorState state = make_rotor_state(model);
  rotor::RotorWorkspace ws(model);

  RunSummary sum;
  sum.config = o.config;
  sum.name = cfg.name;
  sum.fuselage = o.fuselage;
  sum.states = model.peters_he ? model.peters_he->set.total() : 0;
  sum.steps_per_frame = model.options().steps_per_frame;
  sum.dt_s = model.options().dt_s;
  sum.speed_m_s = condition.speed_m_s;
  sum.shaft_alpha_rad = shaft_alpha_rad;
  sum.mu = analysis::advance_ratio(model, condition);
  sum.omega_rad_s = options.omega_rad_s;
  sum.radius_m = options.radius_m;
  sum.lambda_freestream = analysis::freestream_inflow_ratio(model, condition);

  // 4. Trim (or prescribed controls), then the march with the observers at the final controls.
  if (trim) {
    analysis::RotorTrimTarget target;
    target.thrust_coefficient = target_ct;
    if (target_kind == "hub_moments_N_m") {
      // The trim's moment targets are coefficients M / (rho pi R^2 (Omega R)^2 R), roll and pitch in the body's
      // sense (rotor_march.hpp), as --trim-moments.
      const double q = analysis::hub_moment_reference_N_m(options);
      target.kind = analysis::MomentTarget::HubMoments;
      target.first = target_first / q;
      target.second = target_second / q;
    } else {
      target.kind = analysis::MomentTarget::Flapping;
      target.first = deg_to_rad(target_first);
      target.second = deg_to_rad(target_second);
    }
    analysis::RotorTrimOptions to;
    to.march = march;
    to.max_iterations = max_iterations;
    // First guess: blade-element hover collective (rotor_trim.hpp).
    const analysis::RotorControls guess = analysis::hover_collective_guess(options, target_ct, cfg.main_rotor.lift_slope_per_rad);
    fmt::print(stderr, "rotorsim rotor: trimming to C_T = {} ({} {:g}, {:g}), at most {} iterations of up to {} revolutions...\n",
               target_ct, target_kind, target_first, target_second, max_iterations, march.max_revolutions);
    const analysis::RotorTrimResult tr = analysis::trim_rotor(model, condition, target, to, guess, state, ws);
    sum.trimmed = true;
    sum.converged = tr.converged;
    sum.iterations = tr.iterations;
    sum.residual_evaluations = tr.residual_evaluations;
    sum.residual = tr.residual;
    controls = tr.controls;
    fmt::print(stderr, "rotorsim rotor: trim {} after {} iterations, residuals {:.3e}, {:.3e}, {:.3e}\n",
               tr.converged ? "converged" : "did NOT converge", tr.iterations, tr.residual(0), tr.residual(1), tr.residual(2));
  }
  sum.mode = trim ? "trim" : "prescribed";
  sum.target_ct = target_ct;
  sum.target_kind = target_kind;
  sum.target_first = target_first;
  sum.target_second = target_second;
  sum.controls = controls;
  const rotor::RotorInputs inputs = analysis::wind_tunnel_inputs(condition, controls);
  std::unique_ptr<PointsObserver> pobs;
  std::unique_ptr<analysis::BladeLoadRecorder> lobs;
  Observers obs;
  if (!points.empty()) {
    pobs = std::make_unique<PointsObserver>(model, points, points_op.get(), sum.lambda_freestream);
    obs.points = pobs.get();
  }
  if (!stations_m.empty()) {
    lobs = std::make_unique<analysis::BladeLoadRecorder>(model, stations_m);
    obs.loads = lobs.get();
  }
  fmt::print(stderr, "rotorsim rotor: marching to 1P-periodic ({} to {} revolutions, tolerance {:g} deg)...\n", march.min_revolutions,
             march.max_revolutions, rad_to_deg(march.periodicity_tolerance_rad));
  sum.march = analysis::march_to_periodic(model, inputs, march, state, ws, &obs);
  if (!std::isfinite(sum.march.averages.thrust_N))
    throw DivergenceError("rotorsim rotor: the rotor diverged (non-finite hub loads)");

  if (o.json) print_json(sum);
  else print_summary(sum);
  if (pobs) {
    write_points(o.inflow_out, *pobs);
    fmt::print(stderr, "rotorsim rotor: wrote {} ({} points, averaged over {} frames)\n", o.inflow_out, points.size(), pobs->frames());
  }
  if (lobs) {
    write_blade_loads(o.loads_out, "rotorsim rotor: --loads-out", *lobs, fit_blade_loads(*lobs, "rotorsim rotor: --loads-out"),
                      options.radius_m);
    fmt::print(stderr, "rotorsim rotor: wrote {} and {} (blade moments at the stations)\n", o.loads_out,
               harmonics_path(o.loads_out));
  }
  if (!o.plot.empty()) {
    const bool loads = !o.loads_out.empty();
    if (run_python_tool("plot_rotor.py", {loads ? "loads" : "inflow", loads ? o.loads_out : o.inflow_out, o.plot}) != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print(stderr, "rotorsim rotor: wrote {}\n", o.plot);
  }
  if (sum.trimmed && !sum.converged)
    throw InputError(fmt::format(
        "rotorsim rotor: --trim-ct {}: the trim did not converge in {} iterations (target unreachable, e.g. thrust beyond "
        "stall?): residuals {:.3e}, {:.3e}, {:.3e}; last iterate theta0 = {:.4f} deg, theta1s = {:.4f} deg, theta1c = {:.4f} deg",
        target_ct, sum.iterations, sum.residual(0), sum.residual(1), sum.residual(2), rad_to_deg(controls.theta0_rad),
        rad_to_deg(controls.theta1s_rad), rad_to_deg(controls.theta1c_rad)));
  if (!sum.march.periodic)
    throw InputError(fmt::format("rotorsim rotor: the march did not reach 1P periodicity in {} revolutions: periodicity error "
                                 "{:.3e} deg above the tolerance {:g} deg (raise --max-revolutions or the tolerance)",
                                 sum.march.revolutions, rad_to_deg(sum.march.periodicity_error_rad),
                                 rad_to_deg(march.periodicity_tolerance_rad)));
  set_exit_code(kExitOk);
}

const CommandRegistration kRotor{"rotor", 45, [](CLI::App& app) {
  auto o = std::make_shared<RotorCliOptions>();
  auto* c = app.add_subcommand("rotor", "Isolated elastic rotor in a wind tunnel: prescribed controls or trim; hub loads, "
                                        "flapping, inflow at disc points, blade moments (docs/rotor_cli.md)");
  c->add_option("--config", o->config, "Rotor or aircraft YAML (e.g. config/model_rotor_robin.yaml, config/bo105.yaml)")->required();
  c->add_option("--mu", o->mu, "Advance ratio V cos(alpha_s)/(Omega R), in [0, 1] (default 0: hover)");
  c->add_option("--speed-m-s", o->speed, "Tunnel speed in m/s, [0, 300] (instead of --mu)");
  c->add_option("--shaft-alpha-deg", o->shaft_alpha_deg, "Shaft angle alpha_s in deg, nose-up (aft tilt) positive, (-90, 90)")->required();
  c->add_option("--omega-rad-s", o->omega, "Rotor speed in rad/s (default the config's; the modes are solved at it)");
  c->add_option("--trim-ct", o->trim_ct, "Trim to this thrust coefficient T/(rho pi R^2 (Omega R)^2), (0, 0.03)");
  c->add_option("--trim-moments", o->trim_moments, "With --trim-ct: hub roll,pitch moments MX,MY in N m (body axes: roll right-down +, pitch nose-up +)");
  c->add_option("--trim-flapping", o->trim_flapping, "With --trim-ct: first-harmonic flapping B1C,B1S in deg (default 0,0)");
  c->add_option("--controls-deg", o->controls_deg, "Prescribed root pitch T0,T1S,T1C in deg (instead of --trim-ct), each in [-40, 40]");
  c->add_option("--fuselage", o->fuselage, "none | direct | neumann: the config's fuselage_mesh under the rotor (default none)");
  c->add_option("--states", o->states, "Peters-He preset 15, 33, 47, 62 or 96 (default the config's)")
      ->check(one_of({15, 33, 47, 62, 96}, "a Peters-He preset 15, 33, 47, 62 or 96"));
  c->add_option("--points", o->points, "CSV of disc points, header r_over_R,psi_deg (0 <= r/R <= 1.2; psi from downstream, with rotation)");
  c->add_option("--inflow-out", o->inflow_out, "With --points: CSV of the time-averaged normal-flow ratios (over Omega R, down +) "
                                               "lambda_wake, lambda_fuselage, lambda_induced, lambda_freestream, lambda_total and their *_std");
  c->add_option("--loads-out", o->loads_out, std::string("With --stations: CSV of flap, lag and torsion moments (N m) vs azimuth over one "
                                             "revolution with their vibratory part (k = m N_b) and the sum over the blades of the flap moment, and "
                                             "F_harmonics.csv with 0P..8P amplitude and phase"));
  c->add_option("--stations", o->stations, "Radial stations r1,r2,... in r/R on the blade (root offset to tip)");
  c->add_flag("--json", o->json, "Write the results as one JSON document on stdout (instead of the summary)");
  c->add_option("--plot", o->plot, "Also write a PNG (tools/plot_rotor.py): the loads of --loads-out, else the inflow of --inflow-out");
  c->add_option("--min-revolutions", o->min_revolutions, "March: at least this many revolutions before the periodicity test (default 4)");
  c->add_option("--max-revolutions", o->max_revolutions, "March: at most this many revolutions (default 80)");
  c->add_option("--averaging-revolutions", o->averaging_revolutions, "March: revolutions averaged after periodicity (default 2)");
  c->add_option("--periodicity-tolerance-deg", o->tolerance_deg, "March: 1P periodicity tolerance on the multi-blade coordinates in deg (default 0.0057 = 1e-4 rad)");
  c->add_option("--max-iterations", o->max_iterations, "Trim: at most this many iterations (default 30)");
  c->callback([o] { run_rotor(*o); });
}};

}  // namespace
}  // namespace rotorsim::cli
