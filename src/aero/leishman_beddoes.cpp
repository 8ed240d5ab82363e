// Leishman-Beddoes step (leishman_beddoes.md section 2: 2b shed wake, 2c impulsive, 2d trailing-edge
// separation, 2e leading-edge vortex), written so that the steady limit is the static table exactly.
#include "rotorsim/aero/leishman_beddoes.hpp"

#include "rotorsim/aero/fast_math.hpp"
#include "lb_limits.hpp"

#include "rotorsim/math/units.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rotorsim::aero {

using math::kPi;
using math::kTwoPi;

namespace {

using detail::kCutoutBlendRad;
using detail::kMaxEffectiveRad;
using detail::kMaxMach;

// One first-order deficiency lag (section 1): E = exp(-x) and the weight (1 - E)/x that makes the
// recursion exact for an input varying linearly within the step (the note's exp(-x/2) is its
// mid-point approximation; they differ by < 2 % for x <= 1 and this one stays exact at the tip's x ~ 2).
struct Lag {
  double E, w;
};
inline Lag lag_of(double x, double E) noexcept { return {E, x > 1e-6 ? (1.0 - E) / x : 1.0 - 0.5 * x}; }
// The same weight with 1/x known (a product of reciprocals already at hand: no division).
inline double lag_w_inv(double x, double inv_x, double E) noexcept { return x > 1e-6 ? (1.0 - E) * inv_x : 1.0 - 0.5 * x; }

// 1/sigma1 in quarters for sigma1_quarters = 1..8 (the values it takes: 1, 2, 3, 4, 7, 8).
constexpr double kInvQuarters[9] = {0.0, 1.0, 1.0 / 2.0, 1.0 / 3.0, 1.0 / 4.0, 1.0 / 5.0, 1.0 / 6.0, 1.0 / 7.0, 1.0 / 8.0};

// dt/T of the impulsive lags, whose time constants vanish as M -> 0 (then the factor is 0).
inline double decay_arg(double dt, double T) noexcept { return T > 0.0 ? dt / T : 1e300; }

// The angle the lags see: alpha reflected onto [-pi/2, pi/2] (a triangle wave, continuous over the
// whole circle, so reversed flow through +-pi and flow through +-pi/2 make no jumps) and clamped at the
// cut-out, beyond which the output is the static table and the lags only have to stay finite and quiet.
inline double condition_alpha(double alpha, double cutout) noexcept {
  double a = wrap_pi(alpha);
  if (a > 0.5 * kPi) a = kPi - a;
  else if (a < -0.5 * kPi) a = -kPi - a;
  return std::clamp(a, -cutout, cutout);
}


struct Flow {  // speed-guarded conditions of one step
  double V, M, beta2, ds, c_over_V, dt_over_TI, inv_dt;
};
inline Flow flow(const LbParameters& P, const LbInput& in) noexcept {
  Flow f;
  f.V = std::max(in.speed_m_s, P.min_speed_m_s);
  // Same speed of sound when the speed is raised to the guard; M = 0 stays incompressible.
  const double mach = in.speed_m_s >= P.min_speed_m_s ? in.mach
                      : in.speed_m_s > 0.0           ? in.mach * (f.V / in.speed_m_s)
                                                     : 0.0;
  f.M = std::min(mach, kMaxMach);
  f.beta2 = 1.0 - f.M * f.M;
  // One division for ds = 2 V dt / c, c / V, 1 / dt and dt / T_I = dt V / (c M). M = 0 makes dt / T_I
  // about 1e190: the impulsive lag factors are then e^{-700} = 1e-304 (exp_neg's floor), as good as 0.
  const double Mg = std::max(f.M, 1e-200);
  const double cVM = in.chord_m * f.V * Mg;
  const double inv = 1.0 / (cVM * in.dt_s);
  f.ds = 2.0 * (in.dt_s * f.V) * (in.dt_s * f.V * Mg) * inv;  // semichords travelled in the step
  f.c_over_V = in.chord_m * (in.chord_m * Mg * in.dt_s) * inv;
  f.dt_over_TI = (in.dt_s * f.V) * (in.dt_s * f.V) * inv;
  f.inv_dt = cVM * inv;
  return f;
}

inline double moment_arm(const LbMachPoint& p, double f) noexcept {
  return p.K0 + p.K1 * (1.0 - f) + p.K2 * detail::sin_pi_unit(f * f);
}

// Kirchhoff's law (L-B 1989): the normal force of a flat plate separated at f, relative to attached.
inline double kirchhoff(double sqrt_f) noexcept {
  const double r = 1.0 + sqrt_f;
  return 0.25 * r * r;
}

// Bilinear lookups of the step, inline (the exported members would be called through the PLT):
// the f array alone, and the 4-field hot record.
inline double lookup_f(const std::vector<double>& f, const AlphaGrid& g, const Bracket& m, double alpha) noexcept {
  const Bracket a = g.bracket(alpha);
  const std::size_t na = g.nodes().size();
  const std::size_t k = m.i * na + a.i;
  return (1 - m.t) * ((1 - a.t) * f[k] + a.t * f[k + 1]) + m.t * ((1 - a.t) * f[k + na] + a.t * f[k + na + 1]);
}
// Bilinear in the four node records around (alpha, Mach) of the fields named, into a record of them.
template <class R, class... Field>
inline R lookup_fields(const std::vector<R>& h, const AlphaGrid& g, const Bracket& m, double alpha,
                       Field... field) noexcept {
  const Bracket a = g.bracket(alpha);
  const std::size_t na = g.nodes().size();
  const R& n00 = h[m.i * na + a.i];
  const R& n01 = h[m.i * na + a.i + 1];
  const R& n10 = h[(m.i + 1) * na + a.i];
  const R& n11 = h[(m.i + 1) * na + a.i + 1];
  const double w00 = (1 - m.t) * (1 - a.t), w01 = (1 - m.t) * a.t, w10 = m.t * (1 - a.t), w11 = m.t * a.t;
  return {(w00 * n00.*field + w01 * n01.*field + w10 * n10.*field + w11 * n11.*field)...};
}
template <class Hot>
inline Hot lookup_hot(const std::vector<Hot>& h, const AlphaGrid& g, const Bracket& m, double alpha) noexcept {
  return lookup_fields(h, g, m, alpha, &Hot::cn, &Hot::cc, &Hot::cm, &Hot::f);
}

// The parameter set on its Mach segment (LbModel::parameters_at, inline for the step).
template <class Segment>
inline LbMachPoint lerp_segment(const Bracket& b, const std::vector<Segment>& segs) noexcept {
  const LbMachPoint& a = segs[b.i].at;
  const LbMachPoint& d = segs[b.i].delta;
  const double t = b.t;
  return {a.mach + t * d.mach, a.cn_alpha_per_rad + t * d.cn_alpha_per_rad, a.alpha0_rad + t * d.alpha0_rad,
          a.cn1 + t * d.cn1, a.cn2 + t * d.cn2, a.Tp + t * d.Tp, a.Tf + t * d.Tf, a.Tv + t * d.Tv, a.Tvl + t * d.Tvl,
          a.eta + t * d.eta, a.K0 + t * d.K0, a.K1 + t * d.K1, a.K2 + t * d.K2};
}

// The union of the table's Mach rows and the parameter set's Mach points, increasing, without repeats.
std::vector<double> merged_mach(const std::vector<double>& rows, const std::vector<LbMachPoint>& points) {
  std::vector<double> g(rows);
  for (const LbMachPoint& q : points) g.push_back(q.mach);
  std::sort(g.begin(), g.end());
  g.erase(std::unique(g.begin(), g.end()), g.end());
  return g;
}

// The parameter set at Mach m: the point itself where m is one (exact), else LbParameters::at_mach.
LbMachPoint parameters_on_grid(const LbParameters& P, double m) {
  for (const LbMachPoint& q : P.by_mach)
    if (q.mach == m) return q;
  return P.at_mach(m);
}

}  // namespace

