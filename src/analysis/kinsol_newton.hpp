// Internal to the analysis module: the KINSOL plumbing shared by the trims (rotor_trim.cpp, aircraft_trim.cpp).
// Newton's method with line search (KIN_LINESEARCH), dense linear solver, the Jacobian by our own forward
// differences, every column evaluated from the state of the current iterate (the problem saves and restores it),
// the base point being KINSOL's last evaluation when it was at that iterate. Residual evaluations continue the
// problem's state (a warm start: a trim marches from where the previous evaluation left the rotor). Exceptions
// never cross KINSOL: a callback records the failure in the problem and returns an error code.
#pragma once

#include <Eigen/Core>

#include <string>

namespace rotorsim::analysis::detail {

// What a residual evaluation did: Done (f is set), Outside (u lies outside the problem's domain, e.g. a control
// beyond its travel: recoverable for KINSOL, a Jacobian column then steps the other way), Stop (the budget is
// spent or the problem failed: failure says why).
enum class Evaluation { Done, Outside, Stop };

class NewtonProblem {
 public:
  virtual ~NewtonProblem() = default;
  // One residual evaluation at u (f scaled, size of u), continuing the current state. trial = true: KINSOL's own
  // evaluation (an iterate or a line-search point, or the final one at the returned u), whose by-products the
  // problem keeps as "the last"; false: a Jacobian base or column. A DivergenceError (the state restored by the
  // problem) is recoverable for KINSOL, as Outside is.
  virtual Evaluation evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& f, bool trial) = 0;
  virtual void save_state(int slot) = 0;     // slot 0: the iterate's state, 1: the Jacobian base's end
  virtual void restore_state(int slot) = 0;
  std::string subject = "model";  // what diverges, for the messages ("rotor", "aircraft")
  std::string failure;            // why a callback stopped KINSOL (empty: none)
  int diverged = 0;               // trial points at which the model diverged (recoverable for KINSOL)
};

struct NewtonSettings {
  Eigen::VectorXd unknown_scale;   // KINSOL's uscale: 1 / the largest Newton step of each unknown
  Eigen::VectorXd jacobian_step;   // forward-difference step of each unknown
  double function_norm_tolerance = 5e-4;  // KINSOL's fnormtol (max norm of the scaled residuals)
  int max_iterations = 30;
  int max_setup_calls = 1;         // Jacobian re-formed every this many iterations (1: full Newton)
};

struct NewtonOutcome {
  int flag = 0;                  // KINSOL's return flag
  long iterations = 0;
  bool have_last = false;        // a trial evaluation succeeded
  Eigen::VectorXd last_u, last_f;  // the last trial evaluation (at the returned u when have_last)
  std::string reason;            // KINSOL's flag in words, the problem's failure appended
  std::string kinsol_message;    // KINSOL's own error text, if any
};

// Solves from u0. After KINSOL returns, the returned u is evaluated once more if the last trial evaluation was
// elsewhere (and the budget allows). Throws std::runtime_error only if SUNDIALS cannot be set up.
NewtonOutcome kinsol_newton(NewtonProblem& problem, const Eigen::VectorXd& u0, const NewtonSettings& settings);

}  // namespace rotorsim::analysis::detail
