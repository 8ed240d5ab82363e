// The precomputed rotor-plane operator (DESIGN.md "Fuselage flow"): on a grid of disc points (blade
// radial stations x an azimuth grid, hub axes placed on the body) the fuselage-induced velocity is
//   v(r_i, psi_k) = G_V v_air + G_omega omega + G_w(chi) w_wake          (body axes, m/s)
// because the source strengths are linear in the onset (paper eqs 8-12) and the induced velocity is
// linear in them. Built once at start-up; run-time lookups interpolate in azimuth (and optionally in
// radius), allocate nothing and cost O(1), independent of the panel count. No panels x points
// storage is kept after the build.
#pragma once

#include "rotorsim/math/aligned_allocator.hpp"
#include "rotorsim/panel/source_body.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace rotorsim::panel {

// Where the disc grid sits and what the wake column covers.
struct RotorDiscGrid {
  std::vector<double> radial_stations_m;   // increasing, in (0, rotor_radius_m]
  int n_azimuth = 72;                      // psi_k = 2 pi k / n_azimuth
  double rotor_radius_m = 1.0;
  Eigen::Vector3d hub_position_m = Eigen::Vector3d::Zero();  // body axes
  double shaft_tilt_forward_rad = 0.0;     // shaft top tilted forward (hub axes = body turned by this)
  bool counterclockwise_from_above = true; // azimuth measured from aft towards starboard (else port)
  int n_skew = 19;                         // wake-skew table over [0, 90 deg], uniform
};

// Body-axes position of the disc point at radius r and blade azimuth psi (0 = aft).
Eigen::Vector3d disc_point_body(const RotorDiscGrid& grid, double r_m, double psi_rad);
// Unit vector down the shaft (hub z) in body axes: the direction of the rotor downwash.
Eigen::Vector3d shaft_down_body(const RotorDiscGrid& grid);

// Panels inside the time-averaged wake column at skew chi (paper §2.4.3): the disc swept along the
// skewed axis cos(chi) z_hub - sin(chi) x_hub (downstream, aft); only points below the disc plane count.
// At chi -> 90 deg the column no longer reaches the body and only the free stream remains.
std::vector<char> wake_covered_panels(const std::vector<Panel>& panels, const RotorDiscGrid& grid, double chi_rad);
// The same test for one point (body axes): below the disc and inside the column swept along the skewed axis.
bool wake_covers_point(const RotorDiscGrid& grid, double chi_rad, const Eigen::Vector3d& p_body_m);
// How far inside the column's edge the point is, m: R minus the distance from the axis of the point carried back
// along the skewed column to the disc plane (negative outside the column; -infinity above the disc or at
// chi -> 90 deg). wake_covers_point is this >= 0.
double wake_edge_inset_m(const RotorDiscGrid& grid, double chi_rad, const Eigen::Vector3d& p_body_m);
// The same in two parts, for points fixed in the body and tested every frame: the point in hub axes once (x
// forward, y starboard, depth down the shaft, from the hub), then per frame only the column's shift d tan(chi).
struct HubAxesPoint {
  double x_m = 0.0, y_m = 0.0, depth_m = 0.0;
};
HubAxesPoint hub_axes_point(const RotorDiscGrid& grid, const Eigen::Vector3d& p_body_m);
// tan(chi), +infinity where the column lies in the disc plane (cos chi < 1e-9).
double wake_skew_tan(double chi_rad);
// R - |(x + depth tan chi, y)|: -infinity above the disc (depth <= 0) or for an infinite tan_chi.
double wake_edge_inset_m(const HubAxesPoint& p, double rotor_radius_m, double tan_chi);

// Onset normal velocity of the wake downwash w (m/s, along shaft_down_body) on the covered panels.
Eigen::VectorXd wake_onset_normal(const std::vector<Panel>& panels, const RotorDiscGrid& grid, double chi_rad,
                                  double w_wake_m_s);

// What the run-time lookup needs for one frame: the onset and the skew-table bracket.
struct FuselageOnset {
  Eigen::Vector3d v_air_body = Eigen::Vector3d::Zero();   // air velocity relative to the body at its origin, m/s
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();   // body angular velocity, rad/s
  double w_wake_m_s = 0.0;  // time-averaged wake downwash on the covered panels, m/s along the shaft (down)
  double wake_skew_rad = 0.0;
  int skew_index = 0;       // set by RotorPlaneOperator::prepare
  double skew_weight = 0.0;
  std::array<double, 8> input{};  // set by prepare: v_air, omega, and the downwash split over the skew bracket
};

class RotorPlaneOperator {
 public:
  RotorPlaneOperator() = default;
  RotorPlaneOperator(const SourceBody& body, const RotorDiscGrid& grid);

  const RotorDiscGrid& grid() const { return grid_; }
  SourceMethod method() const { return method_; }
  int n_radial() const { return static_cast<int>(grid_.radial_stations_m.size()); }
  int n_azimuth() const { return grid_.n_azimuth; }