double lb_moment_arm(const LbMachPoint& p, double f) noexcept { return moment_arm(p, f); }

LbModel::LbModel(AirfoilTable table, LbParameters params, LbOptions options)
    : table_(std::move(table)), params_(std::move(params)), options_(options) {
  const auto& alpha = table_.alpha_rad();
  const auto& rows = table_.mach_rows();
  const std::size_t na = alpha.size();
  // Node data on the table's own rows: static coefficients and the Kirchhoff separation point.
  std::vector<Node> row_nodes;
  std::vector<Derived> row_derived;
  row_nodes.reserve(na * rows.size());
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const LbMachPoint p = params_.at_mach(rows[j]);
    const StaticCoefficients at0 = table_.lookup(p.alpha0_rad, rows[j]);
    for (std::size_t i = 0; i < na; ++i) {
      const StaticCoefficients s = table_.node(j, i);
      const double a = alpha[i];
      Node n;
      n.cl = s.cl;
      n.cd = s.cd;
      n.cm = s.cm;
      n.cn = s.cl * std::cos(a) + s.cd * std::sin(a);
      n.cc = s.cl * std::sin(a) - s.cd * std::cos(a);
      // Kirchhoff inversion (section 2d lookup): cn_p = C_Na (a - a0) ((1 + sqrt f)/2)^2, clipped to
      // [0, 1]; where it clips, the step's form about the static point still returns the table.
      // cn_p = cl cos a + (cd - cd0) sin a is the normal force of the pressure field only: Kirchhoff's
      // law describes the circulatory lift of a plate separated at f, and L-B 1989 keeps the friction
      // drag outside it (C_D = C_N sin a - C_C cos a + C_d0), as the OpenFAST default procedure does
      // (leishman_beddoes.md section 3) and as tools/make_airfoil_table.py builds and inverts its tables.
      // With cd0 left in, cd0 sin a / (C_Na (a - a0)) ~ cd0 / C_Na would count as attached lift
      // (f 0.94938 instead of the 0.94787 the NACA 0012 table was built with, 10 deg, M 0.3).
      // n.cn itself stays the table's total normal force: the step works about the static point.
      const double lin = p.cn_alpha_per_rad * (a - p.alpha0_rad);
      if (std::abs(a) > 0.5 * kPi) {
        n.f = 0.0;
      } else if (std::abs(lin) < 1e-9) {
        n.f = 1.0;
      } else {
        const double r = (n.cn - at0.cd * std::sin(a)) / lin;
        const double u = r >= 1.0 ? 1.0 : r <= 0.25 ? 0.0 : 2.0 * std::sqrt(r) - 1.0;
        n.f = u * u;
      }
      row_nodes.push_back(n);
    }
    row_derived.push_back({at0.cd, at0.cm});
  }

  // One Mach grid for the table and the parameters, so a step brackets Mach once. At a parameter
  // point between two rows the node data is the rows' linear interpolation (the bilinear lookup is
  // the same function as on the rows alone), and at a row between two points the parameters are
  // at_mach's interpolation: only rounding differs from bracketing each on its own grid, and nothing
  // where the two grids coincide (both shipped NACA 23012 files).
  const std::vector<double> mach = merged_mach(rows, params_.by_mach);
  nodes_.reserve(na * mach.size());
  hot_.reserve(na * mach.size());
  f_.reserve(na * mach.size());
  for (const double g : mach) {
    const Bracket b = bracket_clamped(rows, g);  // t = 0 or 1 exactly on a row (and held outside)
    const double u = 1.0 - b.t;
    for (std::size_t i = 0; i < na; ++i) {
      const Node& lo = row_nodes[b.i * na + i];
      const Node& hi = row_nodes[(b.i + 1) * na + i];
      const Node n = b.t == 0.0   ? lo
                     : b.t == 1.0 ? hi
                                  : Node{u * lo.cn + b.t * hi.cn, u * lo.cc + b.t * hi.cc, u * lo.cm + b.t * hi.cm,
                                         u * lo.cl + b.t * hi.cl, u * lo.cd + b.t * hi.cd, u * lo.f + b.t * hi.f};
      nodes_.push_back(n);
      hot_.push_back({n.cn, n.cc, n.cm, n.f});
      f_.push_back(n.f);
    }
    const Derived& lo = row_derived[b.i];
    const Derived& hi = row_derived[b.i + 1];
    rows_.push_back(b.t == 0.0   ? lo
                    : b.t == 1.0 ? hi
                                 : Derived{u * lo.cd0 + b.t * hi.cd0, u * lo.cm0 + b.t * hi.cm0});
  }
  mach_ = ClampedGrid(mach);
  inv_strouhal_ = 1.0 / params_.strouhal_shedding;
  inv_b1_ = 1.0 / params_.b1;
  inv_b2_ = 1.0 / params_.b2;
  inv_b5_ = 1.0 / params_.b5;
  for (std::size_t i = 0; i + 1 < mach.size(); ++i) {
    const LbMachPoint a = parameters_on_grid(params_, mach[i]);
    const LbMachPoint b = parameters_on_grid(params_, mach[i + 1]);
    segments_.push_back({a, {b.mach - a.mach, b.cn_alpha_per_rad - a.cn_alpha_per_rad, b.alpha0_rad - a.alpha0_rad,
                             b.cn1 - a.cn1, b.cn2 - a.cn2, b.Tp - a.Tp, b.Tf - a.Tf, b.Tv - a.Tv, b.Tvl - a.Tvl,
                             b.eta - a.eta, b.K0 - a.K0, b.K1 - a.K1, b.K2 - a.K2}});
  }
}

