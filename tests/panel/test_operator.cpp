// The precomputed rotor-plane operator against the direct panel sum (both methods), its azimuth
// interpolation, the wake-column coverage, memory independent of the panel count, and an
// allocation-free, deterministic run-time lookup.
#include "alloc_counter.hpp"

#include "rotorsim/panel/rotor_plane_operator.hpp"
#include "rotorsim/panel/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

using namespace rotorsim::panel;
using Eigen::Vector3d;

namespace {

// A 4:1 spheroid fuselage (x forward) with a disc of radius 1.2 above it, tilted 5 deg forward.
std::vector<Panel> body_panels(int na, int nr) {
  SurfaceMesh m = make_ellipsoid(na, nr, 1.0, 0.25, 0.25);
  MeshReport rep;
  return build_panels(m, &rep);
}

RotorDiscGrid disc() {
  RotorDiscGrid g;
  g.rotor_radius_m = 1.2;
  for (int i = 0; i < 6; ++i) g.radial_stations_m.push_back(0.2 + 0.18 * i);
  g.n_azimuth = 24;
  g.hub_position_m = {0.1, 0.0, -0.5};
  g.shaft_tilt_forward_rad = 5.0 * M_PI / 180.0;
  g.n_skew = 10;
  return g;
}

// The direct sum: sigma from the onset (free stream, rotation, wake on the covered panels), then
// the velocity summed over the panels at the disc point.
Vector3d direct_sum(const SourceBody& body, const RotorDiscGrid& g, const FuselageOnset& o, double r, double psi) {
  Eigen::VectorXd m = body.onset_normal(o.v_air_body, o.omega_body) +
                      wake_onset_normal(body.panels(), g, o.wake_skew_rad, o.w_wake_m_s);
  return body.induced_velocity(disc_point_body(g, r, psi), body.strengths(m));
}

// The interpolating lookups compute in single precision (rotor_plane_operator.hpp): each of the 16 terms rounds its map
// entry, its weight and its product, and the sum of 16 rounds 15 times, so per component |error| <= 18 u sum|term| with
// u = 2^-24 (the summation bound gamma_n sum|x_i|; 20 u below for the widening and the weights' double products).
// sum|term| at one node k, the downwash split over the skew bracket (js, weight sw), as the lookup splits it.
Vector3d abs_terms(const RotorPlaneOperator& op, const FuselageOnset& o, int i, int k) {
  const double dchi = op.skew_table_rad(1) - op.skew_table_rad(0);
  const int js = std::min(static_cast<int>(o.wake_skew_rad / dchi), op.grid().n_skew - 2);
  const double sw = o.wake_skew_rad / dchi - js;
  return op.G_V(i, k).cwiseAbs() * o.v_air_body.cwiseAbs() + op.G_omega(i, k).cwiseAbs() * o.omega_body.cwiseAbs() +
         std::abs(o.w_wake_m_s) * ((1.0 - sw) * op.G_w(i, k, js).cwiseAbs() + sw * op.G_w(i, k, js + 1).cwiseAbs());
}
constexpr double kSingleBound = 20.0 * 5.9604644775390625e-8;  // 20 u, u = 2^-24

}  // namespace