  // Fills the skew bracket and the input vector of `onset` (skew clamped to [0, 90 deg]); call once per
  // frame, after changing the onset, before the lookups. No allocation.
  void prepare(FuselageOnset& onset) const;
  // Induced velocity (body axes, m/s) at radial station i and any azimuth (periodic linear interpolation: each
  // bracketing node's maps applied to the inputs scaled by that node's weight, 1 - t and t, node k0's eight terms summed
  // apart from node k1's and the two sums added).
  Eigen::Vector3d induced_velocity(const FuselageOnset& onset, int i_radial, double psi_rad) const;
  // The same at the radial stations 0 .. n-1 of one azimuth (the elements of a blade whose element radii are the
  // stations), into x, y, z [0..n): station i gets exactly induced_velocity(onset, i, psi_rad), bit for bit (the same
  // operations in the same order, done station-wise in vector lanes); the azimuth bracket is found once, no call per
  // element. No allocation. std::invalid_argument unless 0 <= n <= n_radial().
  // The interpolating lookups (this, induced_velocity and induced_velocity_at) compute in single precision: the maps'
  // float copies times the inputs rounded to float, summed in float, widened to double at the end. Per component the
  // error is at most about 20 u sum|term| (u = 2^-24; measured at most 0.17 of that bound, about 1e-7 of the induced
  // velocity), far below the error of interpolating the field linearly in azimuth; it halves the bytes and the vector
  // operations of the frame's lookup (docs/performance.md). The node lookup and the accessors stay in double.
  // Eight stations per operation where the CPU has AVX2 (chosen at run time; the build stays SSE2), four otherwise:
  // the same lane-wise operations without FMA, so every path gives the same bits. Up to five lane vectors of stations
  // are summed side by side, and the maps are stored on 64-byte boundaries so that no vector load splits a cache line.
  // `path` forces one (tests, benchmarks); std::invalid_argument for Avx2 on a CPU without it.
  enum class RowPath { Auto, Portable, Avx2 };
  void induced_velocity_row(const FuselageOnset& onset, int n, double psi_rad, double* x, double* y, double* z,
                            RowPath path = RowPath::Auto) const;
  static bool avx2_available() noexcept;
  // Same at any radius (linear between stations, held outside them) and azimuth.
  Eigen::Vector3d induced_velocity_at(const FuselageOnset& onset, double r_m, double psi_rad) const;
  // At a grid node, no interpolation.
  Eigen::Vector3d induced_velocity_at_node(const FuselageOnset& onset, int i_radial, int i_azimuth) const;

  // The maps at a node (body axes): G_V, G_omega and the wake column G_w at skew-table entry j.
  Eigen::Matrix3d G_V(int i_radial, int i_azimuth) const;
  Eigen::Matrix3d G_omega(int i_radial, int i_azimuth) const;
  Eigen::Vector3d G_w(int i_radial, int i_azimuth, int i_skew) const;
  double skew_table_rad(int i_skew) const;

  std::size_t memory_bytes() const;

 private:
  // Offsets of a node's first entry; its entry e (0..17) of [G_V G_omega] and row r of G_w follow at strides of
  // n_radial (the layout of main_ and wake_ below).
  std::size_t main_offset(int i_radial, int i_azimuth) const {
    return static_cast<std::size_t>(i_azimuth) * 18 * grid_.radial_stations_m.size() + static_cast<std::size_t>(i_radial);
  }
  std::size_t wake_offset(int i_skew, int i_radial, int i_azimuth) const {
    return (static_cast<std::size_t>(i_skew) * static_cast<std::size_t>(grid_.n_azimuth) + static_cast<std::size_t>(i_azimuth)) *
               3 * grid_.radial_stations_m.size() +
           static_cast<std::size_t>(i_radial);
  }
  RotorDiscGrid grid_;
  SourceMethod method_ = SourceMethod::Direct;
  std::size_t n_nodes_ = 0;
  // Per azimuth k, per entry e of [G_V G_omega] (3 x 6 column-major), the n_radial stations: [(k 18 + e) n_radial + i].
  std::vector<double, math::AlignedAllocator<double>> main_;
  // Per skew entry s, per azimuth k, per row r of G_w, the stations: [((s n_azimuth + k) 3 + r) n_radial + i].
  std::vector<double, math::AlignedAllocator<double>> wake_;
  // The same maps in single precision, what the interpolating lookups read and compute with (induced_velocity, _row,
  // _at; see induced_velocity_row). The node lookup and the accessors read the double maps above.
  std::vector<float, math::AlignedAllocator<float>> main_f_;
  std::vector<float, math::AlignedAllocator<float>> wake_f_;
  double dpsi_ = 0.0, inv_dpsi_ = 0.0, dchi_ = 0.0;
};

}  // namespace rotorsim::panel
