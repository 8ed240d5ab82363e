// Validation: the Bo105-like blade of config/bo105.yaml (an ESTIMATE, see docs/validation/blade.md) meets
// the frequency, inertia and Lock-number targets; convergence in the number of assumed functions;
// mass-orthogonality and the normalisation convention of its mode shapes.
#include "blade_test_util.hpp"
#include "rotorsim/blade/blade_integrals.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/math/atmosphere.hpp"
#include "rotorsim/math/gauss_legendre.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotorsim::blade {
namespace {

const std::string kSource = ROTORSIM_SOURCE_DIR;

struct Bo105 {
  config::AircraftConfig aircraft = config::load_aircraft_config(kSource + "/config/bo105.yaml");
  const BladeDescription& blade() const { return aircraft.blade.description; }
};

bool within(const char* what, double got, double lo, double hi) {
  std::printf("  %-38s %.4f  (target %.4f .. %.4f)%s\n", what, got, lo, hi, got >= lo && got <= hi ? "" : "  MISSED");
  return got >= lo && got <= hi;
}

TEST(BladeBo105Validation, RotatingFrequenciesMeetTheTargets) {
  const Bo105 bo;
  const BladeModes m = ModalAnalysis(bo.blade(), 20).solve(bo.aircraft.main_rotor.omega_rad_s, 6);
  EXPECT_TRUE(within("1st flap /rev (1.12 +- 0.02)", m[Dof::Flap].mode(0).frequency_per_rev, 1.10, 1.14));
  EXPECT_TRUE(within("1st lag /rev (0.70 +- 0.03)", m[Dof::Lag].mode(0).frequency_per_rev, 0.67, 0.73));
  EXPECT_TRUE(within("1st torsion /rev (3.6 +- 0.2)", m[Dof::Torsion].mode(0).frequency_per_rev, 3.4, 3.8));
  // "Near 8/rev" (paper §3.4) read as 8 ± 0.5/rev: within half a harmonic of 8P.
  EXPECT_TRUE(within("4th flap /rev (near 8)", m[Dof::Flap].mode(3).frequency_per_rev, 7.5, 8.5));
}

TEST(BladeBo105Validation, FlapInertiaAndLockNumberMeetTheTargets) {
  const Bo105 bo;
  const BladeIntegrals I = blade_integrals(bo.blade());
  const auto& rotor = bo.aircraft.main_rotor;
  const double rho = math::isa_atmosphere(bo.aircraft.environment.altitude_m,
                                          bo.aircraft.environment.isa_temperature_offset_K).density_kg_m3;
  const double gamma = lock_number(rho, rotor.lift_slope_per_rad, rotor.chord_m, rotor.radius_m, I.flap_inertia_kg_m2);
  std::printf("  blade mass %.2f kg, rho %.4f kg/m^3, a %.3f /rad, c %.3f m\n", I.mass_kg, rho,
              rotor.lift_slope_per_rad, rotor.chord_m);
  EXPECT_TRUE(within("I_beta about the rotor centre, kg m^2", I.flap_inertia_kg_m2, 220.0, 232.0));
  EXPECT_TRUE(within("Lock number rho a c R^4 / I_beta", gamma, 5.0, 5.1));
}

TEST(BladeBo105Validation, StandaloneBladeFileEqualsTheAircraftSection) {
  const Bo105 bo;
  const BladeDescription alone = config::load_blade_file(kSource + "/config/blades/bo105.yaml").description;
  const BladeModes a = ModalAnalysis(bo.blade(), 20).solve(44.4, 6);
  const BladeModes b = ModalAnalysis(alone, 20).solve(44.4, 6);
  for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion})
    for (int k = 0; k < 6; ++k) EXPECT_EQ(a[d].mode(k).frequency_rad_s, b[d].mode(k).frequency_rad_s);
}

TEST(BladeBo105Validation, SixthFrequencyConvergesFromNTo2NFunctions) {
  const Bo105 bo;
  const double omega = bo.aircraft.main_rotor.omega_rad_s;
  for (int n : {10, 20}) {
    const BladeModes coarse = ModalAnalysis(bo.blade(), n).solve(omega, 6);
    const BladeModes fine = ModalAnalysis(bo.blade(), 2 * n).solve(omega, 6);
    for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion}) {
      const double w1 = coarse[d].mode(5).frequency_rad_s, w2 = fine[d].mode(5).frequency_rad_s;
      const double change = std::abs(w1 - w2) / w2;
      std::printf("  %-7s 6th mode: n=%2d %.6f rad/s, 2n=%2d %.6f rad/s, change %.2e\n", to_string(d), n, w1, 2 * n,
                  w2, change);
      // Ritz frequencies converge from above: refining must not raise them (beyond rounding).
      EXPECT_LE(w2, w1 * (1.0 + 1e-12));
      // At the default n = 20 the 6th frequency must be settled to 1e-4 (tolerance of the fan plot's use).
      if (n == 20) {
        std::printf("    (tol 1e-4)\n");
        EXPECT_LT(change, 1e-4);
      }
    }
  }
}

