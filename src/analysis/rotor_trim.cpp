// The isolated-rotor trim through KINSOL (analysis/rotor_trim.hpp).
#include "rotorsim/analysis/rotor_trim.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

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

// Everything a KINSOL callback needs (the C callbacks see it through user_data). Exceptions never cross
// KINSOL: a callback stores the failure here and returns an error code.
struct TrimContext {
  const rotor::RotorModel* model = nullptr;
  WindTunnelCondition condition;
  RotorTrimTarget target;
  const RotorTrimOptions* options = nullptr;
  rotor::RotorState* state = nullptr;
  rotor::RotorWorkspace* ws = nullptr;
  int evaluations = 0;
  long frames = 0;
  // The last successful evaluation: its controls, residual and march.
  bool have_last = false;
  Eigen::Vector3d last_u = Eigen::Vector3d::Zero(), last_residual = Eigen::Vector3d::Zero();
  MarchResult last_march;
  std::string failure;     // why a callback stopped KINSOL (empty: none)
  std::string kinsol_message;
  int diverged = 0;        // trial controls at which the rotor diverged (recoverable for KINSOL)
};

// One residual evaluation: march from the current state with the controls u. Returns false when the
// evaluation budget is spent (the failure is recorded). Throws DivergenceError (state then restored).
bool evaluate(TrimContext& c, const double* u, Eigen::Vector3d& residual, MarchResult& march) {
  if (c.evaluations >= c.options->max_residual_evaluations) {
    c.failure = "the budget of " + std::to_string(c.options->max_residual_evaluations) +
                " residual evaluations (marches) was spent";
    return false;
  }
  ++c.evaluations;
  const rotor::RotorInputs in = wind_tunnel_inputs(c.condition, controls_from(u));
  const rotor::RotorState saved = *c.state;  // restored if the rotor diverges at these controls
  try {
    march = march_to_periodic(*c.model, in, c.options->march, *c.state, *c.ws);
  } catch (const DivergenceError&) {
    *c.state = saved;
    throw;
  }
  c.frames += march.frames;
  residual = trim_residual(march.averages, c.target, *c.options);
  return true;
}

int residual_function(N_Vector uu, N_Vector fval, void* user_data) {
  auto& c = *static_cast<TrimContext*>(user_data);
  const double* u = N_VGetArrayPointer(uu);
  double* f = N_VGetArrayPointer(fval);
  try {
    Eigen::Vector3d r;
    MarchResult march;
    if (!evaluate(c, u, r, march)) return -1;
    for (int i = 0; i < 3; ++i) f[i] = r(i);
    c.have_last = true;
    c.last_u = Eigen::Vector3d(u[0], u[1], u[2]);
    c.last_residual = r;
    c.last_march = march;
    return 0;
  } catch (const DivergenceError&) {
    ++c.diverged;
    return 1;  // recoverable: KINSOL may shorten the step
  } catch (const std::exception& e) {
    c.failure = e.what();
    return -1;
  }
}

// Forward differences, every column marched from the state of the current iterate (copied, restored). The
// base point is the last evaluation when it was at u (KINSOL evaluates the iterate before it asks for the
// Jacobian; marching it again, even when it was not periodic, bought nothing but 80 revolutions), else it is
// marched again from that state. The state is left at the base's end.
int jacobian(N_Vector uu, N_Vector, SUNMatrix J, void* user_data, N_Vector, N_Vector) {
  auto& c = *static_cast<TrimContext*>(user_data);
  const double* u = N_VGetArrayPointer(uu);
  const rotor::RotorState start = *c.state;
  const double h = c.options->jacobian_step_rad;
  try {
    Eigen::Vector3d f0;
    if (c.have_last && c.last_u == Eigen::Vector3d(u[0], u[1], u[2])) {
      f0 = c.last_residual;  // KINSOL's last evaluation was at u, from the state it left: no second march
    } else {
      MarchResult base_march;
      if (!evaluate(c, u, f0, base_march)) return -1;
    }
    const rotor::RotorState base_end = *c.state;
    for (int j = 0; j < 3; ++j) {
      double up[3] = {u[0], u[1], u[2]};
      up[j] += h;
      Eigen::Vector3d r;
      MarchResult march;
      *c.state = start;
      if (!evaluate(c, up, r, march)) {
        *c.state = base_end;
        return -1;
      }
      for (int i = 0; i < 3; ++i) SM_ELEMENT_D(J, i, j) = (r(i) - f0(i)) / h;
    }
    *c.state = base_end;
    return 0;
  } catch (const DivergenceError& e) {
    *c.state = start;
    c.failure = std::string("the rotor diverged in a Jacobian column: ") + e.what();
    return -1;
  } catch (const std::exception& e) {
    *c.state = start;
    c.failure = e.what();
    return -1;
  }
}