TEST(RotorPlaneOperator, ReproducesTheDirectPanelSumForBothMethods) {
  const auto panels = body_panels(12, 16);
  const RotorDiscGrid g = disc();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (SourceMethod method : {SourceMethod::Direct, SourceMethod::Neumann}) {
    const SourceBody body(panels, method);
    const RotorPlaneOperator op(body, g);
    double worst = 0.0, worst_single = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      FuselageOnset o;
      o.v_air_body = Vector3d(-30.0 + 5 * u(rng), 5 * u(rng), 5 * u(rng));
      o.omega_body = Vector3d(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
      o.w_wake_m_s = 10.0 + 5 * u(rng);
      const int s = trial % g.n_skew;
      o.wake_skew_rad = op.skew_table_rad(s);
      op.prepare(o);
      const int i = static_cast<int>(rng() % g.radial_stations_m.size()), k = static_cast<int>(rng() % g.n_azimuth);
      const Vector3d ref = direct_sum(body, g, o, g.radial_stations_m[i], 2 * M_PI * k / g.n_azimuth);
      const Vector3d got = op.induced_velocity_at_node(o, i, k);
      const Vector3d got_psi = op.induced_velocity(o, i, 2 * M_PI * k / g.n_azimuth);
      worst = std::max(worst, (got - ref).norm() / ref.norm());
      // The interpolating lookup at the node, in single precision: within its rounding bound of the double node.
      const Vector3d bound = kSingleBound * abs_terms(op, o, i, k);
      worst_single = std::max(worst_single, ((got_psi - got).cwiseAbs().array() / bound.array()).maxCoeff());
    }
    std::printf("operator vs direct panel sum (%s, %zu panels, 20 random nodes and onsets): worst relative "
                "difference %.2e (tol 1e-10); the single-precision lookup at the node against it: %.2f of its rounding "
                "bound (tol 1)\n", to_string(method), panels.size(), worst, worst_single);
    EXPECT_LT(worst, 1e-10);
    EXPECT_LT(worst_single, 1.0);
  }
}

TEST(RotorPlaneOperator, InterpolatesLinearlyInAzimuthAndSkew) {
  const auto panels = body_panels(10, 12);
  const RotorDiscGrid g = disc();
  const SourceBody body(panels, SourceMethod::Neumann);
  const RotorPlaneOperator op(body, g);
  FuselageOnset o;
  o.v_air_body = {-25.0, 2.0, 3.0};
  o.omega_body = {0.1, -0.2, 0.05};
  o.w_wake_m_s = 8.0;
  const double dpsi = 2 * M_PI / g.n_azimuth, dchi = op.skew_table_rad(1);
  o.wake_skew_rad = 3.3 * dchi;
  op.prepare(o);
  EXPECT_EQ(o.skew_index, 3);
  EXPECT_NEAR(o.skew_weight, 0.3, 1e-12);
  const double psi = 2 * M_PI - 0.4 * dpsi;  // between the last node and node 0 (wrap-around)
  FuselageOnset a = o, b = o;
  a.wake_skew_rad = 3 * dchi;
  b.wake_skew_rad = 4 * dchi;
  op.prepare(a);
  op.prepare(b);
  const auto at = [&](const FuselageOnset& x, int k) {
    return direct_sum(body, g, x, g.radial_stations_m[2], k * dpsi);
  };
  const Vector3d ref = 0.7 * (0.4 * at(a, g.n_azimuth - 1) + 0.6 * at(a, 0)) + 0.3 * (0.4 * at(b, g.n_azimuth - 1) + 0.6 * at(b, 0));
  const Vector3d got = op.induced_velocity(o, 2, psi);
  // Tolerance: the build's 1e-10 plus the single-precision lookup's rounding bound at the two nodes.
  const Vector3d bound = kSingleBound * (0.4 * abs_terms(op, o, 2, g.n_azimuth - 1) + 0.6 * abs_terms(op, o, 2, 0)) +
                         Vector3d::Constant(1e-10 * ref.norm());
  const double err = ((got - ref).cwiseAbs().array() / bound.array()).maxCoeff();
  std::printf("azimuth wrap-around and skew interpolation: relative difference %.2e, %.2f of the tolerance (the "
              "single-precision rounding bound + 1e-10)\n", (got - ref).norm() / ref.norm(), err);
  EXPECT_LT(err, 1.0);
  // Radial interpolation halfway between stations 1 and 2.
  const double rm = 0.5 * (g.radial_stations_m[1] + g.radial_stations_m[2]);
  const Vector3d vr = op.induced_velocity_at(o, rm, psi), v1 = op.induced_velocity(o, 1, psi), v2 = op.induced_velocity(o, 2, psi);
  EXPECT_LT((vr - 0.5 * (v1 + v2)).norm(), 1e-12 * v1.norm());
}

