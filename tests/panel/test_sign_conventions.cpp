// Sign conventions of the fuselage-flow model against hand computations and closed-form potential
// flows written out here, independently of the onset functions of src/panel (issue 13):
//   1. which panels the skewed wake column covers (forward flight sweeps the wake aft, so the aft
//      panels are covered and the nose is not);
//   2. the sign of the wake downwash onset: a sphere wholly inside a uniform downwash w along the
//      shaft is a sphere in the uniform stream w d, whose perturbation is the dipole of
//      panel_method.md §5.1; the disc above it sees an upwash (against the downwash);
//   3. the sign of the body-rotation onset -omega x r: a prolate spheroid pitching about its centre,
//      against the potential of a rotating ellipsoid (Lamb, Hydrodynamics, ch. V; the text itself was not
//      at hand, so the solution is derived again below and checked on its own); the air above the rising
//      nose is pushed up.
// Body axes: x forward, y starboard, z down. The disc points, hub axes and onsets are written out here
// from the geometric definitions; no helper of the code under test computes a reference value.
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"
#include "rotorsim/panel/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotorsim::panel;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = M_PI / 180.0;

// Hub axes of a shaft whose top is tilted forward by gamma (body axes): the disc's forward axis dips
// at the nose, the shaft-down axis (the downwash direction) leans aft.
struct HubAxes {
  Vector3d forward, starboard, down;
};
HubAxes hub_axes(double gamma_rad) {
  return {Vector3d(std::cos(gamma_rad), 0.0, std::sin(gamma_rad)), Vector3d(0.0, 1.0, 0.0),
          Vector3d(-std::sin(gamma_rad), 0.0, std::cos(gamma_rad))};
}

// Disc point at radius r and azimuth psi, counter-clockwise from above: psi = 0 aft, 90 deg starboard.
Vector3d disc_node(const Vector3d& hub, const HubAxes& h, double r, double psi) {
  return hub + r * (-std::cos(psi) * h.forward + std::sin(psi) * h.starboard);
}

// A small flat square panel (side 0.02 m) centred at c, facing down (normal +z).
Panel square_at(const Vector3d& c) {
  const double s = 0.01;
  const Vector3d corners[4] = {c + Vector3d(-s, -s, 0), c + Vector3d(-s, s, 0), c + Vector3d(s, s, 0),
                               c + Vector3d(s, -s, 0)};
  return make_panel(corners, 4);
}

