// Build and run-time lookup of the rotor-plane operator (see rotor_plane_operator.hpp).
#include "rotorsim/panel/rotor_plane_operator.hpp"

#include "rotorsim/math/rotations.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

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
// [G_V G_omega] (3 x 6, column-major) times (v_air, omega), plus the two bracketing skew columns of G_w
// weighted by the downwash.
// Entry e of the node's [G_V G_omega] at g[e * stride], its wake columns' row r at w0[r * stride], w1[r * stride].
inline void apply_node(const double* g, const double* w0, const double* w1, std::size_t stride, const FuselageOnset& o,
                       double scale, double* out) {
  const double* u = o.input.data();
  for (std::size_t r = 0; r < 3; ++r) {
    double acc = 0.0;
    for (std::size_t c = 0; c < 6; ++c) acc += g[(3 * c + r) * stride] * u[c];
    acc += w0[r * stride] * u[6] + w1[r * stride] * u[7];
    out[r] += scale * acc;
  }
}

#if defined(__SSE2__)
typedef double v2 __attribute__((vector_size(16)));
inline v2 load2(const double* p) {
  v2 x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
inline void store2(double* p, v2 x) { std::memcpy(p, &x, sizeof x); }
#endif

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

void RotorPlaneOperator::induced_velocity_row(const FuselageOnset& o, int n, double psi, double* x, double* y,
                                              double* z) const {
  if (n < 0 || n > n_radial()) throw std::invalid_argument("RotorPlaneOperator::induced_velocity_row: n outside the stations");
  int k0 = 0, k1 = 0;
  double t = 0.0;
  azimuth_bracket(psi, inv_dpsi_, grid_.n_azimuth, k0, k1, t);
  const double s0 = 1.0 - t;
  const std::size_t nr = grid_.radial_stations_m.size();
  const double* u = o.input.data();
  const double u0 = u[0], u1 = u[1], u2 = u[2], u3 = u[3], u4 = u[4], u5 = u[5], u6 = u[6], u7 = u[7];
  double* out[3] = {x, y, z};
  // Station i of row r: apply_node's operations in its order, node k0 then k1 (element-wise lanes, no reassociation).
  for (std::size_t r = 0; r < 3; ++r) {
    const double* __restrict g0 = &main_[main_offset(0, k0)] + r * nr;
    const double* __restrict g1 = &main_[main_offset(0, k1)] + r * nr;
    const double* __restrict a0 = &wake_[wake_offset(o.skew_index, 0, k0)] + r * nr;
    const double* __restrict b0 = &wake_[wake_offset(o.skew_index + 1, 0, k0)] + r * nr;
    const double* __restrict a1 = &wake_[wake_offset(o.skew_index, 0, k1)] + r * nr;
    const double* __restrict b1 = &wake_[wake_offset(o.skew_index + 1, 0, k1)] + r * nr;
    double* __restrict v = out[r];
    const std::size_t c1 = 3 * nr, c2 = 6 * nr, c3 = 9 * nr, c4 = 12 * nr, c5 = 15 * nr;
    std::size_t i = 0;
#if defined(__SSE2__)
    // Two stations per operation (SSE2 lanes): each lane performs the scalar loop's operations in its order (no
    // FMA in this build), so the bits are the same.
    const v2 U0 = {u0, u0}, U1 = {u1, u1}, U2 = {u2, u2}, U3 = {u3, u3}, U4 = {u4, u4}, U5 = {u5, u5}, U6 = {u6, u6},
             U7 = {u7, u7}, S0 = {s0, s0}, T = {t, t};
    for (; i + 2 <= static_cast<std::size_t>(n); i += 2) {
      v2 acc0 = {0.0, 0.0};
      acc0 += load2(g0 + i) * U0;
      acc0 += load2(g0 + c1 + i) * U1;
      acc0 += load2(g0 + c2 + i) * U2;
      acc0 += load2(g0 + c3 + i) * U3;
      acc0 += load2(g0 + c4 + i) * U4;
      acc0 += load2(g0 + c5 + i) * U5;
      acc0 += load2(a0 + i) * U6 + load2(b0 + i) * U7;
      v2 acc1 = {0.0, 0.0};
      acc1 += load2(g1 + i) * U0;
      acc1 += load2(g1 + c1 + i) * U1;
      acc1 += load2(g1 + c2 + i) * U2;
      acc1 += load2(g1 + c3 + i) * U3;
      acc1 += load2(g1 + c4 + i) * U4;
      acc1 += load2(g1 + c5 + i) * U5;
      acc1 += load2(a1 + i) * U6 + load2(b1 + i) * U7;
      v2 w = {0.0, 0.0};
      w += S0 * acc0;
      w += T * acc1;
      store2(v + i, w);
    }
#endif
    for (; i < static_cast<std::size_t>(n); ++i) {
      double acc0 = 0.0;
      acc0 += g0[i] * u0;
      acc0 += g0[c1 + i] * u1;
      acc0 += g0[c2 + i] * u2;
      acc0 += g0[c3 + i] * u3;
      acc0 += g0[c4 + i] * u4;
      acc0 += g0[c5 + i] * u5;
      acc0 += a0[i] * u6 + b0[i] * u7;
      double acc1 = 0.0;
      acc1 += g1[i] * u0;
      acc1 += g1[c1 + i] * u1;
      acc1 += g1[c2 + i] * u2;
      acc1 += g1[c3 + i] * u3;
      acc1 += g1[c4 + i] * u4;
      acc1 += g1[c5 + i] * u5;
      acc1 += a1[i] * u6 + b1[i] * u7;
      double w = 0.0;  // as induced_velocity's Zero() and two accumulations (same bits)
      w += s0 * acc0;
      w += t * acc1;
      v[i] = w;
    }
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