void error_handler(int, const char*, const char*, char* msg, void* user_data) {
  static_cast<TrimContext*>(user_data)->kinsol_message = msg != nullptr ? msg : "";
}

std::string kinsol_reason(int flag) {
  switch (flag) {
    case KIN_SUCCESS: return "converged";
    case KIN_INITIAL_GUESS_OK: return "the initial guess satisfies the tolerance";
    case KIN_STEP_LT_STPTOL: return "the Newton step became smaller than the step tolerance (stalled)";
    case KIN_LINESEARCH_NONCONV: return "the line search could not reduce the residual";
    case KIN_MAXITER_REACHED: return "the maximum number of iterations was reached";
    case KIN_MXNEWT_5X_EXCEEDED: return "five consecutive steps at the maximum Newton step (no solution nearby)";
    case KIN_LINESEARCH_BCFAIL: return "the line search's beta condition failed repeatedly";
    case KIN_LINSOLV_NO_RECOVERY: return "the linear solve failed (singular Jacobian?)";
    case KIN_LSETUP_FAIL: return "the Jacobian could not be formed";
    case KIN_LSOLVE_FAIL: return "the linear solve failed (singular Jacobian?)";
    case KIN_SYSFUNC_FAIL: return "a residual evaluation failed";
    case KIN_FIRST_SYSFUNC_ERR: return "the rotor diverged at the initial guess";
    case KIN_REPTD_SYSFUNC_ERR: return "the rotor diverged repeatedly at the trial controls";
    default: return "KINSOL flag " + std::to_string(flag);
  }
}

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

// RAII for the SUNDIALS objects.
struct Kinsol {
  SUNContext context = nullptr;
  N_Vector u = nullptr, uscale = nullptr, fscale = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  Kinsol() {
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("rotor trim: SUNContext_Create failed");
    u = N_VNew_Serial(3, context);
    uscale = N_VNew_Serial(3, context);
    fscale = N_VNew_Serial(3, context);
    J = SUNDenseMatrix(3, 3, context);
    solver = SUNLinSol_Dense(u, J, context);
    memory = KINCreate(context);
    if (u == nullptr || uscale == nullptr || fscale == nullptr || J == nullptr || solver == nullptr || memory == nullptr)
      throw std::runtime_error("rotor trim: KINSOL set-up failed (out of memory)");
  }
  ~Kinsol() {
    if (memory != nullptr) KINFree(&memory);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (J != nullptr) SUNMatDestroy(J);
    if (fscale != nullptr) N_VDestroy(fscale);
    if (uscale != nullptr) N_VDestroy(uscale);
    if (u != nullptr) N_VDestroy(u);
    if (context != nullptr) SUNContext_Free(&context);
  }
  Kinsol(const Kinsol&) = delete;
  Kinsol& operator=(const Kinsol&) = delete;
};

