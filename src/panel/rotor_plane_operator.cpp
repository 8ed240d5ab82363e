// Build and run-time lookup of the rotor-plane operator (see rotor_plane_operator.hpp).
#include "rotorsim/panel/rotor_plane_operator.hpp"

#include "rotorsim/math/lanes.hpp"
#include "rotorsim/math/rotations.hpp"

#include <Eigen/Geometry>

#include <cmath>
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

HubAxesPoint hub_axes_point(const RotorDiscGrid& g, const Eigen::Vector3d& p_body_m) {
  const Eigen::Vector3d q = R_body_from_hub(g).transpose() * (p_body_m - g.hub_position_m);
  return {q.x(), q.y(), q.z()};
}

double wake_skew_tan(double chi) {
  const double c = std::cos(chi);
  return c < 1e-9 ? std::numeric_limits<double>::infinity() : std::sin(chi) / c;
}

double wake_edge_inset_m(const HubAxesPoint& p, double rotor_radius_m, double tan_chi) {
  if (p.depth_m <= 0.0 || std::isinf(tan_chi)) return -std::numeric_limits<double>::infinity();
  // Back up the column (axis cos chi z_hub - sin chi x_hub, downstream aft) to the disc plane: forward by depth tan chi.
  return rotor_radius_m - std::hypot(p.x_m + p.depth_m * tan_chi, p.y_m);
}

