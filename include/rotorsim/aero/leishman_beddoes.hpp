// Leishman-Beddoes unsteady section aerodynamics in discrete recursive form for a fixed step with
// varying Mach, speed and chord (equations of leishman_beddoes.md section 2, cited as LB-2b..LB-2e for
// its sections 2b-2e; the paper, section 2.4.3, only names the model). A step allocates nothing.
#pragma once

#include "rotorsim/aero/airfoil_table.hpp"
#include "rotorsim/aero/lb_parameters.hpp"

#include <vector>

namespace rotorsim::aero {

// full: attached flow + trailing-edge separation + leading-edge vortex. attached_only: the shed-wake
// and impulsive attached-flow parts (linear in alpha). quasi_steady: the static table only.
enum class LbMode { Full, AttachedOnly, QuasiSteady };

struct LbOptions {
  LbMode mode = LbMode::Full;
  // false drops the shed-wake lags (X1, X2): for a rotor whose dynamic inflow already carries the
  // shed wake, so it is not counted twice (paper section 2.4.3).
  bool shed_wake_lag = true;
};

// One section at one step. alpha is the angle of attack of the section (any value; reversed flow
// near +-pi is fine), pitch_rate the nose-up rotation rate of the chord (drives the q terms; alpha's
// own rate, e.g. from plunge, comes from the alpha history).
struct LbInput {
  double alpha_rad;
  double pitch_rate_rad_s;
  double mach;
  double speed_m_s;  // >= 0, the chord-normal plane speed the coefficients are based on
  double chord_m;    // > 0
  double dt_s;       // > 0
};

struct LbOutput {
  double cn, cc, cm;  // normal (chord-normal), chord (toward the leading edge), moment about c/4 nose up
  double cl, cd;      // lift and drag, normal and along the flow
  double cn_circulatory;  // attached circulatory part C_N^C (for validation against Theodorsen)
  double cn_impulsive;    // non-circulatory part C_N^I
};

// Per-element state: a small trivially copyable value type (17 doubles, no pointers).
struct LbState {
  double alpha_rad;     // conditioned alpha of the previous step
  double alpha34_rad;   // three-quarter-chord angle alpha + q/2 of the previous step
  double q;             // non-dimensional pitch rate of the previous step
  double x1, x2;        // shed-wake deficiencies (rad)
  double i_alpha, i_q, i_mq;  // lagged rates of the impulsive parts (rad/s and 1/s)
  double k3q;           // pitch-rate moment deficiency K'''_q
  double cn_p, d_p;     // potential normal force and its leading-edge pressure deficiency
  double f_prime, d_f, f_pp;  // separation point: static at alpha_f, its deficiency, lagged value f''
  double c_v, cn_v;     // vortex feed and vortex normal force
  double tau_v;         // vortex clock (semichords since leading-edge separation)
};

class LbModel {
 public:
  LbModel(AirfoilTable table, LbParameters params, LbOptions options = {});

  const AirfoilTable& table() const { return table_; }
  const LbParameters& parameters() const { return params_; }
  const LbOptions& options() const { return options_; }

  // Static separation point inverted from the table (Kirchhoff), at any alpha and Mach.
  double f_static(double alpha_rad, double mach) const noexcept;

  // Node data: static cn, cc, cm, cl, cd plus the Kirchhoff separation point f.
  struct Node {
    double cn, cc, cm, cl, cd, f;
  };
  Node node_at(double alpha_rad, double mach) const noexcept;

  // The same with the Mach bracket already found (one per step).
  double f_static(double alpha_rad, const Bracket& mach) const noexcept;
  Node node_at(double alpha_rad, const Bracket& mach) const noexcept;

  // The parameter set at a Mach number: LbParameters::at_mach (same values up to rounding) without
  // its scan and division, for the step.
  LbMachPoint parameters_at(double mach) const noexcept;

  struct Derived {  // per node of the step's Mach grid
    double cd0, cm0;  // static table at alpha0
  };

 private:
  friend LbOutput lb_step(const LbModel&, LbState&, const LbInput&) noexcept;
  friend LbState lb_steady_state(const LbModel&, const LbInput&) noexcept;
  friend class LbBatch;

  struct Hot {  // what a step reads at alpha_E: one 32-byte record per node
    double cn, cc, cm, f;
  };
  struct ParamSegment {  // by_mach point i and the difference to point i + 1
    LbMachPoint at, delta;
  };

  AirfoilTable table_;
  LbParameters params_;
  LbOptions options_;
  // The Mach grid of the step: the table's rows and the parameter points together (their union), so
  // one bracket serves the node lookups and the parameters. Node data and segments are on it.
  ClampedGrid mach_;
  std::vector<Node> nodes_;     // n_mach x n_alpha on mach_, row-major like the table
  std::vector<Hot> hot_;        // cn, cc, cm, f of nodes_
  std::vector<double> f_;       // the f of nodes_ alone: the second lookup of a step touches 4x less memory
  std::vector<Derived> rows_;   // per node of mach_
  std::vector<ParamSegment> segments_;  // per cell of mach_
  double inv_strouhal_ = 0.0;  // 1 / St_sh
  double inv_b1_ = 0.0, inv_b2_ = 0.0, inv_b5_ = 0.0;  // 1 / b_i: the lag weights of X1, X2, K'''_q
};

// Moment arm of the separated normal force (LB-2d, L-B 1989 form with m = 2):
// cm - cm0 = (K0 + K1 (1 - f) + K2 sin(pi f^2)) cn, f in [0, 1].
double lb_moment_arm(const LbMachPoint& p, double f) noexcept;

// The state of a section held at `in` (alpha, pitch rate) for ever: every deficiency zero.
LbState lb_steady_state(const LbModel& model, const LbInput& in) noexcept;

// Advances the section by in.dt_s and returns its coefficients at the end of the step.
LbOutput lb_step(const LbModel& model, LbState& state, const LbInput& in) noexcept;

}  // namespace rotorsim::aero
