// Unit: mode-shape sampling allocates nothing and is consistent with the stored coefficients; the
// analysis is deterministic (bit-identical reruns) and refuses impossible requests.
#include "alloc_counter.hpp"
#include "blade_test_util.hpp"
#include "rotorsim/blade/modal_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rotorsim::blade {
namespace {

BladeDescription two_segment_blade() {
  BladeDescription b = test::uniform_blade(0.3, 4.61, 6.0, 1.0e5, 44.4, 1.0e4, 0.03);
  BladeStations& s = b.stations;
  s.r_m = {0.3, 1.0, 4.91};
  s.mass_kg_per_m = {12.0, 6.0, 7.0};
  s.flap_EI_N_m2 = {3e4, 1e4, 1e4};
  s.lag_EI_N_m2 = {5e4, 3e5, 3e5};
  s.torsion_GJ_N_m2 = {1e4, 8e3, 8e3};
  s.polar_inertia_kg_m = {0.05, 0.03, 0.03};
  s.thickness_inertia_kg_m = {0.0, 0.0, 0.0};
  s.cg_offset_m = {0.0, 0.0, 0.0};
  s.pretwist_rad = {0.0, 0.0, 0.0};
  b.root.torsion_spring_N_m_per_rad = 2e4;
  return b;
}

TEST(BladeModeSampling, SamplingAllocatesNothing) {
  const BladeModes m = ModalAnalysis(two_segment_blade(), 20).solve(44.4, 6);
  double sink = 0.0;
  rotorsim::test::AllocationCounter c;
  for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion})
    for (int i = 0; i < 6; ++i)
      for (int s = 0; s <= 20; ++s) {
        const ShapeSample p = m[d].sample(i, 0.3 + 4.61 * s / 20.0);
        sink += p.value + p.slope_per_m + p.curvature_per_m2;
      }
  EXPECT_EQ(c.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(BladeModeSampling, TableSamplingMatchesPointSampling) {
  const BladeModes m = ModalAnalysis(two_segment_blade(), 12).solve(44.4, 4);
  const std::vector<double> r{0.3, 0.8, 2.0, 4.91};
  const ShapeTable t = m[Dof::Lag].sample(r);
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < 4; ++i) {
      const ShapeSample p = m[Dof::Lag].sample(i, r[static_cast<std::size_t>(s)]);
      EXPECT_EQ(t.value(s, i), p.value);
      EXPECT_EQ(t.slope_per_m(s, i), p.slope_per_m);
      EXPECT_EQ(t.curvature_per_m2(s, i), p.curvature_per_m2);
    }
}

TEST(BladeModeSampling, SlopeAndCurvatureAreDerivativesOfTheShape) {
  const BladeModes m = ModalAnalysis(two_segment_blade(), 16).solve(44.4, 4);
  const double h = 1e-5;
  for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion})
    for (int i = 0; i < 4; ++i)
      for (double r : {0.9, 2.5, 4.2}) {
        const ShapeSample c = m[d].sample(i, r), lo = m[d].sample(i, r - h), hi = m[d].sample(i, r + h);
        EXPECT_NEAR(c.slope_per_m, (hi.value - lo.value) / (2 * h), 1e-6 * (1 + std::abs(c.slope_per_m)));
        EXPECT_NEAR(c.curvature_per_m2, (hi.slope_per_m - lo.slope_per_m) / (2 * h),
                    1e-5 * (1 + std::abs(c.curvature_per_m2)));
      }
}

TEST(BladeModeSampling, TwoRunsAreBitIdentical) {
  const BladeDescription b = two_segment_blade();
  const BladeModes a = ModalAnalysis(b, 20).solve(40.0, 6);
  const BladeModes c = ModalAnalysis(b, 20).solve(40.0, 6);
  for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion}) {
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(std::memcmp(&a[d].mode(i).frequency_rad_s, &c[d].mode(i).frequency_rad_s, sizeof(double)), 0);
      EXPECT_EQ(a[d].mode(i).generalised_mass, c[d].mode(i).generalised_mass);
    }
    EXPECT_EQ(std::memcmp(a[d].coefficients().data(), c[d].coefficients().data(),
                          sizeof(double) * static_cast<std::size_t>(a[d].coefficients().size())),
              0);
  }
}