std::vector<Panel> panels_of(SurfaceMesh mesh) {
  MeshReport rep;
  return build_panels(mesh, &rep);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
// 1. Wake skew direction.
// The time-averaged wake column leaves the disc along the shaft and, in forward flight, is swept aft
// by the skew angle chi (paper §2.4.3: "the superposition is applied at the appropriate panel locations
// depending on the wake skew angle"). A point at depth d below the disc (along the shaft) and at
// in-plane coordinates (a forward, b starboard) from the hub traces back to the disc at
// (a + d tan chi, b): it is covered iff (a + d tan chi)^2 + b^2 <= R^2 and d > 0.
TEST(WakeSkewSide, ForwardFlightCoversTheAftPanelsNotTheForwardOnes) {
  struct Case {
    double a, b, d;            // forward, starboard, depth (m) in hub axes
    bool hover, skew45;        // covered at chi = 0 and at chi = 45 deg, by hand (R = 1)
  };
  // At chi = 45 deg, tan chi = 1: a point 1 m below the disc is covered iff (a + 1)^2 + b^2 <= 1.
  const Case cases[] = {
      {-1.9, 0.0, 1.0, false, true},   // far aft: outside the hover column, inside the swept one
      {-1.5, 0.0, 1.0, false, true},
      {-0.5, 0.0, 1.0, true, true},    // aft, under the disc: covered both ways
      {+0.5, 0.0, 1.0, true, false},   // forward, under the disc: uncovered once the wake sweeps aft
      {+0.9, 0.0, 1.0, true, false},
      {+1.5, 0.0, 1.0, false, false},  // ahead of the disc: never
      {-1.0, 0.8, 1.0, false, true},   // (0, 0.8) on the disc at 45 deg; |(-1, 0.8)| > 1 in hover
      {-1.0, 1.2, 1.0, false, false},  // beyond the disc edge sideways
      {-0.5, 0.0, 0.5, true, true},    // shallower: traces back to a = 0
      {+0.4, 0.0, 0.5, true, true},    // traces back to a = 0.9
      {+0.6, 0.0, 0.5, true, false},   // traces back to a = 1.1
      {-0.5, 0.0, -0.2, false, false}, // above the disc plane: never
  };
  for (double gamma_deg : {0.0, 10.0}) {
    RotorDiscGrid g;
    g.rotor_radius_m = 1.0;
    g.radial_stations_m = {0.5, 1.0};
    g.hub_position_m = {0.3, 0.0, -1.2};
    g.shaft_tilt_forward_rad = gamma_deg * kDeg;
    const HubAxes h = hub_axes(g.shaft_tilt_forward_rad);
    std::vector<Panel> panels;
    for (const Case& c : cases) panels.push_back(square_at(g.hub_position_m + c.a * h.forward + c.b * h.starboard + c.d * h.down));
    const auto hover = wake_covered_panels(panels, g, 0.0);
    const auto skew = wake_covered_panels(panels, g, 45.0 * kDeg);
    int wrong = 0;
    for (std::size_t j = 0; j < panels.size(); ++j) {
      const bool ok = (hover[j] != 0) == cases[j].hover && (skew[j] != 0) == cases[j].skew45;
      if (!ok) {
        ++wrong;
        std::printf("  shaft tilt %.0f deg, point (a %+.1f, b %+.1f, d %+.1f): covered hover %d (hand %d), "
                    "chi 45 %d (hand %d)\n", gamma_deg, cases[j].a, cases[j].b, cases[j].d, hover[j],
                    cases[j].hover, skew[j], cases[j].skew45);
      }
    }
    std::printf("wake column, shaft tilt %.0f deg: %d of %zu hand-computed points classified wrongly "
                "(hover and chi = 45 deg; exact)\n", gamma_deg, wrong, panels.size());
    EXPECT_EQ(wrong, 0);
  }
}

TEST(WakeSkewSide, OnASpheroidTheSweptColumnLeavesTheNoseAndCoversTheTail) {
  // The operator test's body: a 4:1 spheroid (a = 1 m, b = c = 0.25 m) under a 1.2 m disc whose hub is
  // 0.1 m ahead of the body centre and 0.5 m above its axis, shaft vertical. At chi = 45 deg the column
  // centre at depth d lies at x = 0.1 - d. Every panel centroid is classified by the rule above; the
  // side is asserted separately: the nose (x > 0.85 m, depth ~0.5 m, column reaching x <= 0.1 - 0.5 +
  // 1.2 = 0.8 m) is outside, the tail (x < -0.85 m, column from -1.6 m) inside.
  const auto panels = panels_of(make_ellipsoid(12, 16, 1.0, 0.25, 0.25));
  RotorDiscGrid g;
  g.rotor_radius_m = 1.2;
  g.radial_stations_m = {0.6, 1.2};
  g.hub_position_m = {0.1, 0.0, -0.5};
  const double chi = 45.0 * kDeg;
  const auto covered = wake_covered_panels(panels, g, chi);
  int wrong = 0, nose = 0, nose_covered = 0, tail = 0, tail_covered = 0;
  double x_sum = 0.0;
  int n_covered = 0;
  for (std::size_t j = 0; j < panels.size(); ++j) {
    const Vector3d q = panels[j].centroid - g.hub_position_m;
    const double a = q.x(), b = q.y(), d = q.z();
    const double reach = std::hypot(a + d * std::tan(chi), b);
    if (std::abs(reach - g.rotor_radius_m) < 1e-9) continue;  // on the column's edge: either answer
    const bool hand = d > 0.0 && reach <= g.rotor_radius_m;
    wrong += hand != (covered[j] != 0);
    if (covered[j]) x_sum += panels[j].centroid.x(), ++n_covered;
    if (panels[j].centroid.x() > 0.85) ++nose, nose_covered += covered[j];
    if (panels[j].centroid.x() < -0.85) ++tail, tail_covered += covered[j];
  }
  std::printf("spheroid under the disc, chi 45 deg: %d of %zu panels classified wrongly against the hand rule; "
              "nose panels covered %d of %d (hand 0), tail panels covered %d of %d (hand all); mean x of the "
              "covered panels %+.3f m (aft of the body centre)\n", wrong, panels.size(), nose_covered, nose,
              tail_covered, tail, x_sum / n_covered);
  EXPECT_EQ(wrong, 0);
  ASSERT_GT(nose, 0);
  ASSERT_GT(tail, 0);
  EXPECT_EQ(nose_covered, 0);
  EXPECT_EQ(tail_covered, tail);
  EXPECT_LT(x_sum / n_covered, 0.0);
}

// ---------------------------------------------------------------------------------------------------
// 2. Wake downwash sign: a sphere of radius a wholly inside the column at chi = 0 sees the onset of a
// uniform stream V = w d (d the shaft-down unit vector, hand-written above). Its perturbation is the
// dipole (panel_method.md §5.1) v(P) = (a^3/2) [V/r^3 - 3 (V.P) P / r^5], P from the centre.
// On the shaft axis a height h above the centre, P = -h d: v = (a^3/2)(w d/h^3)(1 - 3) = -a^3 w d / h^3,
// an upwash against the downwash (the body blocks it). Off the axis the along-shaft part
// (a^3 w/2)[1/r^3 - 3 (d.P)^2/r^5] stays negative while (d.P)^2 > r^2/3, i.e. for rho < sqrt(2) h: on
// the whole disc here (R = 2 m < sqrt(2) x 1.6 m).
namespace {
Vector3d sphere_dipole(const Vector3d& P, const Vector3d& V, double a) {
  const double r = P.norm();
  return 0.5 * a * a * a * (V / std::pow(r, 3) - 3.0 * V.dot(P) * P / std::pow(r, 5));
}
}  // namespace

TEST(WakeDownwashSign, SphereInTheDownwashMatchesTheDipoleAndTheDiscSeesAnUpwash) {
  const double a = 1.0, h_m = 1.6, w_m_s = 10.0, gamma = 8.0 * kDeg;
  const HubAxes ax = hub_axes(gamma);
  RotorDiscGrid g;
  g.rotor_radius_m = 2.0;
  g.radial_stations_m = {0.2, 0.6, 1.0, 1.4, 1.8};
  g.n_azimuth = 12;
  g.n_skew = 2;
  g.shaft_tilt_forward_rad = gamma;
  g.hub_position_m = -h_m * ax.down;  // the shaft axis passes through the sphere's centre
  // 864 panels: the Neumann field error of this mesh is 3.3 % in SphereNeumann (O(h), every shell).
  const auto panels = panels_of(make_cube_sphere(12, a));

  // Onset normal velocity on the panels: n.(w d), all panels covered (the sphere is inside the column).
  const Eigen::VectorXd m = wake_onset_normal(panels, g, 0.0, w_m_s);
  double worst_onset = 0.0;
  for (std::size_t j = 0; j < panels.size(); ++j)
    worst_onset = std::max(worst_onset, std::abs(m(static_cast<Eigen::Index>(j)) - w_m_s * panels[j].normal.dot(ax.down)));
  std::printf("wake onset on the sphere against n.(w d), d = (-sin 8, 0, cos 8): worst %.2e m/s (round-off, tol 1e-12)\n",
              worst_onset);
  EXPECT_LT(worst_onset, 1e-12);

  const Vector3d V = w_m_s * ax.down;
  for (SourceMethod method : {SourceMethod::Neumann, SourceMethod::Direct}) {
    // Direct (eq. 8) gives exactly 2/3 of the dipole on a sphere (panel_method.md §4; SphereDirect).
    const double scale = method == SourceMethod::Direct ? 2.0 / 3.0 : 1.0;
    // Direct: exact 2/3 up to the O(h^2) panel quadrature error (SphereDirect allows 2 %, measures 0.55 %).
    // Neumann: the O(h) collocation error, 3.25 % on every shell at these 864 panels in SphereNeumann; 4 %
    // leaves room for the disc points, which lie off those shells (r/a = 1.6 to 2.4).
    const double tol = method == SourceMethod::Direct ? 0.02 : 0.04;
    const RotorPlaneOperator op(SourceBody(panels, method), g);
    FuselageOnset o;
    o.w_wake_m_s = w_m_s;
    o.wake_skew_rad = 0.0;
    op.prepare(o);
    double num = 0.0, den = 0.0;
    int n_upwash = 0, n_nodes = 0;
    for (int i = 0; i < op.n_radial(); ++i)
      for (int k = 0; k < g.n_azimuth; ++k) {
        const Vector3d P = disc_node(g.hub_position_m, ax, g.radial_stations_m[static_cast<std::size_t>(i)],
                                     2.0 * M_PI * k / g.n_azimuth);
        const Vector3d exact = scale * sphere_dipole(P, V, a);
        const Vector3d got = op.induced_velocity_at_node(o, i, k);
        num += (got - exact).squaredNorm();
        den += exact.squaredNorm();
        n_upwash += got.dot(ax.down) < 0.0;
        ++n_nodes;
      }
    const double err = std::sqrt(num / den);
    // Innermost station (0.2 m off the axis) against the on-axis closed form -a^3 w / h^3 along d.
    const Vector3d inner = op.induced_velocity_at_node(o, 0, 0);
    const double axial_exact = -scale * a * a * a * w_m_s / std::pow(h_m, 3);
    std::printf("sphere in a %.0f m/s downwash (%s, %zu panels): disc field against %s dipole: %.2f %% (tol %.0f %%); "
                "along-shaft velocity at r = 0.2 m %+.4f m/s (on-axis closed form %+.4f, upwash); %d of %d disc nodes "
                "see an upwash (closed form: all)\n", w_m_s, to_string(method), panels.size(),
                method == SourceMethod::Direct ? "2/3 x the" : "the", 100 * err, 100 * tol, inner.dot(ax.down),
                axial_exact, n_upwash, n_nodes);
    EXPECT_LT(err, tol);
    EXPECT_EQ(n_upwash, n_nodes);
    EXPECT_LT(inner.dot(ax.down), 0.0);
  }
}

// ---------------------------------------------------------------------------------------------------
// 3. Body-rotation onset sign: a prolate spheroid x^2/a^2 + (y^2 + z^2)/c^2 = 1 pitching nose-up about
// its centre, omega = (0, q, 0). The surface moves at omega x r = (q z, 0, -q x): the nose (x = a)
// moves up (-z). The air relative to the body is the onset -omega x r = (-q z, 0, q x).
//
// Exact flow (fluid at rest far away; Lamb's solution for rotation about a principal axis):
//   phi = C x z I(lambda),  I(lambda) = int_lambda^inf ds / ((a^2+s)(c^2+s) Delta(s)),
//   Delta = sqrt((a^2+s)(b^2+s)(c^2+s)), lambda the ellipsoidal coordinate (0 on the surface).
// x z I(lambda) is an exterior ellipsoidal harmonic. Derivation of C (written out again here):
// on the surface N = (x/a^2, y/b^2, z/c^2) is the unnormalised normal, grad lambda = 2N/|N|^2 and
// I'(0) = -1/(a^2 c^2 abc), so |N| dphi/dn = C x z [I0 (1/a^2 + 1/c^2) - 2/(a^2 c^2 abc)]; the body
// condition |N| dphi/dn = N.(omega x r) = q x z (1/a^2 - 1/c^2) gives
//   C = q (c^2 - a^2) / (I0 (a^2 + c^2) - 2/(abc)).
// The interior continuation C I0 x z gives the single-layer density as the jump of the normal
// derivative; eq. 8's sigma = dphi/dn is then the exact density times
//   k_rot = 1 - abc I0 (a^2 + c^2) / 2        (3/5 for a sphere: the l = 2 ratio (l+1)/(2l+1)).
namespace {

class PitchingSpheroid {
 public:
  PitchingSpheroid(double a, double c, double q) : a_(a), c_(c), q_(q), rule_(rotorsim::math::gauss_legendre(64, 0.0, 1.0)) {
    I0_ = I(0.0);
    C_ = q_ * (c_ * c_ - a_ * a_) / (I0_ * (a_ * a_ + c_ * c_) - 2.0 / (a_ * c_ * c_));
  }
  double I0() const { return I0_; }
  double direct_ratio() const { return 1.0 - a_ * c_ * c_ * I0_ * (a_ * a_ + c_ * c_) / 2.0; }

  double potential(const Vector3d& P) const { return C_ * P.x() * P.z() * I(lambda(P)); }
  Vector3d velocity(const Vector3d& P) const {
    const double lam = lambda(P);
    const Vector3d s2(a_ * a_ + lam, c_ * c_ + lam, c_ * c_ + lam);
    double den = 0.0;
    for (int i = 0; i < 3; ++i) den += P(i) * P(i) / (s2(i) * s2(i));
    const Vector3d grad_lam(2.0 * P.x() / s2(0) / den, 2.0 * P.y() / s2(1) / den, 2.0 * P.z() / s2(2) / den);
    const double dI = -1.0 / (s2(0) * s2(2) * Delta(lam));
    return C_ * (I(lam) * Vector3d(P.z(), 0.0, P.x()) + P.x() * P.z() * dI * grad_lam);
  }
  // Surface normal velocity of the body, n.(omega x r), at a surface point.
  double body_normal_velocity(const Vector3d& P) const {
    const Vector3d N(P.x() / (a_ * a_), P.y() / (c_ * c_), P.z() / (c_ * c_));
    return N.normalized().dot(Vector3d(q_ * P.z(), 0.0, -q_ * P.x()));
  }

 private:
  double Delta(double s) const { return std::sqrt((a_ * a_ + s) * (c_ * c_ + s) * (c_ * c_ + s)); }
  // s = lambda + K (1 - v^2)/v^2 maps (0, 1] onto [lambda, inf); K = c^2 + lambda (the short axis)
  // keeps the integrand smooth in v.
  double I(double lam) const {
    const double K = c_ * c_ + lam;
    return rule_.integrate([&](double v) {
      const double s = lam + K * (1.0 - v * v) / (v * v);
      return (2.0 * K / (v * v * v)) / ((a_ * a_ + s) * (c_ * c_ + s) * Delta(s));
    });
  }
  double lambda(const Vector3d& P) const {
    auto f = [&](double l) { return P.x() * P.x() / (a_ * a_ + l) + (P.y() * P.y() + P.z() * P.z()) / (c_ * c_ + l) - 1.0; };
    if (f(0.0) <= 0.0) return 0.0;
    double lo = 0.0, hi = P.squaredNorm();
    for (int it = 0; it < 200; ++it) (f(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  }
  double a_, c_, q_, I0_ = 0.0, C_ = 0.0;
  rotorsim::math::GaussLegendreRule rule_;
};

}  // namespace

TEST(BodyRotationSign, LambsPitchingSpheroidReferenceChecksItself) {
  // The reference, checked on its own: (i) I(0) against the closed form (gamma0 - alpha0)/((a^2 - c^2) abc)
  // with Lamb's spheroid coefficients alpha0 = 2(1 - e^2)/e^3 [atanh e - e], gamma0 = (2 - alpha0)/2;
  // (ii) its potential is harmonic (central-difference Laplacian); (iii) it meets the body condition.
  const double a = 1.0, c = 0.25, q = 0.5;
  const PitchingSpheroid ref(a, c, q);
  const double e = std::sqrt(1.0 - c * c / (a * a));
  const double alpha0 = 2.0 * (1.0 - e * e) / std::pow(e, 3) * (std::atanh(e) - e);
  const double gamma0 = 0.5 * (2.0 - alpha0);
  const double I0_closed = (gamma0 - alpha0) / ((a * a - c * c) * a * c * c);
  const double e_I0 = std::abs(ref.I0() - I0_closed) / I0_closed;
  const Vector3d P(0.6, 0.2, -0.5);
  const double hfd = 1e-3;
  double lap = -6.0 * ref.potential(P);
  for (int i = 0; i < 3; ++i) {
    Vector3d d = Vector3d::Zero();
    d(i) = hfd;
    lap += ref.potential(P + d) + ref.potential(P - d);
  }
  lap /= hfd * hfd;
  const double lap_rel = std::abs(lap) / (ref.velocity(P).norm() / P.norm());
  double worst_bc = 0.0;
  for (double th : {0.3, 1.0, 2.0, 2.8})
    for (double ph : {0.4, 1.9, 4.0}) {
      const Vector3d S(a * std::cos(th), c * std::sin(th) * std::cos(ph), c * std::sin(th) * std::sin(ph));
      const Vector3d N = Vector3d(S.x() / (a * a), S.y() / (c * c), S.z() / (c * c)).normalized();
      // lambda = 0 on the surface: evaluate just outside along the normal and step back to first order.
      const Vector3d Sout = S + 1e-9 * N;
      worst_bc = std::max(worst_bc, std::abs(ref.velocity(Sout).dot(N) - ref.body_normal_velocity(S)) / (q * a));
    }
  std::printf("Lamb pitching spheroid (a %.2f, c %.2f): I(0) %.8f vs closed form %.8f (rel %.1e, tol 1e-10); "
              "Laplacian / (|v|/|P|) %.1e (central differences h = 1e-3, tol 1e-4); body condition worst %.1e q a "
              "(tol 1e-6); eq. 8 ratio k_rot = %.4f\n", a, c, ref.I0(), I0_closed, e_I0, lap_rel, worst_bc,
              ref.direct_ratio());
  EXPECT_LT(e_I0, 1e-10);
  EXPECT_LT(lap_rel, 1e-4);
  EXPECT_LT(worst_bc, 1e-6);
  // Sphere limit of k_rot: 3/5.
  EXPECT_NEAR(PitchingSpheroid(1.0, 1.0 - 1e-7, 1.0).direct_ratio(), 0.6, 1e-6);
}

TEST(BodyRotationSign, OnsetOfAPitchingBodyIsMinusOmegaCrossR) {
  // Hand onset n.(-omega x c) = n.(-q c_z, 0, q c_x) for nose-up pitch q; and the same by components for
  // a roll p and a yaw r: -omega x c = (-(q c_z - r c_y), -(r c_x - p c_z), -(p c_y - q c_x)).
  const auto panels = panels_of(make_ellipsoid(12, 16, 1.0, 0.25, 0.25));
  const SourceBody body(panels, SourceMethod::Direct);
  const double p = 0.3, q = 0.5, r = -0.2;
  const Eigen::VectorXd m = body.onset_normal(Vector3d::Zero(), Vector3d(p, q, r));
  double worst = 0.0;
  int top_of_nose = -1;
  for (std::size_t j = 0; j < panels.size(); ++j) {
    const Vector3d& c = panels[j].centroid;
    const Vector3d& n = panels[j].normal;
    const double hand = n.x() * (-(q * c.z() - r * c.y())) + n.y() * (-(r * c.x() - p * c.z())) +
                        n.z() * (-(p * c.y() - q * c.x()));
    worst = std::max(worst, std::abs(m(static_cast<Eigen::Index>(j)) - hand));
    if (c.x() > 0.5 && n.z() < -0.9 && top_of_nose < 0) top_of_nose = static_cast<int>(j);
  }
  ASSERT_GE(top_of_nose, 0);
  // Pure nose-up pitch: the upper nose surface rises into the air above it, so the relative air flows
  // into it (negative onset normal velocity); the upper tail surface (mirror panel) sinks away from it.
  const Eigen::VectorXd mq = body.onset_normal(Vector3d::Zero(), Vector3d(0.0, q, 0.0));
  const Panel& pn = panels[static_cast<std::size_t>(top_of_nose)];
  std::printf("rotation onset against the hand -omega x c: worst %.2e m/s (round-off, tol 1e-14); nose-up pitch "
              "onset on the upper nose panel at x %.2f m: %+.4f m/s (hand %+.4f, into the surface)\n", worst,
              pn.centroid.x(), mq(top_of_nose), pn.normal.z() * q * pn.centroid.x() - pn.normal.x() * q * pn.centroid.z());
  EXPECT_LT(worst, 1e-14);
  EXPECT_LT(mq(top_of_nose), 0.0);
}

TEST(BodyRotationSign, PitchingSpheroidFieldOnTheDiscMatchesLambAndTheNoseSideSeesAnUpwash) {
  // The disc of the operator test (R 1.2 m, hub 0.1 m ahead and 0.5 m above the axis, i.e. 0.25 m above
  // the top, shaft vertical) over the 4:1 spheroid on the 36 x 64 mesh of the spheroid validation
  // (Neumann field error 1.6 % axial, 2.2 % cross flow on a plane at the same height).
  const double a = 1.0, c = 0.25, q = 0.5;
  const PitchingSpheroid ref(a, c, q);
  const auto panels = panels_of(make_ellipsoid(36, 64, a, c, c));
  RotorDiscGrid g;
  g.rotor_radius_m = 1.2;
  for (int i = 0; i < 6; ++i) g.radial_stations_m.push_back(0.2 + 0.18 * i);
  g.n_azimuth = 24;
  g.n_skew = 2;
  g.hub_position_m = {0.1, 0.0, -0.5};
  const HubAxes ax = hub_axes(0.0);
  for (SourceMethod method : {SourceMethod::Neumann, SourceMethod::Direct}) {
    const double scale = method == SourceMethod::Direct ? ref.direct_ratio() : 1.0;
    // Neumann: the O(h) collocation error of this mesh, for which the spheroid validation allows 2.5 % in
    // translation (2.2 % cross flow measured); direct: eq. 8's closed-form ratio leaves only the O(h^2)
    // panel quadrature error, 2 % as in the spheroid validation (0.3 % measured there).
    const double tol = method == SourceMethod::Direct ? 0.02 : 0.025;
    const RotorPlaneOperator op(SourceBody(panels, method), g);
    FuselageOnset o;
    o.omega_body = {0.0, q, 0.0};
    op.prepare(o);
    double num = 0.0, den = 0.0;
    for (int i = 0; i < op.n_radial(); ++i)
      for (int k = 0; k < g.n_azimuth; ++k) {
        const Vector3d P = disc_node(g.hub_position_m, ax, g.radial_stations_m[static_cast<std::size_t>(i)],
                                     2.0 * M_PI * k / g.n_azimuth);
        num += (op.induced_velocity_at_node(o, i, k) - scale * ref.velocity(P)).squaredNorm();
        den += (scale * ref.velocity(P)).squaredNorm();
      }
    const double err = std::sqrt(num / den);
    // Over the nose (psi = 180 deg, x = 0.1 + 0.74 m) and over the tail (psi = 0, x = 0.1 - 0.74 m).
    const int i_mid = 3, k_fwd = g.n_azimuth / 2;
    const Vector3d P_nose = disc_node(g.hub_position_m, ax, g.radial_stations_m[i_mid], M_PI);
    const Vector3d P_tail = disc_node(g.hub_position_m, ax, g.radial_stations_m[i_mid], 0.0);
    const double w_nose = op.induced_velocity_at_node(o, i_mid, k_fwd).z(), w_tail = op.induced_velocity_at_node(o, i_mid, 0).z();
    std::printf("spheroid pitching nose-up at %.1f rad/s (%s, %zu panels): disc field against %sLamb: %.2f %% "
                "(tol %.1f %%); vertical velocity over the nose (x %+.2f m) %+.4f m/s (Lamb %+.4f), over the tail "
                "(x %+.2f m) %+.4f m/s (Lamb %+.4f); z down\n", q, to_string(method), panels.size(),
                method == SourceMethod::Direct ? "k_rot x " : "", 100 * err, 100 * tol, P_nose.x(), w_nose,
                scale * ref.velocity(P_nose).z(), P_tail.x(), w_tail, scale * ref.velocity(P_tail).z());
    EXPECT_LT(err, tol);
    EXPECT_LT(w_nose, 0.0);  // the rising nose pushes the air above it up
    EXPECT_GT(w_tail, 0.0);  // the sinking tail draws it down
  }
}