void ok(int flag, const char* what) {
  if (flag != KIN_SUCCESS) throw std::runtime_error(std::string("rotor trim: ") + what + " failed, flag " + std::to_string(flag));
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
  TrimContext c;
  c.model = &model;
  c.condition = condition;
  c.target = target;
  c.options = &options;
  c.state = &state;
  c.ws = &ws;

  Kinsol k;
  double* u = N_VGetArrayPointer(k.u);
  u[0] = initial_guess.theta0_rad;
  u[1] = initial_guess.theta1s_rad;
  u[2] = initial_guess.theta1c_rad;
  // The residuals are scaled already (fscale 1). The unknowns are scaled by 1 / max_step_rad so that KINSOL's
  // largest Newton step, 1 in scaled units (its floor: KINSOL raises any smaller mxnewtstep to 1), is max_step_rad.
  N_VConst(1.0, k.fscale);
  N_VConst(1.0 / options.max_step_rad, k.uscale);
  ok(KINInit(k.memory, residual_function, k.u), "KINInit");
  ok(KINSetUserData(k.memory, &c), "KINSetUserData");
  ok(KINSetErrHandlerFn(k.memory, error_handler, &c), "KINSetErrHandlerFn");  // physics never prints
  ok(KINSetPrintLevel(k.memory, 0), "KINSetPrintLevel");
  // The solver aims at half the tolerance: a second evaluation (the caller's check, another march) differs by
  // the revolution-to-revolution scatter of the discrete rotor (rotor_march.hpp; measured up to 1.5e-4 of C_T
  // at mu = 0.3), and stopping just under the tolerance left the hover trim's second march at 8.6e-4.
  ok(KINSetFuncNormTol(k.memory, 0.5 * options.relative_tolerance), "KINSetFuncNormTol");
  ok(KINSetScaledStepTol(k.memory, 1e-9), "KINSetScaledStepTol");
  ok(KINSetNumMaxIters(k.memory, options.max_iterations), "KINSetNumMaxIters");
  ok(KINSetMaxSetupCalls(k.memory, options.max_setup_calls), "KINSetMaxSetupCalls");
  ok(KINSetMaxNewtonStep(k.memory, 1.0), "KINSetMaxNewtonStep");
  ok(KINSetLinearSolver(k.memory, k.solver, k.J), "KINSetLinearSolver");
  ok(KINSetJacFn(k.memory, jacobian), "KINSetJacFn");
  const int flag = KINSol(k.memory, k.u, KIN_LINESEARCH, k.uscale, k.fscale);
  long iterations = 0;
  KINGetNumNonlinSolvIters(k.memory, &iterations);

  RotorTrimResult r;
  r.iterations = static_cast<int>(iterations);
  // The returned controls' own evaluation (normally the last one KINSOL made); one more march if not.
  const Eigen::Vector3d u_final(u[0], u[1], u[2]);
  std::string reason = kinsol_reason(flag);
  if (!c.failure.empty()) reason += ": " + c.failure;
  if (c.have_last && c.last_u != u_final && c.evaluations < options.max_residual_evaluations) {
    try {
      Eigen::Vector3d res;
      MarchResult march;
      if (evaluate(c, u, res, march)) {
        c.last_u = u_final;
        c.last_residual = res;
        c.last_march = march;
      }
    } catch (const DivergenceError& e) {
      reason += std::string("; the rotor diverged at the returned controls: ") + e.what();
    }
  }
  r.residual_evaluations = c.evaluations;
  r.frames = c.frames;
  if (c.have_last) {
    r.controls = controls_from(c.last_u.data());
    r.residual = c.last_residual;
    r.march = c.last_march;
  } else {
    r.controls = initial_guess;
    r.residual.setConstant(std::nan(""));
  }
  // Converged: the returned controls' residual meets the tolerance and their march was periodic, whatever
  // KINSOL's flag (it may stop short of its own half-tolerance target, e.g. in a line search at the scatter).
  r.converged = c.have_last && r.residual.cwiseAbs().maxCoeff() < options.relative_tolerance && r.march.periodic;
  if (r.converged) return r;

  std::ostringstream m;
  m << "rotor trim: target not reached: C_T = " << number(target.thrust_coefficient) << ", ";
  if (target.kind == MomentTarget::Flapping)
    m << "flapping beta1c = " << deg(target.first) << ", beta1s = " << deg(target.second);
  else
    m << "hub moment coefficients roll = " << number(target.first) << ", pitch = " << number(target.second);
  m << " at V = " << number(condition.speed_m_s) << " m/s (mu = " << number(advance_ratio(model, condition), 4)
    << "), alpha_s = " << deg(condition.shaft_alpha_rad) << ". ";
  if (c.have_last) {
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
  if (!c.kinsol_message.empty()) m << "; KINSOL: " << c.kinsol_message;
  throw InputError(m.str());
}

}  // namespace rotorsim::analysis