TEST(BladeModeSampling, FrequenciesPerRevAreFiniteAtZeroRotorSpeed) {
  const BladeModes m = ModalAnalysis(two_segment_blade(), 10).solve(0.0, 6);
  for (Dof d : {Dof::Flap, Dof::Lag, Dof::Torsion})
    for (const Mode& mode : m[d].modes()) {
      EXPECT_TRUE(std::isfinite(mode.frequency_per_rev));
      EXPECT_DOUBLE_EQ(mode.frequency_per_rev, mode.frequency_rad_s / 44.4);  // per nominal rev
    }
}

TEST(BladeModeSampling, ModeWithANodeAtTheTipIsScaledByItsPeak) {
  // A very heavy tip (50 000 t/m over the last 4 cm: a test device, not a blade) pins the tip in the
  // higher flap modes; the 4th mode then has |φ(R)| < 1e-3 of its peak and is normalised to a peak of +1.
  BladeDescription b = test::uniform_blade(0.0, 5.0, 6.0, 1.0e5, 40.0);
  BladeStations& s = b.stations;
  s.r_m = {0.0, 4.95, 4.96, 5.0};
  s.mass_kg_per_m = {6.0, 6.0, 5e7, 5e7};
  for (auto* col : {&s.flap_EI_N_m2, &s.lag_EI_N_m2}) col->assign(4, 1.0e5);
  s.torsion_GJ_N_m2.assign(4, 1.0e4);
  s.polar_inertia_kg_m.assign(4, 0.03);
  s.thickness_inertia_kg_m.assign(4, 0.0);
  s.cg_offset_m.assign(4, 0.0);
  s.pretwist_rad.assign(4, 0.0);
  const ModeSet flap = ModalAnalysis(b, 20).solve(Dof::Flap, 40.0, 6, 40.0);
  EXPECT_EQ(flap.mode(0).normalisation, Normalisation::TipUnity);
  EXPECT_DOUBLE_EQ(flap.sample(0, 5.0).value, 1.0);
  ASSERT_EQ(flap.mode(3).normalisation, Normalisation::MaxUnity);
  double grid_peak = 0.0, fine_peak = 0.0;
  for (int j = 0; j <= 200; ++j) {
    const double v = flap.sample(3, 5.0 * j / 200.0).value;
    if (std::abs(v) > std::abs(grid_peak)) grid_peak = v;
  }
  for (int j = 0; j <= 4000; ++j) fine_peak = std::max(fine_peak, std::abs(flap.sample(3, 5.0 * j / 4000.0).value));
  std::printf("  mode 4: tip %.2e, peak on the 201-point grid %.12f, on a 4001-point grid %.6f\n",
              flap.sample(3, 5.0).value, grid_peak, fine_peak);
  EXPECT_LT(std::abs(flap.sample(3, 5.0).value), 1e-3);
  EXPECT_NEAR(grid_peak, 1.0, 1e-12);
  EXPECT_NEAR(fine_peak, 1.0, 1e-2);
}

TEST(BladeModeSampling, RefusesMoreModesThanFunctionsAndBadBlades) {
  const ModalAnalysis a(two_segment_blade(), 4);
  EXPECT_THROW(a.solve(44.4, 5), std::invalid_argument);
  EXPECT_THROW(a.solve(-1.0, 2), std::invalid_argument);
  EXPECT_THROW(ModalAnalysis(two_segment_blade(), kMaxAssumedFunctions + 1), std::invalid_argument);
  BladeDescription bad = two_segment_blade();
  bad.stations.lag_EI_N_m2[1] = 0.0;
  EXPECT_THROW(ModalAnalysis(bad, 8), std::invalid_argument);
  bad = two_segment_blade();
  bad.stations.r_m[1] = 0.2;
  EXPECT_THROW(ModalAnalysis(bad, 8), std::invalid_argument);
  const BladeModes m = a.solve(44.4, 2);
  EXPECT_THROW(m[Dof::Flap].sample(0, 5.5), std::out_of_range);
}

}  // namespace
}  // namespace rotorsim::blade
