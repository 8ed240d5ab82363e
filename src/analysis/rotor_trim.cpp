// The isolated-rotor trim through KINSOL (analysis/rotor_trim.hpp).
#include "rotorsim/analysis/rotor_trim.hpp"

#include "kinsol_newton.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>
#include <sstream>
#include <string>

namespace rotorsim::analysis {
namespace {

std::string number(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

// Unknowns in KINSOL's order: theta0, theta1s, theta1c (rad).
RotorControls controls_from(const double* u) { return {u[0], u[2], u[1]}; }

// The trim as a Newton problem (kinsol_newton.hpp): a residual evaluation marches from the current state.
struct RotorTrimProblem final : detail::NewtonProblem {
  const rotor::RotorModel* model = nullptr;
  WindTunnelCondition condition;
  RotorTrimTarget target;
  const RotorTrimOptions* options = nullptr;
  rotor::RotorState* state = nullptr;
  rotor::RotorWorkspace* ws = nullptr;
  int evaluations = 0;
  long frames = 0;
  MarchResult last_march;  // of the last trial evaluation
  std::optional<rotor::RotorState> saved[2];  // RotorState has no default

  RotorTrimProblem() { subject = "rotor"; }
  void save_state(int slot) override { saved[slot] = *state; }
  void restore_state(int slot) override { *state = *saved[slot]; }

  // March from the current state with the controls u. Stop when the evaluation budget is spent (the failure is
  // recorded). Throws DivergenceError (the state then restored).
  detail::Evaluation evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& residual, bool trial) override {
    if (evaluations >= options->max_residual_evaluations) {
      failure = "the budget of " + std::to_string(options->max_residual_evaluations) +
                " residual evaluations (marches) was spent";
      return detail::Evaluation::Stop;
    }
    ++evaluations;
    const rotor::RotorInputs in = wind_tunnel_inputs(condition, controls_from(u.data()));
    const rotor::RotorState before = *state;  // restored if the rotor diverges at these controls
    MarchResult march;
    try {
      march = march_to_periodic(*model, in, options->march, *state, *ws);
    } catch (const DivergenceError&) {
      *state = before;
      throw;
    }
    frames += march.frames;
    residual = trim_residual(march.averages, target, *options);
    if (trial) last_march = march;
    return detail::Evaluation::Done;
  }
};

void check_trim_input(const rotor::RotorModel& m, const WindTunnelCondition& cond, const RotorTrimTarget& t,
                      const RotorTrimOptions& o, const RotorControls& g) {
  const auto need = [](bool ok, const std::string& field, double value, const std::string& range) {
    if (!ok) throw InputError("rotor trim: " + field + ": expected " + range + ", got " + number(value));
  };
  check_condition(cond);
  check_march_options(o.march);
  need(std::isfinite(t.thrust_coefficient) && t.thrust_coefficient > 0.0 && t.thrust_coefficient < 1.0,
       "target.thrust_coefficient", t.thrust_coefficient, "a finite C_T in (0, 1)");
  const double flap_limit = 0.5 * math::kPi;
  if (t.kind == MomentTarget::Flapping) {
    need(std::isfinite(t.first) && std::abs(t.first) < flap_limit, "target.first (beta1c, rad)", t.first,
         "a finite angle, |beta1c| < 90 deg");
    need(std::isfinite(t.second) && std::abs(t.second) < flap_limit, "target.second (beta1s, rad)", t.second,
         "a finite angle, |beta1s| < 90 deg");
    need(m.modal.count[0] > 0, "target.kind = Flapping with modes_per_dof[flap]", m.modal.count[0],
         "flap modes (a rigid blade does not flap: trim hub moments instead)");
  } else {
    need(std::isfinite(t.first), "target.first (roll moment coefficient)", t.first, "a finite number");
    need(std::isfinite(t.second), "target.second (pitch moment coefficient)", t.second, "a finite number");
  }
  need(o.max_iterations >= 1 && o.max_iterations <= 1000, "max_iterations", o.max_iterations, "an integer in [1, 1000]");
  need(std::isfinite(o.relative_tolerance) && o.relative_tolerance > 0.0 && o.relative_tolerance < 1.0,
       "relative_tolerance", o.relative_tolerance, "a finite number in (0, 1)");
  need(o.max_residual_evaluations >= 1 && o.max_residual_evaluations <= 100000, "max_residual_evaluations",
       o.max_residual_evaluations, "an integer in [1, 100000]");
  need(std::isfinite(o.jacobian_step_rad) && o.jacobian_step_rad > 0.0 && o.jacobian_step_rad < 0.2,
       "jacobian_step_rad", o.jacobian_step_rad, "a finite angle in (0, 0.2) rad");
  need(std::isfinite(o.max_step_rad) && o.max_step_rad > 0.0, "max_step_rad", o.max_step_rad, "a finite angle > 0 (rad)");
  need(o.max_setup_calls >= 1, "max_setup_calls", o.max_setup_calls, "an integer >= 1");
  need(std::isfinite(o.moment_reference) && o.moment_reference >= 0.0, "moment_reference", o.moment_reference,
       "a finite number >= 0 (0: the thrust coefficient target)");
  need(std::isfinite(o.flapping_reference_rad) && o.flapping_reference_rad > 0.0, "flapping_reference_rad",
       o.flapping_reference_rad, "a finite angle > 0 (rad)");
  need(std::isfinite(g.theta0_rad), "initial_guess.theta0_rad", g.theta0_rad, "a finite angle");
  need(std::isfinite(g.theta1c_rad), "initial_guess.theta1c_rad", g.theta1c_rad, "a finite angle");
  need(std::isfinite(g.theta1s_rad), "initial_guess.theta1s_rad", g.theta1s_rad, "a finite angle");
  const rotor::HubGeometry& hub = m.options().hub;
  need(hub.shaft_tilt_forward_rad == 0.0, "model hub.shaft_tilt_forward_rad", hub.shaft_tilt_forward_rad,
       "0 for the wind-tunnel rotor (the shaft angle is the condition's; see wind_tunnel_options)");
  need(hub.psi_w_rad == 0.0, "model hub.psi_w_rad", hub.psi_w_rad, "0 for the wind-tunnel rotor (wind_tunnel_options)");
}

std::string deg(double rad) { return number(math::rad_to_deg(rad), 5) + " deg"; }

}  // namespace

Eigen::Vector3d trim_residual(const RevolutionAverages& a, const RotorTrimTarget& t, const RotorTrimOptions& o) {
  Eigen::Vector3d r;
  r(0) = (a.thrust_coefficient - t.thrust_coefficient) / t.thrust_coefficient;
  if (t.kind == MomentTarget::HubMoments) {
    const double ref = o.moment_reference > 0.0 ? o.moment_reference : t.thrust_coefficient;
    r(1) = (a.roll_moment_coefficient - t.first) / std::max(std::abs(t.first), ref);
    r(2) = (a.pitch_moment_coefficient - t.second) / std::max(std::abs(t.second), ref);
  } else {
    r(1) = (a.flap.cos1 - t.first) / std::max(std::abs(t.first), o.flapping_reference_rad);
    r(2) = (a.flap.sin1 - t.second) / std::max(std::abs(t.second), o.flapping_reference_rad);
  }
  return r;
}

RotorTrimResult trim_rotor(const rotor::RotorModel& model, const WindTunnelCondition& condition,
                           const RotorTrimTarget& target, const RotorTrimOptions& options,
                           const RotorControls& initial_guess, rotor::RotorState& state, rotor::RotorWorkspace& ws) {
  check_trim_input(model, condition, target, options, initial_guess);
  RotorTrimProblem c;
  c.model = &model;
  c.condition = condition;
  c.target = target;
  c.options = &options;
  c.state = &state;
  c.ws = &ws;

  detail::NewtonSettings settings;
  // The unknowns theta0, theta1s, theta1c; the largest Newton step max_step_rad (kinsol_newton.hpp).
  settings.unknown_scale = Eigen::Vector3d::Constant(1.0 / options.max_step_rad);
  settings.jacobian_step = Eigen::Vector3d::Constant(options.jacobian_step_rad);
  // The solver aims at half the tolerance: a second evaluation (the caller's check, another march) differs by
  // the revolution-to-revolution scatter of the discrete rotor (rotor_march.hpp; measured up to 1.5e-4 of C_T
  // at mu = 0.3), and stopping just under the tolerance left the hover trim's second march at 8.6e-4.
  settings.function_norm_tolerance = 0.5 * options.relative_tolerance;
  settings.max_iterations = options.max_iterations;
  settings.max_setup_calls = options.max_setup_calls;
  const Eigen::Vector3d u0(initial_guess.theta0_rad, initial_guess.theta1s_rad, initial_guess.theta1c_rad);
  const detail::NewtonOutcome o = detail::kinsol_newton(c, u0, settings);

  RotorTrimResult r;
  r.iterations = static_cast<int>(o.iterations);
  const std::string& reason = o.reason;
  r.residual_evaluations = c.evaluations;
  r.frames = c.frames;
  if (o.have_last) {
    r.controls = controls_from(o.last_u.data());
    r.residual = o.last_f;
    r.march = c.last_march;
  } else {
    r.controls = initial_guess;
    r.residual.setConstant(std::nan(""));
  }
  // Converged: the returned controls' residual meets the tolerance and their march was periodic, whatever
  // KINSOL's flag (it may stop short of its own half-tolerance target, e.g. in a line search at the scatter).
  r.converged = o.have_last && r.residual.cwiseAbs().maxCoeff() < options.relative_tolerance && r.march.periodic;
  if (r.converged) return r;

  std::ostringstream m;
  m << "rotor trim: target not reached: C_T = " << number(target.thrust_coefficient) << ", ";
  if (target.kind == MomentTarget::Flapping)
    m << "flapping beta1c = " << deg(target.first) << ", beta1s = " << deg(target.second);
  else
    m << "hub moment coefficients roll = " << number(target.first) << ", pitch = " << number(target.second);
  m << " at V = " << number(condition.speed_m_s) << " m/s (mu = " << number(advance_ratio(model, condition), 4)
    << "), alpha_s = " << deg(condition.shaft_alpha_rad) << ". ";
  if (o.have_last) {
    m << "Last iterate theta0 = " << deg(r.controls.theta0_rad) << ", theta1s = " << deg(r.controls.theta1s_rad)
      << ", theta1c = " << deg(r.controls.theta1c_rad) << "; residuals (fractions of the targets, rotor_trim.hpp) ["
      << number(r.residual(0), 4) << ", " << number(r.residual(1), 4) << ", " << number(r.residual(2), 4)
      << "] (tolerance " << number(options.relative_tolerance) << "); C_T = " << number(r.march.averages.thrust_coefficient)
      << "; periodicity error " << number(r.march.periodicity_error_rad, 3) << " rad (tolerance "
      << number(options.march.periodicity_tolerance_rad, 3) << (r.march.periodic ? ", periodic" : ", NOT periodic")
      << " after " << r.march.revolutions << " revolutions). ";
  } else {
    m << "No residual could be evaluated from the initial guess theta0 = " << deg(initial_guess.theta0_rad)
      << ", theta1s = " << deg(initial_guess.theta1s_rad) << ", theta1c = " << deg(initial_guess.theta1c_rad) << ". ";
  }
  m << "Solver: " << reason << " after " << r.iterations << " iterations and " << r.residual_evaluations
    << " marches";
  if (c.diverged > 0) m << " (" << c.diverged << " trial controls diverged)";
  if (!o.kinsol_message.empty()) m << "; KINSOL: " << o.kinsol_message;
  throw InputError(m.str());
}

RotorControls hover_collective_guess(const rotor::RotorOptions& options, double thrust_coefficient, double lift_slope_per_rad) {
  const double sigma = options.n_blades * options.chord_m / (math::kPi * options.radius_m);
  RotorControls guess;
  guess.theta0_rad = 6.0 * thrust_coefficient / (sigma * lift_slope_per_rad) + 1.5 * std::sqrt(thrust_coefficient / 2.0);
  return guess;
}

double hub_moment_reference_N_m(const rotor::RotorOptions& options) {
  const double WR = options.omega_rad_s * options.radius_m;
  return options.density_kg_m3 * math::kPi * options.radius_m * options.radius_m * WR * WR * options.radius_m;
}

}  // namespace rotorsim::analysis