LbMachPoint LbModel::parameters_at(double mach) const noexcept { return lerp_segment(mach_.bracket(mach), segments_); }

LbModel::Node LbModel::node_at(double alpha_rad, double mach) const noexcept {
  return node_at(alpha_rad, mach_.bracket(mach));
}

LbModel::Node LbModel::node_at(double alpha_rad, const Bracket& m) const noexcept {
  return lookup_fields(nodes_, table_.alpha_grid(), m, alpha_rad, &Node::cn, &Node::cc, &Node::cm, &Node::cl,
                       &Node::cd, &Node::f);
}

double LbModel::f_static(double alpha_rad, double mach) const noexcept {
  return f_static(alpha_rad, mach_.bracket(mach));
}

double LbModel::f_static(double alpha_rad, const Bracket& m) const noexcept {
  return lookup_f(f_, table_.alpha_grid(), m, alpha_rad);
}

LbState lb_steady_state(const LbModel& m, const LbInput& in) noexcept {
  const LbParameters& P = m.params_;
  const Flow fl = flow(P, in);
  const Bracket mb = m.mach_.bracket(fl.M);
  const LbMachPoint p = lerp_segment(mb, m.segments_);
  const AlphaGrid& grid = m.table_.alpha_grid();
  LbState s{};
  s.alpha_rad = condition_alpha(in.alpha_rad, P.cutout_rad);
  s.q = in.pitch_rate_rad_s * fl.c_over_V;
  s.alpha34_rad = s.alpha_rad + 0.5 * s.q;
  const double a_e = s.alpha34_rad - p.alpha0_rad;
  const double cn_c = p.cn_alpha_per_rad * a_e;
  s.cn_p = cn_c;  // no impulsive part at constant alpha and pitch rate
  s.f_prime = lookup_f(m.f_, grid, mb, s.alpha34_rad);
  s.f_pp = s.f_prime;
  const double a_x = std::clamp(s.alpha34_rad, -kMaxEffectiveRad, kMaxEffectiveRad);
  const auto st = lookup_hot(m.hot_, grid, mb, a_x);
  s.c_v = cn_c - (st.cn + cn_c * (kirchhoff(std::sqrt(s.f_pp)) - kirchhoff(std::sqrt(st.f))));
  return s;
}

