// Build and run-time lookup of the rotor-plane operator (see rotor_plane_operator.hpp).
#include "rotorsim/panel/rotor_plane_operator.hpp"

#include "rotorsim/math/lanes.hpp"
#include "rotorsim/math/rotations.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

// The row lookup's 32-byte vector instances are inlined into one target("avx2") function and never cross a call,
// so GCC's note on the ABI of 32-byte vectors without AVX does not apply (as lb_batch.cpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rotorsim::panel {

namespace {
Eigen::Matrix3d R_body_from_hub(const RotorDiscGrid& g) {
  return math::Ry(-g.shaft_tilt_forward_rad).transpose();  // hub axes: body pitched by -gamma_s (passive)
}
}  // namespace

Eigen::Vector3d disc_point_body(const RotorDiscGrid& g, double r, double psi) {
  // O frame: x aft, y starboard, z up; a counter-clockwise rotor sweeps from aft to starboard.
  const double side = g.counterclockwise_from_above ? 1.0 : -1.0;
  const Eigen::Vector3d p_hub(-r * std::cos(psi), side * r * std::sin(psi), 0.0);
  return g.hub_position_m + R_body_from_hub(g) * p_hub;
}

Eigen::Vector3d shaft_down_body(const RotorDiscGrid& g) { return R_body_from_hub(g).col(2); }

double wake_edge_inset_m(const RotorDiscGrid& g, double chi, const Eigen::Vector3d& p_body_m) {
  const Eigen::Matrix3d R = R_body_from_hub(g);
  const Eigen::Vector3d z_hub = R.col(2), x_hub = R.col(0);
  const double c = std::cos(chi);
  if (c < 1e-9) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d axis = c * z_hub - std::sin(chi) * x_hub;
  const Eigen::Vector3d q = p_body_m - g.hub_position_m;
  const double depth = q.dot(z_hub);
  if (depth <= 0.0) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d on_disc = q - (depth / c) * axis;  // back along the column to the disc plane
  return g.rotor_radius_m - on_disc.norm();
}

bool wake_covers_point(const RotorDiscGrid& g, double chi, const Eigen::Vector3d& p_body_m) {
  return wake_edge_inset_m(g, chi, p_body_m) >= 0.0;
}

std::vector<char> wake_covered_panels(const std::vector<Panel>& panels, const RotorDiscGrid& g, double chi) {
  std::vector<char> covered(panels.size(), 0);
  for (std::size_t j = 0; j < panels.size(); ++j) covered[j] = wake_covers_point(g, chi, panels[j].centroid) ? 1 : 0;
  return covered;
}

Eigen::VectorXd wake_onset_normal(const std::vector<Panel>& panels, const RotorDiscGrid& g, double chi, double w) {
  const std::vector<char> covered = wake_covered_panels(panels, g, chi);
  const Eigen::Vector3d d = shaft_down_body(g);
  Eigen::VectorXd m = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(panels.size()));
  for (std::size_t j = 0; j < panels.size(); ++j)
    if (covered[j]) m(static_cast<Eigen::Index>(j)) = w * panels[j].normal.dot(d);
  return m;
}

