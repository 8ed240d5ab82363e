// Validation: articulated (hinged) rigid-blade limits in flap and lag, and uniform torsion with the
// propeller moment and the pitch-control spring, against closed forms derived here.
#include "blade_test_util.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotorsim::blade {
namespace {

using test::report;
using test::uniform_blade;

constexpr double kR = 4.91, kMass = 6.0, kOmega = 44.4;

// Rigid blade on a hinge at e·R, uniform mass: centrifugal restoring moment Ω² ∫m r x dx over the
// inertia ∫m x² dx with x = r − eR gives ν² = 1 + e ∫m x / ∫m x² = 1 + 3e/(2(1−e)); a hinge spring adds K/(I_h Ω²).
double articulated_nu2(double e, double K, double I_hinge) {
  return 1.0 + 3.0 * e / (2.0 * (1.0 - e)) + K / (I_hinge * kOmega * kOmega);
}

TEST(BladeHingedValidation, ArticulatedRigidBladeFlapFrequency) {
  for (double e : {0.05, 0.1, 0.2}) {
    const double L = kR * (1.0 - e);
    BladeDescription b = uniform_blade(e * kR, L, kMass, 1.0e8, kOmega);
    b.root.flap = BendingRoot::hinge(0.0);
    // One assumed function is the rigid rotation itself: the Rayleigh quotient must be exact.
    const double rigid = ModalAnalysis(b, 1).solve(Dof::Flap, kOmega, 1, kOmega).mode(0).frequency_per_rev;
    EXPECT_LT(report("rigid flap nu^2, e = " + std::to_string(e), rigid * rigid, articulated_nu2(e, 0, 1), 1e-12),
              1e-12);
    // Full basis on a very stiff beam: the residual elastic coupling is O(Ω²/ω_elastic²) ≈ 1e-4 here.
    const double stiff = ModalAnalysis(b, 20).solve(Dof::Flap, kOmega, 1, kOmega).mode(0).frequency_per_rev;
    EXPECT_LT(report("stiff-beam flap nu^2, e = " + std::to_string(e), stiff * stiff, articulated_nu2(e, 0, 1), 1e-3),
              1e-3);
  }
}

TEST(BladeHingedValidation, HingeSpringAddsKOverIOmegaSquared) {
  const double e = 0.1, L = kR * (1.0 - e);
  const double I_hinge = kMass * L * L * L / 3.0;
  const double K = 0.25 * I_hinge * kOmega * kOmega;  // Padfield's λβ² = 1 + Kβ/(Iβ Ω²) form
  BladeDescription b = uniform_blade(e * kR, L, kMass, 1.0e8, kOmega);
  b.root.flap = BendingRoot::hinge(K);
  b.root.lag = BendingRoot::hinge(K);
  const ModalAnalysis a(b, 1);
  const double nf = a.solve(Dof::Flap, kOmega, 1, kOmega).mode(0).frequency_per_rev;
  EXPECT_LT(report("rigid flap nu^2 with spring", nf * nf, articulated_nu2(e, K, I_hinge), 1e-12), 1e-12);
  // Lag: no out-of-plane restoring term, so ν_ζ² = 3e/(2(1−e)) + K/(I_h Ω²).
  const double nl = a.solve(Dof::Lag, kOmega, 1, kOmega).mode(0).frequency_per_rev;
  EXPECT_LT(report("rigid lag nu^2 with spring", nl * nl, articulated_nu2(e, K, I_hinge) - 1.0, 1e-12), 1e-12);
}

TEST(BladeHingedValidation, FreeLagHingeRigidBladeFrequency) {
  const double e = 0.05, L = kR * (1.0 - e);
  BladeDescription b = uniform_blade(e * kR, L, kMass, 1.0e8, kOmega);
  b.root.lag = BendingRoot::hinge(0.0);
  const double nl = ModalAnalysis(b, 20).solve(Dof::Lag, kOmega, 1, kOmega).mode(0).frequency_per_rev;
  EXPECT_LT(report("stiff-beam lag nu^2, e = 0.05", nl * nl, 3.0 * e / (2.0 * (1.0 - e)), 2e-3), 2e-3);
}

TEST(BladeHingedValidation, StiffHingeSpringApproachesTheCantilever) {
  BladeDescription clamped = uniform_blade(0.3, 4.61, kMass, 1.0e5, kOmega);
  BladeDescription hinged = clamped;
  hinged.root.flap = BendingRoot::hinge(1.0e9);  // 1e4 × the blade's EI/L: a nearly rigid root
  const ModeSet c = ModalAnalysis(clamped, 20).solve(Dof::Flap, kOmega, 3, kOmega);
  const ModeSet h = ModalAnalysis(hinged, 20).solve(Dof::Flap, kOmega, 3, kOmega);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(report("hinge K=1e9 vs clamped, flap mode " + std::to_string(k + 1), h.mode(k).frequency_rad_s,
                     c.mode(k).frequency_rad_s, 1e-3),
              1e-3);
}

// Thin rectangular section of chord c and thickness t, uniform density: I_θ = m (c² + t²)/12 about the
// centroid, I_ζζ = m t²/12. The propeller moment −Ω² ∫(η² − ζ²) dm · θ gives the factor
// f = (I_θ − 2 I_ζζ)/I_θ = (c² − t²)/(c² + t²), and ω_k² = ((2k−1)π/2)² GJ/(I_θ L²) + f Ω² (rigid root).
struct Section {
  double I_theta, I_thick, factor;
};
Section rectangle(double m, double c, double t) {
  return {m * (c * c + t * t) / 12.0, m * t * t / 12.0, (c * c - t * t) / (c * c + t * t)};
}

TEST(BladeTorsionValidation, UniformTorsionWithPropellerMoment) {
  const double L = 4.91, GJ = 1.0e4;
  const Section s = rectangle(kMass, 0.27, 0.12 * 0.27);
  std::printf("  section: I_theta %.5f kg m, I_thick %.6f kg m, propeller factor %.5f\n", s.I_theta, s.I_thick,
              s.factor);
  const ModalAnalysis a(uniform_blade(0.0, L, kMass, 1.0e5, kOmega, GJ, s.I_theta, s.I_thick), 20);
  for (double omega : {0.0, kOmega, 2.0 * kOmega}) {
    const ModeSet t = a.solve(Dof::Torsion, omega, 3, kOmega);
    for (int k = 1; k <= 3; ++k) {
      const double beta = (2 * k - 1) * math::kPi / 2.0 / L;
      const double expected = beta * beta * GJ / s.I_theta + s.factor * omega * omega;
      const double got = std::pow(t.mode(k - 1).frequency_rad_s, 2);
      EXPECT_LT(report("torsion w^2 mode " + std::to_string(k) + " at Omega " + std::to_string(omega), got, expected,
                       1e-8),
                1e-8);
    }
  }
}

TEST(BladeTorsionValidation, PitchControlSpringMatchesTranscendentalRoot) {
  // θ = cos β(L − x) is free at the tip; the root spring K θ(0) = GJ θ'(0) gives βL tan βL = K L / GJ.
  const double L = 4.61, GJ = 8.0e3, K = 2.0e4, I = 0.03;
  BladeDescription b = uniform_blade(0.3, L, kMass, 1.0e5, kOmega, GJ, I, 0.0);
  b.root.torsion_spring_N_m_per_rad = K;
  const ModeSet t = ModalAnalysis(b, 20).solve(Dof::Torsion, kOmega, 3, kOmega);
  const double rhs = K * L / GJ;
  for (int k = 0; k < 3; ++k) {
    // Root of z tan z = rhs in (kπ, kπ + π/2) by bisection.
    double lo = k * math::kPi + 1e-12, hi = k * math::kPi + math::kPi / 2.0 - 1e-12;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (mid * std::tan(mid) < rhs ? lo : hi) = mid;
    }
    const double beta = 0.5 * (lo + hi) / L;
    const double expected = beta * beta * GJ / I + kOmega * kOmega;  // thin section: factor 1
    EXPECT_LT(report("torsion w^2 with K_theta, mode " + std::to_string(k + 1),
                     std::pow(t.mode(k).frequency_rad_s, 2), expected, 1e-8),
              1e-8);
  }
}

}  // namespace
}  // namespace rotorsim::blade
