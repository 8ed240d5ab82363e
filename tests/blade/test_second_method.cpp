// Validation by a second method: an independent finite-element model (Hermite-cubic beam elements for
// flap and lag, linear elements for torsion, exact closed-form tension) of the nonuniform Bo105-like blade,
// against the Rayleigh–Ritz modal analysis. Exercises the tables, the root offset and the root springs.
#include "blade_test_util.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/blade_config.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>
#include <vector>

namespace rotorsim::blade {
namespace {

using test::report;

BladeDescription bo105_blade() {
  return config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
}

double lerp_table(const std::vector<double>& r, const std::vector<double>& y, double x) {
  std::size_t i = 0;
  while (i + 2 < r.size() && x > r[i + 1]) ++i;
  return y[i] + (y[i + 1] - y[i]) * (x - r[i]) / (r[i + 1] - r[i]);
}

// T(x)/Ω² = ∫_x^R m ρ dρ with m linear on each row interval, integrated in closed form.
double tension_per_omega2(const BladeStations& s, double x) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < s.r_m.size(); ++i) {
    const double a = s.r_m[i], b = s.r_m[i + 1];
    if (b <= x) continue;
    const double lo = std::max(a, x), slope = (s.mass_kg_per_m[i + 1] - s.mass_kg_per_m[i]) / (b - a);
    const double m_a = s.mass_kg_per_m[i];
    auto F = [&](double p) { return (m_a - slope * a) * p * p / 2.0 + slope * p * p * p / 3.0; };
    sum += F(b) - F(lo);
  }
  return sum;
}

// Element edges: every table row, each interval split into pieces no longer than h_max.
std::vector<double> mesh(const BladeStations& s, double h_max) {
  std::vector<double> x{s.r_m.front()};
  for (std::size_t i = 0; i + 1 < s.r_m.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((s.r_m[i + 1] - s.r_m[i]) / h_max)));
    for (int k = 1; k <= n; ++k) x.push_back(s.r_m[i] + (s.r_m[i + 1] - s.r_m[i]) * k / n);
  }
  return x;
}

Eigen::VectorXd sorted_frequencies(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

// Hermite-cubic FE of flap (lag = true adds −Ω² M, uses lag EI).
Eigen::VectorXd fe_bending(const BladeDescription& b, double omega, bool lag) {
  const BladeStations& s = b.stations;
  const std::vector<double> x = mesh(s, 0.03);
  const int ne = static_cast<int>(x.size()) - 1, ndof = 2 * (ne + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ndof, ndof), M = Eigen::MatrixXd::Zero(ndof, ndof);
  const double gp[] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const double gw[] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                       0.2369268850561891};
  const std::vector<double>& EI = lag ? s.lag_EI_N_m2 : s.flap_EI_N_m2;
  for (int e = 0; e < ne; ++e) {
    const double h = x[e + 1] - x[e];
    for (int g = 0; g < 5; ++g) {
      const double t = 0.5 * (gp[g] + 1.0), w = 0.5 * gw[g] * h, r = x[e] + t * h;
      const Eigen::Vector4d N(1 - 3 * t * t + 2 * t * t * t, h * (t - 2 * t * t + t * t * t), 3 * t * t - 2 * t * t * t,
                              h * (-t * t + t * t * t));
      const Eigen::Vector4d dN = Eigen::Vector4d(-6 * t + 6 * t * t, h * (1 - 4 * t + 3 * t * t), 6 * t - 6 * t * t,
                                                 h * (-2 * t + 3 * t * t)) / h;
      const Eigen::Vector4d d2N = Eigen::Vector4d(-6 + 12 * t, h * (-4 + 6 * t), 6 - 12 * t, h * (-2 + 6 * t)) / (h * h);
      const double m = lerp_table(s.r_m, s.mass_kg_per_m, r);
      const Eigen::Matrix4d ke = w * (lerp_table(s.r_m, EI, r) * d2N * d2N.transpose() +
                                      omega * omega * tension_per_omega2(s, r) * dN * dN.transpose() -
                                      (lag ? omega * omega * m : 0.0) * N * N.transpose());
      K.block<4, 4>(2 * e, 2 * e) += ke;
      M.block<4, 4>(2 * e, 2 * e) += w * m * N * N.transpose();
    }
  }
  const BendingRoot& root = lag ? b.root.lag : b.root.flap;
  const int first = root.clamped ? 2 : 1;  // drop w(e) (and w'(e) when clamped)
  if (!root.clamped) K(1, 1) += root.spring_N_m_per_rad;
  const int n = ndof - first;
  return sorted_frequencies(K.bottomRightCorner(n, n), M.bottomRightCorner(n, n));
}