RotorPlaneOperator::RotorPlaneOperator(const SourceBody& body, const RotorDiscGrid& grid)
    : grid_(grid), method_(body.method()) {
  if (grid_.radial_stations_m.empty()) throw std::invalid_argument("RotorPlaneOperator: no radial stations");
  for (std::size_t i = 0; i < grid_.radial_stations_m.size(); ++i)
    if (!(grid_.radial_stations_m[i] > (i ? grid_.radial_stations_m[i - 1] : 0.0)))
      throw std::invalid_argument("RotorPlaneOperator: radial stations must be positive and increasing");
  if (grid_.n_azimuth < 4) throw std::invalid_argument("RotorPlaneOperator: n_azimuth must be >= 4");
  if (grid_.n_skew < 2) throw std::invalid_argument("RotorPlaneOperator: n_skew must be >= 2");
  const auto& panels = body.panels();
  const Eigen::Index N = static_cast<Eigen::Index>(panels.size());
  const int n_cols = 6 + grid_.n_skew;
  dpsi_ = 2.0 * M_PI / grid_.n_azimuth;
  inv_dpsi_ = grid_.n_azimuth / (2.0 * M_PI);
  dchi_ = 0.5 * M_PI / (grid_.n_skew - 1);

  // Onset normal velocity per unit input: v_air (3 columns), omega (3), wake downwash per skew entry.
  // m = N v_air - (c x n) . omega + W(chi) w, since n.(omega x c) = omega.(c x n).
  Eigen::MatrixXd M(N, n_cols);
  for (Eigen::Index j = 0; j < N; ++j) {
    const Panel& p = panels[static_cast<std::size_t>(j)];
    M.block<1, 3>(j, 0) = p.normal.transpose();
    M.block<1, 3>(j, 3) = -p.centroid.cross(p.normal).transpose();
  }
  for (int s = 0; s < grid_.n_skew; ++s) M.col(6 + s) = wake_onset_normal(panels, grid_, skew_table_rad(s), 1.0);
  const Eigen::MatrixXd X = body.strengths(M);  // sigma per unit input (N x n_cols)

  const std::size_t n_radial = grid_.radial_stations_m.size();
  n_nodes_ = n_radial * static_cast<std::size_t>(grid_.n_azimuth);
  main_.assign(n_nodes_ * 18, 0.0);
  wake_.assign(static_cast<std::size_t>(grid_.n_skew) * n_nodes_ * 3, 0.0);
  const KernelOptions kernel = body.kernel();
  parallel_for(n_nodes_, [&](std::size_t node_index) {
    // Nodes azimuth-major, and within an azimuth each of the 18 (+ 3 per skew) map entries as a run over the radial
    // stations (header: main_, wake_): a blade's elements at one instant read contiguous runs, element-wise lanes.
    const int k = static_cast<int>(node_index / n_radial), i = static_cast<int>(node_index % n_radial);
    const Eigen::Vector3d P = disc_point_body(grid_, grid_.radial_stations_m[i], k * dpsi_);
    // Row block B_p (3 x N) of velocity per unit sigma, folded at once into G_p = B_p X.
    Eigen::Matrix<double, 3, Eigen::Dynamic> B(3, N);
    for (Eigen::Index j = 0; j < N; ++j) B.col(j) = source_velocity(panels[static_cast<std::size_t>(j)], P, kernel);
    const Eigen::Matrix<double, 3, Eigen::Dynamic> G = B * X;
    for (std::size_t e = 0; e < 18; ++e) main_[main_offset(i, k) + e * n_radial] = G.data()[e];
    for (int s = 0; s < grid_.n_skew; ++s)
      for (int r = 0; r < 3; ++r) wake_[wake_offset(s, i, k) + static_cast<std::size_t>(r) * n_radial] = G(r, 6 + s);
  });
}

double RotorPlaneOperator::skew_table_rad(int s) const { return s * dchi_; }

void RotorPlaneOperator::prepare(FuselageOnset& o) const {
  const double x = std::clamp(o.wake_skew_rad, 0.0, 0.5 * M_PI) / dchi_;
  int s = static_cast<int>(x);
  if (s >= grid_.n_skew - 1) s = grid_.n_skew - 2;
  o.skew_index = s;
  o.skew_weight = x - s;
  o.input = {o.v_air_body.x(), o.v_air_body.y(), o.v_air_body.z(), o.omega_body.x(), o.omega_body.y(),
             o.omega_body.z(), o.w_wake_m_s * (1.0 - o.skew_weight), o.w_wake_m_s * o.skew_weight};
}

