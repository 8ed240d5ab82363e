// Validation of the modal forcing (rotor/modal_forcing.hpp) and the blade-root loads (rotor/root_loads.hpp,
// eq 80): uniform loads on known shapes against their integrals, the sign conventions of flap, lag and
// torsion, and the root moment of a uniform load.
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/rotor/modal_forcing.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/section_loads.hpp"
#include "rotorsim/rotor/span_quadrature.hpp"

#include "rotorsim/math/rotations.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace rotorsim::rotor {
namespace {

using blade::Dof;
using blade::ShapeTable;

constexpr double kRoot = 0.3, kTip = 4.9, kSpan = kTip - kRoot;

// Shapes given as functions of x = (r - eR)/L, sampled at the stations (slope and curvature unused).
ShapeTable table_of(const std::vector<double>& r, const std::vector<std::function<double(double)>>& shapes) {
  ShapeTable t;
  t.r_m = r;
  t.value.resize(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(shapes.size()));
  t.slope_per_m = Eigen::MatrixXd::Zero(t.value.rows(), t.value.cols());
  t.curvature_per_m2 = t.slope_per_m;
  for (std::size_t j = 0; j < r.size(); ++j)
    for (std::size_t k = 0; k < shapes.size(); ++k)
      t.value(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = shapes[k]((r[j] - kRoot) / kSpan);
  return t;
}

// Uniform loads on polynomial shapes: Q = load x integral of the shape. Flap x^2 and x^3, lag x^2,
// torsion x. Blade 0: lift w up, drag d aft (f_y^A = -d), moment mu; blade 1 other values and a radial
// force that does no work. Analytic: int_0^L x^2 = L/3, x^3 = L/4, x = L/2. The midpoint rule on N equal
// elements (h = L/N) is exact for x, and its error for a polynomial of degree <= 3 is exactly
// (h^2/24) [f'(b) - f'(a)]: L/3 - L/(12 N^2) for x^2 and L/4 - L/(8 N^2) for x^3, so the midpoint result is
// compared with that to round-off and with the analytic integral within that error. Gauss-Legendre with
// 4 points is exact to round-off. Lag is positive back: a drag aft gives Q_L > 0.
TEST(RotorModalForcing, UniformLoadsOnKnownShapesGiveTheirAnalyticIntegrals) {
  const int N = 20;
  const double L = kSpan;
  for (const bool gauss : {false, true}) {
    const SpanQuadrature q = gauss ? gauss_quadrature(kRoot, kTip, 4) : uniform_midpoint_quadrature(kRoot, kTip, N);
    const std::size_t ne = q.r_m.size();
    auto x2 = [](double x) { return x * x; };
    auto x3 = [](double x) { return x * x * x; };
    auto x1 = [](double x) { return x; };
    const ModalForcing mf(2, q.weight_m, table_of(q.r_m, {x2, x3}), table_of(q.r_m, {x2}), table_of(q.r_m, {x1}));
    ASSERT_EQ(mf.modes_per_blade(), 4u);
    const double w[2] = {250.0, -40.0}, d[2] = {30.0, 5.0}, mu[2] = {-12.0, 3.5}, radial[2] = {0.0, 1e4};
    ElementVectorStore f(2 * ne), m(2 * ne);
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < ne; ++j) {
        f.x[i * ne + j] = radial[i];
        f.y[i * ne + j] = -d[i];
        f.z[i * ne + j] = w[i];
        m.x[i * ne + j] = mu[i];
        m.y[i * ne + j] = 1e3;  // no work on these modes
        m.z[i * ne + j] = -1e3;
      }
    std::vector<double> Q(mf.size(), 0.0);
    mf.generalised_forces(f.in(), m.in(), Q.data());
    const double n2 = static_cast<double>(N) * N;
    const double int2 = gauss ? L / 3.0 : L / 3.0 - L / (12.0 * n2);  // what the rule gives exactly
    const double int3 = gauss ? L / 4.0 : L / 4.0 - L / (8.0 * n2);
    const double rule_err2 = gauss ? 0.0 : L / (12.0 * n2), rule_err3 = gauss ? 0.0 : L / (8.0 * n2);
    for (std::size_t i = 0; i < 2; ++i) {
      struct Row {
        const char* name;
        double got, rule, analytic, rule_error;
      };
      const Row rows[4] = {
          {"flap x^2", Q[mf.index(i, Dof::Flap, 0)], w[i] * int2, w[i] * L / 3.0, std::abs(w[i]) * rule_err2},
          {"flap x^3", Q[mf.index(i, Dof::Flap, 1)], w[i] * int3, w[i] * L / 4.0, std::abs(w[i]) * rule_err3},
          {"lag  x^2", Q[mf.index(i, Dof::Lag, 0)], d[i] * int2, d[i] * L / 3.0, std::abs(d[i]) * rule_err2},
          {"tors x  ", Q[mf.index(i, Dof::Torsion, 0)], mu[i] * L / 2.0, mu[i] * L / 2.0, 0.0},
      };
      for (const Row& r : rows) {
        const double tol_rule = 1e-12 * std::abs(r.rule) + 1e-12;
        std::printf("%s blade %zu %s: Q = %.10f, rule exactly %.10f (err %.1e, tol %.0e), analytic %.10f (err %.2e, "
                    "midpoint error bound %.2e)\n",
                    gauss ? "Gauss-4 " : "midpoint", i, r.name, r.got, r.rule, std::abs(r.got - r.rule), tol_rule,
                    r.analytic, std::abs(r.got - r.analytic), r.rule_error);
        EXPECT_NEAR(r.got, r.rule, tol_rule) << r.name;
        EXPECT_NEAR(r.got, r.analytic, r.rule_error * (1 + 1e-9) + tol_rule) << r.name;
      }
    }
  }
}

// A normal force N on a section pitched theta nose-up (b from A = Rx(theta)): in A it is
// N (0, -sin theta, cos theta) (the chord normal tilts back), so it drives flap by N cos theta and lag
// BACK by N sin theta: Q_F = N cos(theta) int phi_F, Q_L = +N sin(theta) int phi_L. A nose-up moment about
// x_b stays about x_A (pitch is about x): Q_T = M int phi_T. Through rotate_b_to_A.
TEST(RotorModalForcing, NormalForceOnAPitchedSectionDrivesFlapByCosineAndLagBackBySine) {
  const SpanQuadrature q = gauss_quadrature(kRoot, kTip, 6);
  const std::size_t ne = q.r_m.size();
  auto x2 = [](double x) { return x * x; };
  const ModalForcing mf(1, q.weight_m, table_of(q.r_m, {x2}), table_of(q.r_m, {x2}), table_of(q.r_m, {x2}));
  const double theta = math::deg_to_rad(12.0), N = 600.0, M = 25.0;
  std::vector<Eigen::Matrix3d> R(ne, math::Rx(theta));
  ElementVectorStore f_b(ne), m_b(ne), f_A(ne), m_A(ne);
  for (std::size_t j = 0; j < ne; ++j) {
    f_b.z[j] = N;
    m_b.x[j] = M;
  }
  rotate_b_to_A(ne, R.data(), f_b.in(), f_A.out());
  rotate_b_to_A(ne, R.data(), m_b.in(), m_A.out());
  std::vector<double> Q(mf.size());
  mf.generalised_forces(f_A.in(), m_A.in(), Q.data());
  const double I = kSpan / 3.0;
  const double QF = N * std::cos(theta) * I, QL = N * std::sin(theta) * I, QT = M * I;
  std::printf("theta 12 deg: Q_F %.8f (hand %.8f), Q_L %.8f (hand %.8f, > 0: lag back), Q_T %.8f (hand %.8f); "
              "f_A(0) = (%.3g, %.6f, %.6f) (tol 1e-12 relative)\n",
              Q[0], QF, Q[1], QL, Q[2], QT, f_A.x[0], f_A.y[0], f_A.z[0]);
  EXPECT_NEAR(f_A.y[0], -N * std::sin(theta), 1e-12 * N);
  EXPECT_NEAR(f_A.z[0], N * std::cos(theta), 1e-12 * N);
  EXPECT_NEAR(Q[mf.index(0, Dof::Flap, 0)], QF, 1e-12 * std::abs(QF));
  EXPECT_NEAR(Q[mf.index(0, Dof::Lag, 0)], QL, 1e-12 * std::abs(QL));
  EXPECT_NEAR(Q[mf.index(0, Dof::Torsion, 0)], QT, 1e-12 * std::abs(QT));
}

// The real modes of the blade module: a uniform rotating blade (e = 0.3 m, L = 4.6 m, 8 kg/m, EI 2e5 N m^2,
// GJ 1e4, 44.4 rad/s), 6 modes per DOF sampled once with ModeSet::sample(stations) at 16 Gauss stations, a
// uniform lift w, drag d aft and moment mu. Second route: the integral of each shape by 64-point Gauss
// through the scalar sampler ModeSet::sample(k, r). Tolerance 1e-12 of the load x span: both Gauss rules
// integrate the smooth assumed-function shapes to round-off (about 1e-15 measured). Tip-unity shapes: the first
// mode of each DOF is positive along the span, so lift up, drag aft and a nose-up moment drive it positive.
TEST(RotorModalForcing, BladeModuleModesSampledAtTheStationsGiveTheIntegralsOfTheirShapes) {
  blade::BladeDescription b;
  b.radius_m = kTip;
  b.root_offset_m = kRoot;
  b.omega_rad_s = 44.4;
  b.stations.r_m = {kRoot, kTip};
  b.stations.mass_kg_per_m = {8.0, 8.0};
  b.stations.flap_EI_N_m2 = {2e5, 2e5};
  b.stations.lag_EI_N_m2 = {2e5, 2e5};
  b.stations.torsion_GJ_N_m2 = {1e4, 1e4};
  b.stations.polar_inertia_kg_m = {0.03, 0.03};
  b.stations.thickness_inertia_kg_m = {0.0, 0.0};
  b.stations.cg_offset_m = {0.0, 0.0};
  b.stations.pretwist_rad = {0.0, 0.0};
  const blade::BladeModes modes = blade::ModalAnalysis(b, 20).solve(44.4, 6);
  const SpanQuadrature q = gauss_quadrature(kRoot, kTip, 16), fine = gauss_quadrature(kRoot, kTip, 64);
  const ModalForcing mf(1, q.weight_m, modes[Dof::Flap].sample(q.r_m), modes[Dof::Lag].sample(q.r_m),
                        modes[Dof::Torsion].sample(q.r_m));
  const std::size_t ne = q.r_m.size();
  const double w = 250.0, d = 30.0, mu = 12.0;
  ElementVectorStore f(ne), m(ne);
  for (std::size_t j = 0; j < ne; ++j) {
    f.y[j] = -d;
    f.z[j] = w;
    m.x[j] = mu;
  }
  std::vector<double> Q(mf.size());
  mf.generalised_forces(f.in(), m.in(), Q.data());
  double worst = 0.0;
  for (const Dof dof : {Dof::Flap, Dof::Lag, Dof::Torsion}) {
    const double load = dof == Dof::Flap ? w : dof == Dof::Lag ? d : mu;
    for (std::size_t k = 0; k < mf.n_modes(dof); ++k) {
      double integral = 0.0;
      for (std::size_t j = 0; j < fine.r_m.size(); ++j)
        integral += fine.weight_m[j] * modes[dof].sample(static_cast<int>(k), fine.r_m[j]).value;
      const double want = load * integral, got = Q[mf.index(0, dof, k)];
      const double err = std::abs(got - want) / (load * kSpan);
      worst = std::max(worst, err);
      std::printf("%s mode %zu (%.2f/rev): Q = %+.8e, load x integral of the shape %+.8e, err/(load L) %.1e (tol 1e-12)\n",
                  blade::to_string(dof), k + 1, modes[dof].mode(static_cast<int>(k)).frequency_per_rev, got, want, err);
      EXPECT_LT(err, 1e-12);
      if (k == 0) {
        EXPECT_GT(got, 0.0) << "first mode driven positive by lift up / drag aft / nose-up moment";
      }
    }
  }
  std::printf("worst %.1e\n", worst);
}

// Eq 80: a uniform load w (N/m) up along z_A on a straight blade of span L from the root gives the root
// force w L and the moment r x f integrated: (x e_x) x (w e_z) = -x w e_y, so M_y = -w L^2/2 (the flap
// moment w L^2/2 about the root; negative about y_A because flap up is a rotation about -y_A). A uniform
// drag d aft (f_y = -d) gives M_z = -d L^2/2, a uniform moment mu about x_A adds mu L to M_x. The
// integrands are linear, so the midpoint rule is exact (tolerance: round-off, 1e-12 relative). In O at
// psi = 90 deg (x_A = y_O, y_A = -x_O): M_O = (w L^2/2, 0, -d L^2/2).
TEST(RotorRootLoads, UniformLoadGivesRootMomentWLSquaredOverTwo) {
  const SpanQuadrature q = uniform_midpoint_quadrature(kRoot, kTip, 20);
  const std::size_t ne = q.r_m.size();
  const double w = 320.0, d = 45.0, mu = -6.0, L = kSpan;
  ElementVectorStore r(ne), f(ne), m(ne);
  for (std::size_t j = 0; j < ne; ++j) {
    r.x[j] = q.r_m[j] - kRoot;  // eq 60 undeflected: position from the root
    f.y[j] = -d;
    f.z[j] = w;
    m.x[j] = mu;
  }
  BladeRootLoads out;
  blade_root_loads(1, ne, q.weight_m.data(), r.in(), f.in(), m.in(), &out);
  const Eigen::Vector3d F_hand(0.0, -d * L, w * L), M_hand(mu * L, -w * L * L / 2.0, -d * L * L / 2.0);
  std::printf("root force (%.6f, %.6f, %.6f) N hand (%.6f, %.6f, %.6f); moment (%.6f, %.6f, %.6f) N m hand "
              "(%.6f, %.6f, %.6f); w L^2/2 = %.6f (tol 1e-12 relative)\n",
              out.force_N.x(), out.force_N.y(), out.force_N.z(), F_hand.x(), F_hand.y(), F_hand.z(), out.moment_Nm.x(),
              out.moment_Nm.y(), out.moment_Nm.z(), M_hand.x(), M_hand.y(), M_hand.z(), w * L * L / 2.0);
  EXPECT_LT((out.force_N - F_hand).norm(), 1e-12 * F_hand.norm());
  EXPECT_LT((out.moment_Nm - M_hand).norm(), 1e-12 * M_hand.norm());

  const BladeRootLoads o = root_loads_in_O(out, math::R_A_from_O(0.0, 0.0, 0.0, 0.5 * math::kPi));
  const Eigen::Vector3d M_O_hand(w * L * L / 2.0, 0.0, -d * L * L / 2.0 - 0.0);
  // x_A = y_O: mu L about x_A is about y_O.
  const Eigen::Vector3d M_O_full = M_O_hand + Eigen::Vector3d(0.0, mu * L, 0.0);
  std::printf("in O at psi 90 deg: moment (%.6f, %.6f, %.6f) hand (%.6f, %.6f, %.6f)\n", o.moment_Nm.x(),
              o.moment_Nm.y(), o.moment_Nm.z(), M_O_full.x(), M_O_full.y(), M_O_full.z());
  EXPECT_LT((o.moment_Nm - M_O_full).norm(), 1e-12 * M_O_full.norm());
  EXPECT_LT((o.force_N - Eigen::Vector3d(d * L, 0.0, w * L)).norm(), 1e-12 * F_hand.norm());
}

// The chain D'Alembert -> rotate -> root loads on a rigid blade accelerated uniformly at a (no air
// load, b = A): the root force is -m' L a and the moment -m' L^2/2 (e_x x a) = -m' L^2/2 (0, -a_z, a_y),
// plus the c.g. offset's m' Y L (-a_z, 0, a_x) (eq 78, per unit span integrated).
TEST(RotorRootLoads, UniformlyAcceleratedRigidBladeGivesMinusMassTimesAccelerationAtTheRoot) {
  const SpanQuadrature q = uniform_midpoint_quadrature(kRoot, kTip, 20);
  const std::size_t ne = q.r_m.size();
  const double mp = 9.0, Y = 0.01, L = kSpan;
  const SectionModel model(1, std::vector<SectionProperties>(ne, {0.27, 0.0, mp, 0.01, Y}));
  SectionWorkspace ws(ne);  // aerodynamic loads zero
  const double a[3] = {-300.0, 20.0, 55.0};
  std::vector<double> ax(ne, a[0]), ay(ne, a[1]), az(ne, a[2]), tdd(ne, 0.0);
  dalembert_loads(model, {{ax.data(), ay.data(), az.data()}, tdd.data()}, ws);
  ElementVectorStore r(ne);
  for (std::size_t j = 0; j < ne; ++j) r.x[j] = q.r_m[j] - kRoot;
  BladeRootLoads out;
  blade_root_loads(1, ne, q.weight_m.data(), r.in(), ws.df_b.in(), ws.dm_b.in(), &out);
  const Eigen::Vector3d F_hand = -mp * L * Eigen::Vector3d(a[0], a[1], a[2]);
  const Eigen::Vector3d M_hand =
      -mp * L * L / 2.0 * Eigen::Vector3d(0.0, -a[2], a[1]) + mp * Y * L * Eigen::Vector3d(-a[2], 0.0, a[0]);
  std::printf("rigid blade: root force (%.4f, %.4f, %.4f) hand (%.4f, %.4f, %.4f); moment (%.4f, %.4f, %.4f) hand "
              "(%.4f, %.4f, %.4f) (tol 1e-12 relative)\n",
              out.force_N.x(), out.force_N.y(), out.force_N.z(), F_hand.x(), F_hand.y(), F_hand.z(), out.moment_Nm.x(),
              out.moment_Nm.y(), out.moment_Nm.z(), M_hand.x(), M_hand.y(), M_hand.z());
  EXPECT_LT((out.force_N - F_hand).norm(), 1e-12 * F_hand.norm());
  EXPECT_LT((out.moment_Nm - M_hand).norm(), 1e-12 * M_hand.norm());
}

}  // namespace
}  // namespace rotorsim::rotor
