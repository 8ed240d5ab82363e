// The KINSOL plumbing shared by the trims (kinsol_newton.hpp).
#include "kinsol_newton.hpp"

#include "rotorsim/core/errors.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <exception>
#include <stdexcept>
#include <string>

namespace rotorsim::analysis::detail {
namespace {

// What a KINSOL callback sees through user_data.
struct Context {
  NewtonProblem* problem = nullptr;
  const NewtonSettings* settings = nullptr;
  long n = 0;
  bool have_last = false;
  Eigen::VectorXd last_u, last_f;
  std::string kinsol_message;
};

Eigen::Map<const Eigen::VectorXd> view(N_Vector v, long n) { return {N_VGetArrayPointer(v), n}; }

int residual_function(N_Vector uu, N_Vector fval, void* user_data) {
  auto& c = *static_cast<Context*>(user_data);
  const Eigen::VectorXd u = view(uu, c.n);
  try {
    Eigen::VectorXd f(c.n);
    const Evaluation e = c.problem->evaluate(u, f, true);
    if (e == Evaluation::Stop) return -1;
    if (e == Evaluation::Outside) return 1;  // recoverable, as a divergence
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(fval), c.n) = f;
    c.have_last = true;
    c.last_u = u;
    c.last_f = f;
    return 0;
  } catch (const DivergenceError&) {
    ++c.problem->diverged;
    return 1;  // recoverable: KINSOL re-forms the Jacobian and retries, or stops (KIN_REPTD_SYSFUNC_ERR)
  } catch (const std::exception& e) {
    c.problem->failure = e.what();
    return -1;
  }
}

// Forward differences, every column evaluated from the state of the current iterate (saved, restored). The base
// point is the last evaluation when it was at u (KINSOL evaluates the iterate before it asks for the Jacobian;
// evaluating it again bought nothing), else it is evaluated again from that state. The state is left at the
// base's end.
int jacobian(N_Vector uu, N_Vector, SUNMatrix J, void* user_data, N_Vector, N_Vector) {
  auto& c = *static_cast<Context*>(user_data);
  NewtonProblem& p = *c.problem;
  const Eigen::VectorXd u = view(uu, c.n);
  p.save_state(0);
  try {
    Eigen::VectorXd f0(c.n);
    if (c.have_last && c.last_u == u) {
      f0 = c.last_f;
    } else if (p.evaluate(u, f0, false) != Evaluation::Done) {
      return -1;
    }
    p.save_state(1);
    for (long j = 0; j < c.n; ++j) {
      Eigen::VectorXd up = u, r(c.n);
      double h = c.settings->jacobian_step(j);
      up(j) += h;
      p.restore_state(0);
      Evaluation e = p.evaluate(up, r, false);
      if (e == Evaluation::Outside) {  // the forward point lies outside the domain: a backward difference
        h = -h;
        up(j) = u(j) + h;
        p.restore_state(0);
        e = p.evaluate(up, r, false);
      }
      if (e != Evaluation::Done) {
        p.restore_state(1);
        return -1;
      }
      for (long i = 0; i < c.n; ++i) SM_ELEMENT_D(J, i, j) = (r(i) - f0(i)) / h;
    }
    p.restore_state(1);
    return 0;
  } catch (const DivergenceError& e) {
    p.restore_state(0);
    p.failure = "the " + p.subject + " diverged in a Jacobian column: " + e.what();
    return -1;
  } catch (const std::exception& e) {
    p.restore_state(0);
    p.failure = e.what();
    return -1;
  }
}

void error_handler(int, const char*, const char*, char* msg, void* user_data) {
  static_cast<Context*>(user_data)->kinsol_message = msg != nullptr ? msg : "";
}

std::string kinsol_reason(int flag, const std::string& subject) {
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
    case KIN_FIRST_SYSFUNC_ERR: return "the " + subject + " diverged at the initial guess";
    case KIN_REPTD_SYSFUNC_ERR: return "the " + subject + " diverged repeatedly at the trial controls";
    default: return "KINSOL flag " + std::to_string(flag);
  }
}