namespace {
// Station lanes of the row lookup: L is double, or a GCC vector of 2 or 4 doubles. Each lane performs the
// per-element lookup's operations in its order (apply_node: node k0 then k1; no FMA: the build does not enable
// it, and the AVX2 function below enables AVX2 only), so every width gives the same bits.
using math::load_lanes;
using math::store_lanes;
template <class L>
inline L splat(double a) {
  return L{} + a;  // every lane a (for L = double, 0 + a is a exactly)
}

struct NodeRuns {  // one azimuth node's runs of one row over the stations
  const double* map;      // [G_V G_omega]'s first entry (the others at strides of 3 nr)
  const double* wake_lo;  // G_w at the skew bracket's lower entry
  const double* wake_hi;  // and at its upper one
};
struct RowRuns {  // the bracketing nodes' runs and the onset's weights
  NodeRuns node[2];
  std::size_t nr;
  const double* u;  // the onset's 8 inputs
  double s0, t;
};

// One node's sum at stations i..: the map's six columns, then the two skew columns (apply_node's order). The inputs
// are passed as values, not an array: the 4-lane instance then keeps them in registers.
// always_inline: the 4-lane instance must be compiled inside the target("avx2") caller, never as an SSE2 function.
template <class L>
__attribute__((always_inline)) inline L node_lanes(const double* g, const double* a, const double* b, std::size_t nr,
                                                   std::size_t i, L U0, L U1, L U2, L U3, L U4, L U5, L U6, L U7) {
  L acc = splat<L>(0.0);
  acc += load_lanes<L>(g + i) * U0;
  acc += load_lanes<L>(g + 3 * nr + i) * U1;
  acc += load_lanes<L>(g + 6 * nr + i) * U2;
  acc += load_lanes<L>(g + 9 * nr + i) * U3;
  acc += load_lanes<L>(g + 12 * nr + i) * U4;
  acc += load_lanes<L>(g + 15 * nr + i) * U5;
  acc += load_lanes<L>(a + i) * U6 + load_lanes<L>(b + i) * U7;
  return acc;
}

// [G_V G_omega] (3 x 6, column-major) times (v_air, omega), plus the two bracketing skew columns of G_w
// weighted by the downwash, added to out scaled: the element lookup's node (node_lanes with one lane).
// Entry e of the node's [G_V G_omega] at g[e * stride], its wake columns' row r at w0[r * stride], w1[r * stride].
inline void apply_node(const double* g, const double* w0, const double* w1, std::size_t stride, const FuselageOnset& o,
                       double scale, double* out) {
  const double* u = o.input.data();
  for (std::size_t r = 0; r < 3; ++r)
    out[r] += scale * node_lanes<double>(g + r * stride, w0 + r * stride, w1 + r * stride, stride, 0, u[0], u[1], u[2],
                                         u[3], u[4], u[5], u[6], u[7]);
}

template <class L>
__attribute__((always_inline)) inline void row_lanes(const RowRuns& q, std::size_t i, double* v) {
  const L U0 = splat<L>(q.u[0]), U1 = splat<L>(q.u[1]), U2 = splat<L>(q.u[2]), U3 = splat<L>(q.u[3]),
          U4 = splat<L>(q.u[4]), U5 = splat<L>(q.u[5]), U6 = splat<L>(q.u[6]), U7 = splat<L>(q.u[7]);
  const NodeRuns &n0 = q.node[0], &n1 = q.node[1];
  const L acc0 = node_lanes<L>(n0.map, n0.wake_lo, n0.wake_hi, q.nr, i, U0, U1, U2, U3, U4, U5, U6, U7);
  const L acc1 = node_lanes<L>(n1.map, n1.wake_lo, n1.wake_hi, q.nr, i, U0, U1, U2, U3, U4, U5, U6, U7);
  L w = splat<L>(0.0);  // as induced_velocity's Zero() and two accumulations (same bits)
  w += splat<L>(q.s0) * acc0;
  w += splat<L>(q.t) * acc1;
  store_lanes<L>(v + i, w);
}

#if defined(__SSE2__)
typedef double v2 __attribute__((vector_size(16)));
typedef double v4 __attribute__((vector_size(32)));
__attribute__((target("avx2"))) void row_avx2(const RowRuns& q, std::size_t n, double* v) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) row_lanes<v4>(q, i, v);
  for (; i + 2 <= n; i += 2) row_lanes<v2>(q, i, v);
  for (; i < n; ++i) row_lanes<double>(q, i, v);
}
#endif

void row_portable(const RowRuns& q, std::size_t n, double* v) {
  std::size_t i = 0;
#if defined(__SSE2__)
  for (; i + 2 <= n; i += 2) row_lanes<v2>(q, i, v);
#endif
  for (; i < n; ++i) row_lanes<double>(q, i, v);
}

// The azimuth bracket of psi: nodes k0, k1 and the weight t of k1. floor and wrap without libm or integer division
// on the usual path (0 <= psi < 2 pi).
inline void azimuth_bracket(double psi, double inv_dpsi, int n_azimuth, int& k0, int& k1, double& t) {
  const double x = psi * inv_dpsi;
  long k = static_cast<long>(x);
  if (x < static_cast<double>(k)) --k;
  t = x - static_cast<double>(k);
  if (k < 0 || k >= n_azimuth) {
    k %= n_azimuth;
    if (k < 0) k += n_azimuth;
  }
  k0 = static_cast<int>(k);
  k1 = k0 + 1 == n_azimuth ? 0 : k0 + 1;
}
}  // namespace

Eigen::Vector3d RotorPlaneOperator::induced_velocity_at_node(const FuselageOnset& o, int i, int k) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const std::size_t nr = grid_.radial_stations_m.size();
  apply_node(&main_[main_offset(i, k)], &wake_[wake_offset(o.skew_index, i, k)], &wake_[wake_offset(o.skew_index + 1, i, k)],
             nr, o, 1.0, v.data());
  return v;
}