LbOutput lb_step(const LbModel& m, LbState& s, const LbInput& in) noexcept {
  const LbParameters& P = m.params_;
  // sin, cos of alpha wrapped first (the branch-free detail::sin_cos, the batch kernel's per lane).
  const double alpha_w = wrap_pi(in.alpha_rad);
  double sa, ca;
  detail::sin_cos(alpha_w, sa, ca);
  LbOutput out{};

  if (m.options_.mode == LbMode::QuasiSteady) {  // only M and c/V of the flow conditions
    const double V = std::max(in.speed_m_s, P.min_speed_m_s);
    const double M = in.speed_m_s >= P.min_speed_m_s ? std::min(in.mach, kMaxMach)
                     : in.speed_m_s > 0.0           ? std::min(in.mach * (V / in.speed_m_s), kMaxMach)
                                                    : 0.0;
    const StaticCoefficients st = m.table_.lookup(in.alpha_rad, M);
    out.cl = st.cl;
    out.cd = st.cd;
    out.cm = st.cm;
    out.cn = st.cl * ca + st.cd * sa;
    out.cc = st.cl * sa - st.cd * ca;
    out.cn_circulatory = out.cn;
    s.alpha_rad = condition_alpha(in.alpha_rad, P.cutout_rad);
    s.q = in.pitch_rate_rad_s * (in.chord_m / V);
    s.alpha34_rad = s.alpha_rad + 0.5 * s.q;
    return out;
  }

  const Flow fl = flow(P, in);
  const double M = fl.M;
  // Unsteady weight: 1 inside the cut-out, 0 beyond it (static table), linear over 5 deg.
  const double w_unsteady =
      std::clamp((P.cutout_rad - std::abs(alpha_w)) * (1.0 / kCutoutBlendRad), 0.0, 1.0);

  const Bracket mb = m.mach_.bracket(M);  // one Mach bracket for the table and the parameters
  const LbMachPoint p = lerp_segment(mb, m.segments_);
  const AlphaGrid& grid = m.table_.alpha_grid();
  const double inv_dt = fl.inv_dt;
  const double a_g = condition_alpha(in.alpha_rad, P.cutout_rad);
  const double q = in.pitch_rate_rad_s * fl.c_over_V;  // q = theta_dot c / U
  const double a34 = a_g + 0.5 * q;                   // three-quarter-chord angle (Theodorsen, pivot c/4)
  const double K_a = (a_g - s.alpha_rad) * inv_dt;    // alpha rate, constant within the step
  const double K_q = (q - s.q) * inv_dt;

  // Every exponential factor known before the separation logic, in one batch. The impulsive time
  // constants are T = 0.75 k T_I with k = 1/D, so dt/T = (dt/T_I) D/0.75 waits for no division.
  // The slope in k_alpha, k_q, k_mq (section 2c) is the incompressible one: with C_Na = 2 pi they are
  // Leishman's 1/[(1 - M) + pi beta M^2 (A1 b1 + A2 b2)], ... (OpenFAST: the polar's slope, not C_Na/beta).
  // cn_alpha_per_rad is the compressible slope at M, so it enters as C_Na beta (Prandtl-Glauert):
  // (C_Na beta) beta M^2 = C_Na beta^2 M^2.
  const double AB = P.A1 * P.b1 + P.A2 * P.b2;
  const double M2b = M * M * fl.beta2;
  const double D_a = (1.0 - M) + 0.5 * p.cn_alpha_per_rad * M2b * AB;
  const double D_q = (1.0 - M) + p.cn_alpha_per_rad * M2b * AB;
  const double D_mq = 15.0 * (1.0 - M) + 1.5 * p.cn_alpha_per_rad * P.A5 * P.b5 * M2b;  // k_mq = 7 / D_mq
  const double bds = fl.beta2 * fl.ds;
  // The step's divisions in two batches of independent quotients (the compiler pairs them in vector
  // divides; each quotient is the same as a lone division).
  // [8]: 1/(beta^2 dS) for the weights of X1, X2, K'''_q (their x = b_i beta^2 dS; 1/b_i set up once).
  const double num[9] = {fl.ds, 0.25 * fl.ds, fl.ds, 1.0, 1.0, 7.0, 1.0, 1.0, 1.0};
  const double den[9] = {p.Tp, p.Tf, p.Tv, D_a, D_q, D_mq, p.cn_alpha_per_rad, p.Tvl, bds};
  double quo[9];
  for (int j = 0; j < 9; ++j) quo[j] = num[j] / den[j];
  const double k_a = quo[3], k_q = quo[4], k_mq = quo[5], inv_cna = quo[6], inv_Tvl = quo[7];
  // 1/dS = (c/V) (1/dt) / 2 (no division): the weights of D_p (x = dS/T_P), the vortex (dS/T_V) and
  // the boundary-layer lag (dS sigma1/T_f) as products.
  const double inv_ds = 0.5 * fl.c_over_V * fl.inv_dt;
  // [7]: quarter of the boundary-layer lag, raised below to the power 4 sigma1 (sigma1 is a multiple
  // of 1/4); [8]: the vortex lag while the vortex is on the chord.
  const double xs[9] = {P.b1 * bds, P.b2 * bds, P.b5 * bds,
                        fl.dt_over_TI * D_a * (4.0 / 3.0), fl.dt_over_TI * D_q * (4.0 / 3.0),
                        fl.dt_over_TI * D_mq * D_mq * (1.0 / 49.0), quo[0], quo[1], quo[2]};
  double es[9];
  detail::exp_neg(xs, es);
  // Lag weights (1 - E)/x = (1 - E) (1/x) of the lags whose x is known now (X1, X2, K'''_q, D_p, vortex).
  const double inv_xs[5] = {m.inv_b1_ * quo[8], m.inv_b2_ * quo[8], m.inv_b5_ * quo[8], p.Tp * inv_ds, p.Tv * inv_ds};
  constexpr int kLagged[5] = {0, 1, 2, 6, 8};
  double ws[5];
  for (int j = 0; j < 5; ++j) ws[j] = lag_w_inv(xs[kLagged[j]], inv_xs[j], es[kLagged[j]]);

  // LB-2b: shed-wake deficiencies X1, X2 (time constants b_i beta^2 per semichord) and C_N^C.
  if (m.options_.shed_wake_lag) {
    const double da = a34 - s.alpha34_rad;
    s.x1 = s.x1 * es[0] + P.A1 * da * ws[0];
    s.x2 = s.x2 * es[1] + P.A2 * da * ws[1];
  } else {
    s.x1 = s.x2 = 0.0;
  }
  const double a_e = a34 - p.alpha0_rad - s.x1 - s.x2;
  const double cn_c = p.cn_alpha_per_rad * a_e;

  // LB-2c: impulsive parts. I = integral of exp(-(t-tau)/T) d/dtau, exact for alpha (and q) linear
  // within the step; 4 T_a / M = 3 k_a c/V and T_q/M = 0.75 k_q c/V carry no 1/M (M -> 0 is finite).
  const double E_a = es[3], E_q = es[4];
  s.i_alpha = s.i_alpha * E_a + (1.0 - E_a) * K_a;
  s.i_q = s.i_q * E_q + (1.0 - E_q) * K_q;
  const double cn_ia = 3.0 * k_a * fl.c_over_V * s.i_alpha;
  // Positive for a nose-up pitch acceleration: piston theory gives C_N = +q/M for a step in q about
  // c/4, as does the incompressible apparent-mass term (pi b^2/2U^2) alpha_ddot (section 5b formula).
  const double cn_iq = 0.75 * k_q * fl.c_over_V * s.i_q;
  const double cn_i = cn_ia + cn_iq;
  // Moments: C_M^I,a = -C_N^I,a/4 (uniform piston pressure acts at mid-chord); C_M^I,q with
  // T = k_mq^2 T_I; C_M^C,q = -(C_Na/16)(q - K'''_q), thin-aerofoil -pi q/8 for C_Na = 2 pi.
  const double E_mq = es[5];
  s.i_mq = s.i_mq * E_mq + (1.0 - E_mq) * K_q;
  const double cm_iq = -(7.0 / 12.0) * k_mq * k_mq * fl.c_over_V * s.i_mq;
  const double cm_ia = -0.25 * cn_ia;
  s.k3q = s.k3q * es[2] + P.A5 * (q - s.q) * ws[2];
  const double cm_cq = -(p.cn_alpha_per_rad / 16.0) * (q - s.k3q);

  s.alpha_rad = a_g;
  s.alpha34_rad = a34;
  s.q = q;
  out.cn_circulatory = cn_c;
  out.cn_impulsive = cn_i;

  double cn, cc, cm;
  const double a_x = std::clamp(a_e + p.alpha0_rad, -kMaxEffectiveRad, kMaxEffectiveRad);
  if (m.options_.mode == LbMode::AttachedOnly) {
    const auto& r0 = m.rows_[mb.i];
    const auto& r1 = m.rows_[mb.i + 1];
    const double cd0 = r0.cd0 + mb.t * (r1.cd0 - r0.cd0), cm0 = r0.cm0 + mb.t * (r1.cm0 - r0.cm0);
    // Friction drag cd0 along the flow and the attached suction eta C_N^C alpha_E (L-B 1989, f = 1).
    cn = cn_c + cn_i + cd0 * sa;
    cc = p.eta * cn_c * a_e - cd0 * ca;
    cm = cm0 + p.K0 * cn_c + cm_cq + cm_ia + cm_iq;
  } else {
    // The static point at alpha_E does not depend on the separation logic: looked up first so that
    // its loads overlap the lag chain below.
    const auto st = lookup_hot(m.hot_, grid, mb, a_x);
    const double sqrt_fst = std::sqrt(st.f);
    const double arm_st = moment_arm(p, st.f);
    // LB-2d: leading-edge pressure lag, effective separation angle, boundary-layer lag.
    const double cn_p = cn_c + cn_i;
    const double cn_prime_prev = s.cn_p - s.d_p;
    s.d_p = s.d_p * es[6] + (cn_p - s.cn_p) * ws[3];
    s.cn_p = cn_p;
    const double cn_prime = cn_p - s.d_p;
    const double a_f = cn_prime * inv_cna + p.alpha0_rad;
    const double f_prime = lookup_f(m.f_, grid, mb, a_f);
    const bool lesf = cn_prime > p.cn1 || cn_prime < p.cn2;
    const bool away = K_a * (a_g - p.alpha0_rad) > 0.0;  // moving away from alpha0
    const bool separating = f_prime < s.f_prime;
    const bool vortex_on_chord = s.tau_v > 0.0 && s.tau_v <= p.Tvl;
    // T_f = T_f0 / sigma1 (OpenFAST baseline rules, section 2e; [not confirmed] against L-B 1989).
    // sigma1 in quarters: separating 1.75 / 1 / 2, reattaching 0.25 / 0.75 / 0.5.
    const int sigma1_quarters = separating ? (away ? (lesf ? 7 : 4) : 8) : (vortex_on_chord ? 1 : (away ? 3 : 2));
    // Vortex clock. Both events inside a step are located in it (C'_N linear within the step), so
    // the clock measures semichords since onset and not since the first step end after it: at 2 ms
    // near the tip a step is 1.5-3 semichords against T_VL = 7.
    const double tau0 = s.tau_v;
    if (tau0 > 0.0) {
      s.tau_v += fl.ds;
    } else if (lesf) {
      const double edge = cn_prime > p.cn1 ? p.cn1 : p.cn2;
      const double span = cn_prime - cn_prime_prev;
      const double after = span != 0.0 ? std::clamp((cn_prime - edge) / span, 0.0, 1.0) : 1.0;
      s.tau_v = after * fl.ds;
    }
    // Part of this step with the vortex still on the chord (the rest after it passed the trailing edge).
    const double on_chord = s.tau_v > p.Tvl && fl.ds > 0.0
                                ? std::clamp((p.Tvl - (s.tau_v - fl.ds)) / fl.ds, 0.0, 1.0)
                                : 1.0;
    // exp(-dS sigma1/T_f) = q^(4 sigma1) with q = exp(-dS/(4 T_f)): products instead of an exponential.
    const double q1 = es[7], q2 = q1 * q1, q4 = q2 * q2;
    const double E_f = (sigma1_quarters & 1 ? q1 : 1.0) * (sigma1_quarters & 2 ? q2 : 1.0) *
                       (sigma1_quarters & 4 ? q4 : 1.0) * (sigma1_quarters & 8 ? q4 * q4 : 1.0);
    // x = xs[7] sigma1_quarters, 1/x = 4 T_f (1/dS) / sigma1_quarters.
    const Lag lf{E_f, lag_w_inv(xs[7] * sigma1_quarters, 4.0 * p.Tf * inv_ds * kInvQuarters[sigma1_quarters], E_f)};
    s.d_f = s.d_f * lf.E + (f_prime - s.f_prime) * lf.w;
    s.f_prime = f_prime;
    const double fpp = std::clamp(f_prime - s.d_f, 0.0, 1.0);
    const double sqrt_fpp = std::sqrt(fpp);
    const bool tesf = fpp < s.f_pp;

    // Kirchhoff's law in the lagged separation point (L-B 1989): C_N^f = C_N^C ((1 + sqrt f'')/2)^2,
    // written about the static point at alpha_E as static + C_N^C (K(f'') - K(f_st)) so that the
    // steady limit is the interpolated table itself, also where the table's inversion clips f. Not
    // the linear blend C_N^C f'' + cn_fs (1 - f'') (OpenFAST UAMod 1): that is the chord of the
    // concave Kirchhoff curve between f_st and 1, so it under-predicts the attached lift kept while
    // separation lags (f'' > f_st on the upstroke) and hands the difference to the vortex feed.
    const double cn_f = st.cn + cn_c * (kirchhoff(sqrt_fpp) - kirchhoff(sqrt_fst));
    // Chord force: the L-B 1989 suction eta C_Na alpha_E^2 sqrt(f) = eta C_N^C alpha_E sqrt(f) (section
    // 2d), applied as the change from the static point so that the steady limit stays the table.
    const double cc_f = st.cc + p.eta * cn_c * a_e * (sqrt_fpp - sqrt_fst);
    const double cm_f = st.cm + moment_arm(p, fpp) * cn_f - arm_st * st.cn;

    // LB-2e: vortex feed C_V = C_N^C - C_N^f = C_N^C (1 - K_N(f'')), the circulatory lift not
    // realised because of separation.
    const double c_v = cn_c - cn_f;
    // T_V halved once the vortex has passed the trailing edge ([not confirmed], section 2e sigma3).
    // The vortex lag over the part of the step on the chord, and the decay over the rest (rare).
    double E_off = 1.0;
    Lag lv{es[8], ws[4]};
    if (on_chord == 0.0) {  // the whole step after the passage (most of them): decay only, e^{-2x} = (e^{-x})^2
      lv = {1.0, 1.0};
      E_off = es[8] * es[8];
    } else if (on_chord < 1.0) {
      const double xv[2] = {xs[8] * on_chord, xs[8] * (1.0 - on_chord) * 2.0};
      double ev[2];
      detail::exp_neg(xv, ev);
      lv = lag_of(xv[0], ev[0]);
      E_off = ev[1];
    }
    const double dcv = (c_v - s.c_v) * on_chord;  // C_V linear within the step
    s.cn_v = s.cn_v * lv.E + dcv * lv.w;
    // Once the vortex has left the chord it is no longer fed, whichever way alpha moves, until the
    // clock resets for a new vortex (L-B 1989 as described in leishman_beddoes.md section 2e; OpenFAST
    // feeds it again while alpha moves toward alpha0, which would attach lift to a vortex already shed).
    s.cn_v *= E_off;
    const double T_sh = 2.0 * (1.0 - fpp) * m.inv_strouhal_;
    if (s.tau_v >= p.Tvl + T_sh && tesf) s.tau_v = 0.0;  // a new vortex may start
    s.tau_v = std::min(s.tau_v, p.Tvl + 2.0 * m.inv_strouhal_ + 1.0);  // bounded, above every reset threshold
    if (s.cn_v * cn_c < 0.0) s.cn_v = 0.0;  // vortex lift has the sign of the attached lift (both signs of alpha)
    s.c_v = c_v;
    s.f_pp = fpp;
    double cm_v = 0.0;
    if (s.tau_v > 0.0 && s.cn_v != 0.0) {
      const double travel = std::min(s.tau_v * inv_Tvl, 1.0);
      const double half = detail::sin_pi_unit(0.5 * travel);  // 1 - cos(pi t) = 2 sin^2(pi t / 2)
      cm_v = -P.cp_travel_chord * 2.0 * half * half * s.cn_v;
    }
    cn = cn_f + cn_i + s.cn_v;
    cc = cc_f;
    cm = cm_f + cm_cq + cm_ia + cm_iq + cm_v;
  }

  out.cn = cn;
  out.cc = cc;
  out.cm = cm;
  out.cl = cn * ca + cc * sa;
  out.cd = cn * sa - cc * ca;
  if (w_unsteady < 1.0) {
    const LbModel::Node st = m.node_at(in.alpha_rad, mb);
    const double w = w_unsteady, v = 1.0 - w_unsteady;
    out.cn = w * out.cn + v * st.cn;
    out.cc = w * out.cc + v * st.cc;
    out.cm = w * out.cm + v * st.cm;
    out.cl = w * out.cl + v * st.cl;
    out.cd = w * out.cd + v * st.cd;
  }
  return out;
}

}  // namespace rotorsim::aero