// RAII for the SUNDIALS objects (allocated by init, so that the destructor frees a partial set-up).
struct Kinsol {
  SUNContext context = nullptr;
  N_Vector u = nullptr, uscale = nullptr, fscale = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  Kinsol() = default;
  void init(long n) {
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("trim: SUNContext_Create failed");
    u = N_VNew_Serial(n, context);
    uscale = N_VNew_Serial(n, context);
    fscale = N_VNew_Serial(n, context);
    J = SUNDenseMatrix(n, n, context);
    if (u != nullptr && J != nullptr) solver = SUNLinSol_Dense(u, J, context);
    memory = KINCreate(context);
    if (u == nullptr || uscale == nullptr || fscale == nullptr || J == nullptr || solver == nullptr || memory == nullptr)
      throw std::runtime_error("trim: KINSOL set-up failed (out of memory)");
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
  if (flag != KIN_SUCCESS) throw std::runtime_error(std::string("trim: ") + what + " failed, flag " + std::to_string(flag));
}

}  // namespace

NewtonOutcome kinsol_newton(NewtonProblem& problem, const Eigen::VectorXd& u0, const NewtonSettings& s) {
  const long n = u0.size();
  Context c;
  c.problem = &problem;
  c.settings = &s;
  c.n = n;
  Kinsol k;
  k.init(n);
  Eigen::Map<Eigen::VectorXd> u(N_VGetArrayPointer(k.u), n);
  u = u0;
  // The residuals come scaled (fscale 1). The unknowns are scaled by 1 / (their largest step) so that KINSOL's
  // largest Newton step, 1 in scaled units (its floor: KINSOL raises any smaller mxnewtstep to 1), is that step.
  N_VConst(1.0, k.fscale);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(k.uscale), n) = s.unknown_scale;
  ok(KINInit(k.memory, residual_function, k.u), "KINInit");
  ok(KINSetUserData(k.memory, &c), "KINSetUserData");
  ok(KINSetErrHandlerFn(k.memory, error_handler, &c), "KINSetErrHandlerFn");  // physics never prints
  ok(KINSetPrintLevel(k.memory, 0), "KINSetPrintLevel");
  ok(KINSetFuncNormTol(k.memory, s.function_norm_tolerance), "KINSetFuncNormTol");
  ok(KINSetScaledStepTol(k.memory, 1e-9), "KINSetScaledStepTol");
  ok(KINSetNumMaxIters(k.memory, s.max_iterations), "KINSetNumMaxIters");
  ok(KINSetMaxSetupCalls(k.memory, s.max_setup_calls), "KINSetMaxSetupCalls");
  ok(KINSetMaxNewtonStep(k.memory, 1.0), "KINSetMaxNewtonStep");
  ok(KINSetLinearSolver(k.memory, k.solver, k.J), "KINSetLinearSolver");
  ok(KINSetJacFn(k.memory, jacobian), "KINSetJacFn");
  NewtonOutcome r;
  r.flag = KINSol(k.memory, k.u, KIN_LINESEARCH, k.uscale, k.fscale);
  KINGetNumNonlinSolvIters(k.memory, &r.iterations);

  // The returned u's own evaluation (normally the last one KINSOL made); one more if not.
  const Eigen::VectorXd u_final = u;
  r.reason = kinsol_reason(r.flag, problem.subject);
  if (!problem.failure.empty()) r.reason += ": " + problem.failure;
  if (c.have_last && c.last_u != u_final) {
    try {
      Eigen::VectorXd f(n);
      if (problem.evaluate(u_final, f, true) == Evaluation::Done) {
        c.last_u = u_final;
        c.last_f = f;
      }
    } catch (const DivergenceError& e) {
      r.reason += "; the " + problem.subject + " diverged at the returned point: " + e.what();
    }
  }
  r.have_last = c.have_last;
  r.last_u = c.last_u;
  r.last_f = c.last_f;
  r.kinsol_message = c.kinsol_message;
  return r;
}

}  // namespace rotorsim::analysis::detail