double wake_edge_inset_m(const RotorDiscGrid& g, double chi, const Eigen::Vector3d& p_body_m) {
  return wake_edge_inset_m(hub_axes_point(g, p_body_m), g.rotor_radius_m, wake_skew_tan(chi));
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
  // The run-time copies in single precision (header: induced_velocity_row): rounding each entry is a relative change of
  // at most 2^-24, far below the error of interpolating the field linearly between azimuth nodes.
  main_f_.assign(main_.begin(), main_.end());
  wake_f_.assign(wake_.begin(), wake_.end());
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
// Station lanes of the row lookup: L is float, or a GCC vector of 4 or 8 floats (single precision: the header's
// induced_velocity_row). A station's component is the sum of 16 terms, run_j[i] * w_j: the bracketing nodes' six [G_V G_omega] entries and two skew columns of G_w (node k0 then
// k1), each input already scaled by its node's azimuth weight (RowTerms). Every lane performs the same operations in
// the same order (one multiply, then 15 multiply-adds as a multiply and an add: no FMA, the build does not enable it
// and the AVX2 function below enables AVX2 only), so every width and blocking gives the same bits.
template <class L>
__attribute__((always_inline)) inline L broadcast(float a) {
  L v;
  for (std::size_t k = 0; k < sizeof(L) / sizeof(float); ++k) v[k] = a;  // a in every lane, bit for bit
  return v;
}
template <>
__attribute__((always_inline)) inline float broadcast<float>(float a) {
  return a;
}

constexpr int kTerms = 16;
struct RowTerms {  // one row's runs over the stations and their weights (the same for the three rows)
  const float* run[kTerms];
  const float* w;
};

// The 16 weights: the onset's 8 inputs times the weight of node k0 (1 - t), then times that of k1 (t).
inline void bracket_weights(const FuselageOnset& o, double t, float* w) {
  const double s0 = 1.0 - t;
  for (int e = 0; e < 8; ++e) {
    w[e] = static_cast<float>(s0 * o.input[static_cast<std::size_t>(e)]);
    w[8 + e] = static_cast<float>(t * o.input[static_cast<std::size_t>(e)]);
  }
}

#if defined(__SSE2__)
typedef float v4 __attribute__((vector_size(16)));
typedef float v8 __attribute__((vector_size(32)));
#endif
using math::load_lanes;
// The lanes' sums widened to the double outputs (exact).
template <class L>
__attribute__((always_inline)) inline void store_widened(double* out, L v) {
  for (std::size_t k = 0; k < sizeof(L) / sizeof(float); ++k) out[k] = static_cast<double>(v[k]);
}
template <>
__attribute__((always_inline)) inline void store_widened<float>(double* out, float v) {
  *out = static_cast<double>(v);
}

// Stations i .. i + B lanes: per lane vector two accumulators, node k0's eight terms and node k1's, added at the end.
// Each accumulator's additions are a chain of dependent operations; with 2 B chains of 7 additions in flight the block
// runs near the arithmetic's throughput instead of one long chain's latency (a 20-station row is one block of five).
// always_inline: the 4-lane instances must be compiled inside the target("avx2") caller, never as SSE2 functions.
constexpr int kMaxBlock = 5;  // 2 x 5 accumulators, two weights and the products fit the 16 vector registers
template <class L, int B>
__attribute__((always_inline)) inline void row_block(const RowTerms& q, std::size_t i, double* v) {
  constexpr std::size_t W = sizeof(L) / sizeof(float);
  constexpr int kHalf = kTerms / 2;
  L a[B], c[B];  // fully unrolled below, so the accumulators live in registers
  {
    const L wa = broadcast<L>(q.w[0]), wc = broadcast<L>(q.w[kHalf]);
#pragma GCC unroll 8
    for (int b = 0; b < B; ++b) {
      a[b] = load_lanes<L>(q.run[0] + i + b * W) * wa;
      c[b] = load_lanes<L>(q.run[kHalf] + i + b * W) * wc;
    }
  }
  for (int j = 1; j < kHalf; ++j) {
    const L wa = broadcast<L>(q.w[j]), wc = broadcast<L>(q.w[kHalf + j]);
#pragma GCC unroll 8
    for (int b = 0; b < B; ++b) {
      a[b] += load_lanes<L>(q.run[j] + i + b * W) * wa;
      c[b] += load_lanes<L>(q.run[kHalf + j] + i + b * W) * wc;
    }
  }
#pragma GCC unroll 8
  for (int b = 0; b < B; ++b) store_widened<L>(v + i + b * W, a[b] + c[b]);
}

// Stations [0, n) in blocks of up to kMaxBlock lane vectors, the rest in smaller lane widths down to one station
// (whatever the width and the blocking, a station's arithmetic is the same).
template <class L>
__attribute__((always_inline)) inline std::size_t row_blocks(const RowTerms& q, std::size_t n, double* v) {
  constexpr std::size_t W = sizeof(L) / sizeof(float);
  std::size_t i = 0;
  for (; i + kMaxBlock * W <= n; i += kMaxBlock * W) row_block<L, kMaxBlock>(q, i, v);
  switch ((n - i) / W) {
    case 4: row_block<L, 4>(q, i, v); break;
    case 3: row_block<L, 3>(q, i, v); break;
    case 2: row_block<L, 2>(q, i, v); break;
    case 1: row_block<L, 1>(q, i, v); break;
    default: break;
  }
  return i + (n - i) / W * W;
}

#if defined(__SSE2__)
// The three rows (x, y, z) in one call.
__attribute__((target("avx2"))) void rows_avx2(const RowTerms* q, std::size_t n, double* const* v) {
  for (int r = 0; r < 3; ++r) {
    std::size_t i = row_blocks<v8>(q[r], n, v[r]);
    if (i + 4 <= n) {
      row_block<v4, 1>(q[r], i, v[r]);
      i += 4;
    }
    for (; i < n; ++i) row_block<float, 1>(q[r], i, v[r]);
  }
}
#endif

void rows_portable(const RowTerms* q, std::size_t n, double* const* v) {
  for (int r = 0; r < 3; ++r) {
    std::size_t i = 0;
#if defined(__SSE2__)
    i = row_blocks<v4>(q[r], n, v[r]);
#endif
    for (; i < n; ++i) row_block<float, 1>(q[r], i, v[r]);
  }
}

// Row r's 16 runs (station 0) at the bracketing nodes: the node's map entry (row r, column c) sits at (3c + r) nr from its
// first entry, the skew columns' row r at r nr (the layouts of main_ and wake_).
struct NodeStart {
  const float* map;
  const float* wake_lo;
  const float* wake_hi;
};
inline RowTerms row_terms(const NodeStart& n0, const NodeStart& n1, std::size_t nr, std::size_t r, const float* w) {
  RowTerms q{};
  const NodeStart* nodes[2] = {&n0, &n1};
  for (int k = 0; k < 2; ++k) {
    for (std::size_t c = 0; c < 6; ++c) q.run[8 * k + static_cast<int>(c)] = nodes[k]->map + (3 * c + r) * nr;
    q.run[8 * k + 6] = nodes[k]->wake_lo + r * nr;
    q.run[8 * k + 7] = nodes[k]->wake_hi + r * nr;
  }
  q.w = w;
  return q;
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
  // [G_V G_omega] (3 x 6, column-major) times (v_air, omega), then the two bracketing skew columns of G_w weighted by
  // the downwash.
  const std::size_t nr = grid_.radial_stations_m.size();
  const double* g = &main_[main_offset(i, k)];
  const double* lo = &wake_[wake_offset(o.skew_index, i, k)];
  const double* hi = &wake_[wake_offset(o.skew_index + 1, i, k)];
  const double* u = o.input.data();
  Eigen::Vector3d v;
  for (std::size_t r = 0; r < 3; ++r) {
    double acc = g[r * nr] * u[0];
    for (std::size_t c = 1; c < 6; ++c) acc += g[(3 * c + r) * nr] * u[c];
    v[static_cast<Eigen::Index>(r)] = acc + lo[r * nr] * u[6] + hi[r * nr] * u[7];
  }
  return v;
}

Eigen::Vector3d RotorPlaneOperator::induced_velocity(const FuselageOnset& o, int i, double psi) const {
  int k0 = 0, k1 = 0;
  double t = 0.0;
  azimuth_bracket(psi, inv_dpsi_, grid_.n_azimuth, k0, k1, t);
  const std::size_t nr = grid_.radial_stations_m.size();
  const int s = o.skew_index;
  float w[kTerms];
  bracket_weights(o, t, w);
  // The runs start at station i: row_block's one-lane instance, the row lookup's arithmetic for this station.
  const NodeStart n0{&main_f_[main_offset(i, k0)], &wake_f_[wake_offset(s, i, k0)], &wake_f_[wake_offset(s + 1, i, k0)]};
  const NodeStart n1{&main_f_[main_offset(i, k1)], &wake_f_[wake_offset(s, i, k1)], &wake_f_[wake_offset(s + 1, i, k1)]};
  double v[3];
  for (std::size_t r = 0; r < 3; ++r) row_block<float, 1>(row_terms(n0, n1, nr, r, w), 0, v + r);
  return {v[0], v[1], v[2]};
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
  const int s = o.skew_index;
  float w[kTerms];
  bracket_weights(o, t, w);
  const NodeStart n0{&main_f_[main_offset(0, k0)], &wake_f_[wake_offset(s, 0, k0)], &wake_f_[wake_offset(s + 1, 0, k0)]};
  const NodeStart n1{&main_f_[main_offset(0, k1)], &wake_f_[wake_offset(s, 0, k1)], &wake_f_[wake_offset(s + 1, 0, k1)]};
  double* const out[3] = {x, y, z};
  const RowTerms q[3] = {row_terms(n0, n1, nr, 0, w), row_terms(n0, n1, nr, 1, w), row_terms(n0, n1, nr, 2, w)};
#if defined(__SSE2__)
  if (avx2) {
    rows_avx2(q, static_cast<std::size_t>(n), out);
    return;
  }
#endif
  (void)avx2;
  rows_portable(q, static_cast<std::size_t>(n), out);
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
  return sizeof(*this) + (main_.capacity() + wake_.capacity() + grid_.radial_stations_m.capacity()) * sizeof(double) +
         (main_f_.capacity() + wake_f_.capacity()) * sizeof(float);
}

}  // namespace rotorsim::panel