TEST(RotorPlaneOperator, WakeColumnCoversThePanelsBelowTheDiscAndMissesThemAtLargeSkew) {
  const auto panels = body_panels(12, 16);
  RotorDiscGrid g = disc();
  g.shaft_tilt_forward_rad = 0.0;
  const auto count = [&](double chi) {
    const auto c = wake_covered_panels(panels, g, chi);
    return std::count(c.begin(), c.end(), 1);
  };
  // Hover: the column (radius 1.2, centred 0.1 m ahead of the body centre) covers the whole 2 m body
  // except what lies beyond the disc edge at x > 1.3 or x < -1.1: every panel here.
  const std::size_t n0 = count(0.0), n45 = count(M_PI / 4), n89 = count(89.0 * M_PI / 180.0);
  std::printf("wake column covers %zu (chi 0), %zu (chi 45 deg), %zu (chi 89 deg) of %zu panels\n", n0, n45, n89,
              panels.size());
  EXPECT_EQ(n0, panels.size());
  EXPECT_LT(n45, n0);
  EXPECT_EQ(n89, 0u);
}

TEST(RotorPlaneOperator, MemoryDoesNotGrowWithThePanelCount) {
  const RotorDiscGrid g = disc();
  const RotorPlaneOperator a(SourceBody(body_panels(8, 8), SourceMethod::Direct), g);
  const RotorPlaneOperator b(SourceBody(body_panels(16, 24), SourceMethod::Direct), g);
  std::printf("operator memory: %zu bytes (64 panels), %zu bytes (384 panels)\n", a.memory_bytes(), b.memory_bytes());
  EXPECT_EQ(a.memory_bytes(), b.memory_bytes());
  // The maps in double (node lookup, accessors) and their single-precision copies (the interpolating lookups).
  EXPECT_LT(a.memory_bytes(), 6u * 24u * 3u * (6u + 10u) * (sizeof(double) + sizeof(float)) + 1024u);
}

TEST(RotorPlaneOperator, LookupAllocatesNothingAndIsDeterministic) {
  const RotorDiscGrid g = disc();
  const RotorPlaneOperator op(SourceBody(body_panels(10, 12), SourceMethod::Neumann), g);
  FuselageOnset o;
  o.v_air_body = {-40.0, 1.0, 2.0};
  o.omega_body = {0.2, 0.1, -0.1};
  o.w_wake_m_s = 6.0;
  o.wake_skew_rad = 1.0;
  const auto sweep = [&] {
    Vector3d acc = Vector3d::Zero();
    FuselageOnset x = o;
    op.prepare(x);
    for (int step = 0; step < 500; ++step)
      for (int i = 0; i < op.n_radial(); ++i) acc += op.induced_velocity(x, i, 0.0871 * step + 0.3 * i);
    acc += op.induced_velocity_at(x, 0.77, 2.0);
    return acc;
  };
  const Vector3d first = sweep();
  Vector3d second;
  {
    rotorsim::test::AllocationCounter c;
    second = sweep();
    EXPECT_EQ(c.count(), 0u);
  }
  EXPECT_EQ(first, second);  // bit-identical
}