// Mass matrix of the sampled shapes, by Gauss quadrature on each table interval (independent of the
// assembled matrices), as ∫ m φ_i φ_j dr (bending) or ∫ I_θ φ_i φ_j dr (torsion).
Eigen::MatrixXd sampled_mass(const BladeDescription& b, const ModeSet& set) {
  const BladeStations& s = b.stations;
  const std::vector<double>& density = set.dof() == Dof::Torsion ? s.polar_inertia_kg_m : s.mass_kg_per_m;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(set.size(), set.size());
  const math::GaussLegendreRule g = math::gauss_legendre(40, 0.0, 1.0);
  for (std::size_t i = 0; i + 1 < s.r_m.size(); ++i)
    for (Eigen::Index q = 0; q < g.nodes.size(); ++q) {
      const double t = g.nodes(q), h = s.r_m[i + 1] - s.r_m[i], r = s.r_m[i] + t * h;
      const double rho = density[i] + t * (density[i + 1] - density[i]);
      Eigen::VectorXd phi(set.size());
      for (int k = 0; k < set.size(); ++k) phi(k) = set.sample(k, r).value;
      M += (g.weights(q) * h * rho) * phi * phi.transpose();
    }
  return M;
}

TEST(BladeBo105Validation, ModeShapesAreMassOrthogonalAndNormalisedAtTheTip) {
  const Bo105 bo;
  const BladeModes m = ModalAnalysis(bo.blade(), 20).solve(44.4, 6);
  for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion}) {
    const ModeSet& set = m[d];
    const Eigen::MatrixXd M = sampled_mass(bo.blade(), set);
    double worst_off = 0.0, worst_mass = 0.0, worst_tip = 0.0;
    for (int i = 0; i < set.size(); ++i) {
      for (int j = 0; j < set.size(); ++j)
        if (i != j) worst_off = std::max(worst_off, std::abs(M(i, j)) / std::sqrt(M(i, i) * M(j, j)));
      worst_mass = std::max(worst_mass, std::abs(M(i, i) - set.mode(i).generalised_mass) / M(i, i));
      // Convention: φ(R) = +1 (tip-unity normalisation) for every mode of this blade.
      EXPECT_EQ(set.mode(i).normalisation, Normalisation::TipUnity);
      worst_tip = std::max(worst_tip, std::abs(set.sample(i, bo.blade().radius_m).value - 1.0));
    }
    std::printf("  %-7s max |M_ij|/sqrt(M_ii M_jj) %.1e (tol 1e-8); generalised mass vs quadrature %.1e (tol 1e-10);"
                " |phi(R) - 1| %.1e (tol 1e-12)\n", to_string(d), worst_off, worst_mass, worst_tip);
    EXPECT_LT(worst_off, 1e-8);
    EXPECT_LT(worst_mass, 1e-10);
    EXPECT_LT(worst_tip, 1e-12);
  }
}

TEST(BladeBo105Validation, RootBoundaryConditionsHoldInEveryMode) {
  const Bo105 bo;
  const BladeModes m = ModalAnalysis(bo.blade(), 20).solve(44.4, 6);
  const double e = bo.blade().root_offset_m;
  for (Dof d : {Dof::Flap, Dof::Lag})
    for (int i = 0; i < 6; ++i) {
      const ShapeSample root = m[d].sample(i, e);
      EXPECT_EQ(root.value, 0.0) << to_string(d) << " mode " << i + 1;
      EXPECT_EQ(root.slope_per_m, 0.0) << to_string(d) << " mode " << i + 1;
    }
  std::printf("  flap and lag: value and slope exactly 0 at the clamped root r = %.3f m in all 12 modes\n", e);
  // Torsion on the control spring: the natural condition GJ θ'(e) = K θ(e) holds only as the Ritz series
  // converges, so it is checked to the accuracy that convergence gives at n = 20.
  const double K = bo.blade().root.torsion_spring_N_m_per_rad, GJ = bo.blade().stations.torsion_GJ_N_m2.front();
  for (int i = 0; i < 3; ++i) {
    const ShapeSample root = m[Dof::Torsion].sample(i, e);
    const double residual = std::abs(GJ * root.slope_per_m - K * root.value) / (K * std::abs(root.value));
    std::printf("  torsion mode %d: |GJ theta' - K theta| / |K theta| at the root = %.1e (tol 1e-2)\n", i + 1, residual);
    EXPECT_LT(residual, 1e-2);
  }
}

}  // namespace
}  // namespace rotorsim::blade