Eigen::Vector3d RotorPlaneOperator::induced_velocity(const FuselageOnset& o, int i, double psi) const {
  int k0 = 0, k1 = 0;
  double t = 0.0;
  azimuth_bracket(psi, inv_dpsi_, grid_.n_azimuth, k0, k1, t);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const std::size_t nr = grid_.radial_stations_m.size();
  const int s = o.skew_index;
  apply_node(&main_[main_offset(i, k0)], &wake_[wake_offset(s, i, k0)], &wake_[wake_offset(s + 1, i, k0)], nr, o, 1.0 - t,
             v.data());
  apply_node(&main_[main_offset(i, k1)], &wake_[wake_offset(s, i, k1)], &wake_[wake_offset(s + 1, i, k1)], nr, o, t, v.data());
  return v;
}

bool RotorPlaneOperator::avx2_available() noexcept {
#if defined(__SSE2__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

void RotorPlaneOperator::induced_velocity_row(const FuselageOnset& o, int n, double psi, double* x, double* y, double* z,
                                              RowPath path) const {
  if (n < 0 || n > n_radial()) throw std::invalid_argument("RotorPlaneOperator::induced_velocity_row: n outside the stations");
  if (path == RowPath::Avx2 && !avx2_available())
    throw std::invalid_argument("RotorPlaneOperator::induced_velocity_row: the AVX2 path asked on a CPU without AVX2");
  const bool avx2 = path == RowPath::Avx2 || (path == RowPath::Auto && avx2_available());
  int k0 = 0, k1 = 0;
  double t = 0.0;
  azimuth_bracket(psi, inv_dpsi_, grid_.n_azimuth, k0, k1, t);
  const std::size_t nr = grid_.radial_stations_m.size();
  double* out[3] = {x, y, z};
  for (std::size_t r = 0; r < 3; ++r) {
    const auto node = [&](int k) -> NodeRuns {
      return {&main_[main_offset(0, k)] + r * nr, &wake_[wake_offset(o.skew_index, 0, k)] + r * nr,
              &wake_[wake_offset(o.skew_index + 1, 0, k)] + r * nr};
    };
    const RowRuns q{{node(k0), node(k1)}, nr, o.input.data(), 1.0 - t, t};
#if defined(__SSE2__)
    if (avx2) {
      row_avx2(q, static_cast<std::size_t>(n), out[r]);
      continue;
    }
#endif
    (void)avx2;
    row_portable(q, static_cast<std::size_t>(n), out[r]);
  }
}

Eigen::Vector3d RotorPlaneOperator::induced_velocity_at(const FuselageOnset& o, double r, double psi) const {
  const auto& rs = grid_.radial_stations_m;
  const int n = static_cast<int>(rs.size());
  if (n == 1 || r <= rs.front()) return induced_velocity(o, 0, psi);
  if (r >= rs.back()) return induced_velocity(o, n - 1, psi);
  const int i = static_cast<int>(std::upper_bound(rs.begin(), rs.end(), r) - rs.begin()) - 1;
  const double t = (r - rs[i]) / (rs[i + 1] - rs[i]);
  return (1.0 - t) * induced_velocity(o, i, psi) + t * induced_velocity(o, i + 1, psi);
}

Eigen::Matrix3d RotorPlaneOperator::G_V(int i, int k) const {
  const Eigen::Index nr = n_radial();
  return Eigen::Map<const Eigen::Matrix3d, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>(
      &main_[main_offset(i, k)], Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(3 * nr, nr));
}
Eigen::Matrix3d RotorPlaneOperator::G_omega(int i, int k) const {
  const Eigen::Index nr = n_radial();
  return Eigen::Map<const Eigen::Matrix3d, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>(
      &main_[main_offset(i, k) + 9 * static_cast<std::size_t>(nr)], Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(3 * nr, nr));
}
Eigen::Vector3d RotorPlaneOperator::G_w(int i, int k, int s) const {
  const Eigen::Index nr = n_radial();
  return Eigen::Map<const Eigen::Vector3d, 0, Eigen::InnerStride<Eigen::Dynamic>>(&wake_[wake_offset(s, i, k)],
                                                                                  Eigen::InnerStride<Eigen::Dynamic>(nr));
}

std::size_t RotorPlaneOperator::memory_bytes() const {
  return sizeof(*this) + (main_.capacity() + wake_.capacity() + grid_.radial_stations_m.capacity()) * sizeof(double);
}

}  // namespace rotorsim::panel