// induced_velocity_row (a blade's elements in one call, used by rotor_step) against induced_velocity station by
// station: the same operations in the same order, so every component is compared bit for bit (==), at azimuths on
// and between the nodes, wrapped (negative, beyond 2 pi), every skew bracket, the full row and a shorter one; it
// allocates nothing and refuses a row longer than the stations. G_V, G_omega, G_w read back from the storage layout
// against the lookup at a node with unit inputs (a second path to the same entries).
TEST(RotorPlaneOperator, RowLookupEqualsTheElementLookupBitForBit) {
  const RotorDiscGrid g = disc();
  const RotorPlaneOperator op(SourceBody(body_panels(10, 12), SourceMethod::Neumann), g);
  const int nr = op.n_radial();
  std::vector<double> x(static_cast<std::size_t>(nr)), y(x), z(x), xp(x), yp(x), zp(x);
  long compared = 0, differ = 0, path_compared = 0, path_differ = 0;
  const bool avx2 = RotorPlaneOperator::avx2_available();
  for (int s = 0; s <= 20; ++s) {
    FuselageOnset o;
    o.v_air_body = {-40.0 + s, 1.0 - 0.1 * s, 2.0};
    o.omega_body = {0.2, 0.1 * s, -0.1};
    o.w_wake_m_s = 6.0 + 0.3 * s;
    o.wake_skew_rad = 0.5 * M_PI * s / 20.0;
    op.prepare(o);
    for (int step = -40; step < 400; ++step) {
      const double psi = step % 7 == 0 ? 2.0 * M_PI * step / op.n_azimuth() : 0.0871 * step + 0.013 * s;
      const int n = step % 5 == 0 ? nr - 2 : nr;
      {
        rotorsim::test::AllocationCounter c;
        op.induced_velocity_row(o, n, psi, x.data(), y.data(), z.data());
        ASSERT_EQ(c.count(), 0u);
      }
      // The other path (portable SSE2 where the default is AVX2, and the reverse) gives the same bits.
      op.induced_velocity_row(o, n, psi, xp.data(), yp.data(), zp.data(),
                              avx2 ? RotorPlaneOperator::RowPath::Portable : RotorPlaneOperator::RowPath::Auto);
      for (int e = 0; e < n; ++e) {
        const std::size_t k = static_cast<std::size_t>(e);
        path_differ += (xp[k] != x[k]) + (yp[k] != y[k]) + (zp[k] != z[k]);
        path_compared += 3;
      }
      for (int e = 0; e < n; ++e) {
        const Vector3d v = op.induced_velocity(o, e, psi);
        const std::size_t k = static_cast<std::size_t>(e);
        differ += (v.x() != x[k]) + (v.y() != y[k]) + (v.z() != z[k]);
        compared += 3;
      }
    }
  }
  std::printf("row lookup vs station lookup: %ld components compared, %ld differ (expected 0)\n", compared, differ);
  EXPECT_EQ(differ, 0);
  std::printf("row lookup, %s path vs portable path: %ld components compared, %ld differ (expected 0)\n",
              avx2 ? "AVX2" : "portable (no AVX2 on this CPU)", path_compared, path_differ);
  EXPECT_EQ(path_differ, 0);
  if (!avx2) {
    EXPECT_THROW(op.induced_velocity_row(FuselageOnset{}, nr, 0.0, x.data(), y.data(), z.data(),
                                         RotorPlaneOperator::RowPath::Avx2),
                 std::invalid_argument);
  }
  FuselageOnset o;
  op.prepare(o);
  EXPECT_THROW(op.induced_velocity_row(o, nr + 1, 0.0, x.data(), y.data(), z.data()), std::invalid_argument);
  // The accessors: G_V e_c, G_omega e_c and G_w (skew 0: entry 0 with weight 1) against the node lookup.
  double worst = 0.0;
  for (int i = 0; i < nr; ++i)
    for (int k = 0; k < op.n_azimuth(); k += 5)
      for (int c = 0; c < 3; ++c) {
        FuselageOnset a, b, w;
        a.v_air_body = Vector3d::Unit(c);
        b.omega_body = Vector3d::Unit(c);
        w.w_wake_m_s = 1.0;
        w.wake_skew_rad = 0.0;
        op.prepare(a);
        op.prepare(b);
        op.prepare(w);
        worst = std::max(worst, (op.G_V(i, k).col(c) - op.induced_velocity_at_node(a, i, k)).cwiseAbs().maxCoeff());
        worst = std::max(worst, (op.G_omega(i, k).col(c) - op.induced_velocity_at_node(b, i, k)).cwiseAbs().maxCoeff());
        worst = std::max(worst, (op.G_w(i, k, 0) - op.induced_velocity_at_node(w, i, k)).cwiseAbs().maxCoeff());
      }
  std::printf("G_V, G_omega, G_w against unit-input node lookups: largest difference %.3g (expected 0)\n", worst);
  EXPECT_EQ(worst, 0.0);
}