// Linear-element FE of torsion with the propeller moment and the root spring.
Eigen::VectorXd fe_torsion(const BladeDescription& b, double omega) {
  const BladeStations& s = b.stations;
  const std::vector<double> x = mesh(s, 0.008);
  const int ne = static_cast<int>(x.size()) - 1, ndof = ne + 1;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ndof, ndof), M = Eigen::MatrixXd::Zero(ndof, ndof);
  const double gp = 1.0 / std::sqrt(3.0);
  for (int e = 0; e < ne; ++e) {
    const double h = x[e + 1] - x[e];
    for (double sg : {-gp, gp}) {
      const double t = 0.5 * (sg + 1.0), w = 0.5 * h, r = x[e] + t * h;
      const Eigen::Vector2d N(1 - t, t), dN(-1 / h, 1 / h);
      const double I = lerp_table(s.r_m, s.polar_inertia_kg_m, r);
      const double I_prop = I - 2.0 * lerp_table(s.r_m, s.thickness_inertia_kg_m, r);
      K.block<2, 2>(e, e) += w * (lerp_table(s.r_m, s.torsion_GJ_N_m2, r) * dN * dN.transpose() +
                                  omega * omega * I_prop * N * N.transpose());
      M.block<2, 2>(e, e) += w * I * N * N.transpose();
    }
  }
  if (std::isinf(b.root.torsion_spring_N_m_per_rad))
    return sorted_frequencies(K.bottomRightCorner(ndof - 1, ndof - 1), M.bottomRightCorner(ndof - 1, ndof - 1));
  K(0, 0) += b.root.torsion_spring_N_m_per_rad;
  return sorted_frequencies(K, M);
}

void compare(const BladeDescription& b, const std::string& label, double bend_tol, double torsion_tol) {
  const double omega = b.omega_rad_s;
  const BladeModes modes = ModalAnalysis(b, 20).solve(omega, 6);
  const Eigen::VectorXd flap = fe_bending(b, omega, false), lag = fe_bending(b, omega, true);
  const Eigen::VectorXd torsion = fe_torsion(b, omega);
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT(report(label + " flap " + std::to_string(k + 1) + " vs FE (rad/s)", modes[Dof::Flap].mode(k).frequency_rad_s,
                     flap(k), bend_tol), bend_tol);
    EXPECT_LT(report(label + " lag " + std::to_string(k + 1) + " vs FE (rad/s)", modes[Dof::Lag].mode(k).frequency_rad_s,
                     lag(k), bend_tol), bend_tol);
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(report(label + " torsion " + std::to_string(k + 1) + " vs FE (rad/s)",
                     modes[Dof::Torsion].mode(k).frequency_rad_s, torsion(k), torsion_tol),
              torsion_tol);
}

// Accuracy of the FE reference. Bending (Hermite cubics, h = 3 cm): discretisation O(h⁴), measured by halving
// h from 6 cm as ≈ 1.3e-6 on the first lag mode; rounding ≈ ε·λ_max/λ ≈ 1e-6 for the stiff lag EI (λ_max of
// the FE grows as h⁻⁴, so a finer mesh is worse, not better). Tolerance 1e-5. Torsion (linear elements,
// h = 8 mm): O(h²) ≈ (βh)²/12 ≈ 2e-5 for the third mode, tolerance 1e-4. The Ritz side is converged to
// < 1e-8 in these modes (see the n → 2n test).
TEST(BladeSecondMethodValidation, Bo105BladeMatchesFiniteElements) {
  compare(bo105_blade(), "bo105", 1e-5, 1e-4);
}

TEST(BladeSecondMethodValidation, HingedBladeWithSpringsMatchesFiniteElements) {
  BladeDescription b = bo105_blade();
  b.root.flap = BendingRoot::hinge(1.1333e5);  // Padfield's centre-spring value, here at the hinge
  b.root.lag = BendingRoot::hinge(2.0e4);
  b.root.torsion_spring_N_m_per_rad = 5.0e3;
  b.stations.thickness_inertia_kg_m.assign(b.stations.r_m.size(), 0.004);
  compare(b, "hinged", 1e-5, 1e-4);
}

}  // namespace
}  // namespace rotorsim::blade