// The row lookup against the maps applied by hand: at any azimuth, the two bracketing nodes' G_V v_air + G_omega omega
// + G_w (downwash split over the skew bracket), read through the accessors and weighted (1 - t, t) with Eigen in the
// test. 23 stations, so every blocking of the kernel is exercised (five lane vectors at once, fewer, two lanes, one),
// at every row length 1..23 and on both paths. Round-off only: the tolerance is the single-precision lookup's rounding
// bound per component (abs_terms above; about 1e-6 of the sum of the terms' sizes). A wrong weight, a dropped term or a
// wrong run stride shows at the per cent level.
TEST(RotorPlaneOperator, RowLookupMatchesTheBracketingMapsAppliedByHand) {
  RotorDiscGrid g = disc();
  g.radial_stations_m.clear();
  for (int i = 0; i < 23; ++i) g.radial_stations_m.push_back(0.15 + 0.045 * i);
  const RotorPlaneOperator op(SourceBody(body_panels(10, 12), SourceMethod::Direct), g);
  const int nr = op.n_radial();
  const int na = op.n_azimuth();
  std::vector<double> x(static_cast<std::size_t>(nr)), y(x), z(x);
  double worst = 0.0;
  long compared = 0;
  for (int s = 0; s < 6; ++s) {
    FuselageOnset o;
    o.v_air_body = {-35.0 + 2.0 * s, 3.0 - s, 4.0 + 0.5 * s};
    o.omega_body = {0.3 - 0.1 * s, -0.2, 0.15 * s};
    o.w_wake_m_s = 7.0 + s;
    o.wake_skew_rad = 0.13 + 0.27 * s;  // between the table's entries (and one at 78 deg)
    op.prepare(o);
    const double dchi = op.skew_table_rad(1) - op.skew_table_rad(0);
    const int js = std::min(static_cast<int>(o.wake_skew_rad / dchi), g.n_skew - 2);
    const double sw = o.wake_skew_rad / dchi - js;
    for (int step = 0; step < 40; ++step) {
      const double psi = 0.1937 * step + 0.05 * s;  // never on a node
      const double x_az = psi / (2.0 * M_PI / na);
      const int k0 = static_cast<int>(std::floor(x_az)) % na, k1 = (k0 + 1) % na;
      const double t = x_az - std::floor(x_az);
      for (int n = 1; n <= nr; ++n) {
        for (const auto path : {RotorPlaneOperator::RowPath::Portable, RotorPlaneOperator::RowPath::Auto}) {
          op.induced_velocity_row(o, n, psi, x.data(), y.data(), z.data(), path);
          double err = 0.0;
          for (int i = 0; i < n; ++i) {
            const auto node = [&](int k) -> Vector3d {
              return op.G_V(i, k) * o.v_air_body + op.G_omega(i, k) * o.omega_body +
                     o.w_wake_m_s * ((1.0 - sw) * op.G_w(i, k, js) + sw * op.G_w(i, k, js + 1));
            };
            const Vector3d want = (1.0 - t) * node(k0) + t * node(k1);
            const std::size_t e = static_cast<std::size_t>(i);
            const Vector3d bound = kSingleBound * ((1.0 - t) * abs_terms(op, o, i, k0) + t * abs_terms(op, o, i, k1));
            err = std::max(err, ((want - Vector3d(x[e], y[e], z[e])).cwiseAbs().array() / bound.array()).maxCoeff());
            compared += 3;
          }
          worst = std::max(worst, err);
        }
      }
    }
  }
  std::printf("row lookup vs the bracketing maps applied by hand (23 stations, rows of 1..23, both paths): %ld "
              "components, largest difference %.3g of the single-precision rounding bound (tolerance 1)\n",
              compared, worst);
  EXPECT_LT(worst, 1.0);
}
