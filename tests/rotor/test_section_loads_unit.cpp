// Unit tests of the rotor load stage: the whole stage (section flow, one LbBatch step, D'Alembert,
// rotation to A, modal forcing, root loads) allocates nothing and reruns bit-identically; one batch call
// gives the numbers of the elements stepped one at a time through lb_step; bad set-up data is rejected.
#include "polynomial_modes.hpp"
#include "section_loads_test_support.hpp"

#include "alloc_counter.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/rotations.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/flow_angle.hpp"
#include "rotorsim/rotor/modal_forcing.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/span_quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace rotorsim::rotor {
namespace {

using math::deg_to_rad;

constexpr std::size_t kBlades = 4, kElements = 20, kN = kBlades * kElements;
constexpr double kRoot = 0.5, kTip = 4.9, kOmega = 44.4, kDt = 0.002, kRho = 1.225, kSound = 340.0;

// A 4 x 20 rotor in forward flight with a rough flow at each element: rotation + forward speed give the
// chordwise and radial components (reversed flow inboard on the retreating side), inflow and a flap
// rate give the normal one; twist, collective and cyclic set the section pitch.
struct Rotor {
  SpanQuadrature quad = uniform_midpoint_quadrature(kRoot, kTip, static_cast<int>(kElements));
  SectionModel model{kBlades, std::vector<SectionProperties>(kElements, {0.27, 0.02, 8.0, 0.012, 0.01})};
  std::vector<Eigen::Matrix3d> R_b_from_A = std::vector<Eigen::Matrix3d>(kN);
  std::vector<double> ux = std::vector<double>(kN), uy = ux, uz = ux, rate = ux, ax = ux, ay = ux, az = ux, tdd = ux;
  ElementVectorStore r_A{kN}, df_A{kN}, dm_A{kN};

  Rotor() {
    for (std::size_t i = 0; i < kBlades; ++i)
      for (std::size_t j = 0; j < kElements; ++j) {
        const std::size_t p = i * kElements + j;
        const double r = quad.r_m[j];
        R_b_from_A[p] = math::Rx(deg_to_rad(8.0) - deg_to_rad(8.0) * (r / kTip - 0.75));
        r_A.x[p] = r - kRoot;
        r_A.z[p] = 0.03 * (r - kRoot);
      }
  }
  // Inputs of step k (written into the preallocated arrays: no allocation).
  void inputs(int k) {
    const double V = 70.0;
    for (std::size_t i = 0; i < kBlades; ++i) {
      const double psi = kOmega * kDt * k + math::kTwoPi * static_cast<double>(i) / kBlades;
      for (std::size_t j = 0; j < kElements; ++j) {
        const std::size_t p = i * kElements + j;
        const double r = quad.r_m[j];
        const double theta = deg_to_rad(8.0) - deg_to_rad(8.0) * (r / kTip - 0.75) + deg_to_rad(4.0) * std::sin(psi);
        const double ut = kOmega * r + V * std::sin(psi), up = -8.0 - 3.0 * std::cos(psi);  // air: -ut, up (A)
        // Air in the pitched section frame: Rx(theta) (0, -ut, up).
        ux[p] = V * std::cos(psi);
        uy[p] = -std::cos(theta) * ut + std::sin(theta) * up;
        uz[p] = std::sin(theta) * ut + std::cos(theta) * up;
        rate[p] = deg_to_rad(4.0) * kOmega * std::cos(psi);
        ax[p] = -kOmega * kOmega * r;
        ay[p] = 3.0 * std::sin(psi);
        az[p] = 40.0 * std::cos(psi);
        tdd[p] = -deg_to_rad(4.0) * kOmega * kOmega * std::sin(psi);
      }
    }
  }
  SectionFlowInput flow() const { return {{ux.data(), uy.data(), uz.data()}, rate.data(), kRho, kSound}; }
};

blade::ShapeTable polynomial_modes(const std::vector<double>& r, int n_modes) {
  return rotorsim::test::polynomial_modes(r, n_modes, kRoot, kTip);
}

// The whole load stage for `steps` frames; everything it produced is appended to `trace` (whose
// capacity is reserved beforehand, so appending does not allocate).
void run_stage(Rotor& rotor, aero::LbBatch& lb, const ModalForcing& mf, SectionWorkspace& ws, std::vector<double>& Q,
               std::array<BladeRootLoads, kBlades>& root, int steps, std::vector<double>& trace) {
  for (int k = 0; k < steps; ++k) {
    rotor.inputs(k);
    section_aero_loads(rotor.model, rotor.flow(), kDt, lb, ws);
    dalembert_loads(rotor.model, {{rotor.ax.data(), rotor.ay.data(), rotor.az.data()}, rotor.tdd.data()}, ws);
    rotate_b_to_A(kN, rotor.R_b_from_A.data(), ws.df_b.in(), rotor.df_A.out());
    rotate_b_to_A(kN, rotor.R_b_from_A.data(), ws.dm_b.in(), rotor.dm_A.out());
    mf.generalised_forces(rotor.df_A.in(), rotor.dm_A.in(), Q.data());
    blade_root_loads(kBlades, kElements, rotor.quad.weight_m.data(), rotor.r_A.in(), rotor.df_A.in(),
                     rotor.dm_A.in(), root.data());
    for (double q : Q) trace.push_back(q);
    for (const BladeRootLoads& b : root)
      for (int c = 0; c < 3; ++c) {
        trace.push_back(b.force_N[c]);
        trace.push_back(b.moment_Nm[c]);
      }
    for (std::size_t p = 0; p < kN; ++p) trace.push_back(ws.m_aero_b.x[p]);
  }
}

TEST(RotorSectionStage, WholeLoadStageAllocatesNothingAndRerunsBitIdentically) {
  const aero::LbModel m = test::naca0012_model(aero::LbMode::Full, false);
  Rotor rotor;
  const blade::ShapeTable shapes = polynomial_modes(rotor.quad.r_m, 6);
  const ModalForcing mf(kBlades, rotor.quad.weight_m, shapes, shapes, shapes);
  aero::LbBatch lb0(m, kN);
  rotor.inputs(0);
  {
    SectionWorkspace ws0(kN);
    section_flow(rotor.model, rotor.flow(), ws0);
    for (std::size_t p = 0; p < kN; ++p)
      lb0.set_steady(p, {ws0.alpha_rad[p], rotor.rate[p], ws0.mach[p], ws0.speed_normal_m_s[p], 0.27, kDt});
  }
  const int steps = 150;  // 150 x 5.1 deg: two revolutions, through reversed flow and stall
  auto run = [&](std::size_t* allocations) {
    aero::LbBatch lb = lb0;  // copy at set-up: both runs start from the same state
    SectionWorkspace ws(kN);
    std::vector<double> Q(mf.size());
    std::array<BladeRootLoads, kBlades> root{};
    std::vector<double> trace;
    trace.reserve(static_cast<std::size_t>(steps) * (mf.size() + 6 * kBlades + kN));
    const rotorsim::test::AllocationCounter counter;
    run_stage(rotor, lb, mf, ws, Q, root, steps, trace);
    *allocations = counter.count();
    return trace;
  };
  std::size_t a1 = 0, a2 = 0;
  const std::vector<double> t1 = run(&a1), t2 = run(&a2);
  bool finite = true;
  for (double v : t1) finite = finite && std::isfinite(v);
  const bool same = t1.size() == t2.size() && std::memcmp(t1.data(), t2.data(), t1.size() * sizeof(double)) == 0;
  std::printf("4 x 20 elements, %d steps, full L-B: allocations %zu and %zu (want 0); %zu outputs bit-identical: %d; "
              "all finite: %d\n",
              steps, a1, a2, t1.size(), same, finite);
  EXPECT_EQ(a1, 0u);
  EXPECT_EQ(a2, 0u);
  EXPECT_TRUE(same);
  EXPECT_TRUE(finite);
}

// One batch call against each element stepped alone through lb_step, with the L-B inputs formed by the
// header's definitions (alpha = atan2(u_z, -u_y) by flow_atan2, tested against std::atan2 on its own,
// V_n = |(u_y, u_z)|, M = V_n / a) computed here the same way (the same operations in the same order, so
// the same bits): the coefficients must agree exactly
// (LbBatch is bit-identical to lb_step by its own tests), and the forces and moments, formed here from
// lb_step's coefficients by the header's formulas, to round-off (1e-14 relative).
TEST(RotorSectionStage, OneBatchCallMatchesElementsSteppedOneAtATimeThroughLbStep) {
  const aero::LbModel m = test::naca0012_model(aero::LbMode::Full, true);
  Rotor rotor;
  aero::LbBatch lb(m, kN);
  std::vector<aero::LbState> s(kN);
  SectionWorkspace ws(kN);
  double worst_coef = 0.0, worst_load = 0.0;
  for (int k = 0; k < 120; ++k) {
    rotor.inputs(k);
    section_aero_loads(rotor.model, rotor.flow(), kDt, lb, ws);
    for (std::size_t p = 0; p < kN; ++p) {
      const double uxp = rotor.ux[p], uy = rotor.uy[p], uz = rotor.uz[p];
      const double alpha = flow_atan2(uz, -uy + 0.0);  // = std::atan2 within an ulp (test_flow_angle.cpp)
      const double vn = std::sqrt(uy * uy + uz * uz);
      const double mach = vn * (1.0 / kSound);
      const double c = 0.27, y_qc = 0.02;
      const aero::LbOutput o = aero::lb_step(m, s[p], {alpha, rotor.rate[p], mach, vn, c, kDt});
      worst_coef = std::max({worst_coef, std::abs(o.cn - ws.cn[p]), std::abs(o.cc - ws.cc[p]),
                             std::abs(o.cm - ws.cm[p]), std::abs(o.cd - ws.cd[p])});
      EXPECT_EQ(o.cn, ws.cn[p]);
      EXPECT_EQ(o.cc, ws.cc[p]);
      EXPECT_EQ(o.cm, ws.cm[p]);
      const double q = 0.5 * kRho * vn * vn;
      const double f[3] = {0.5 * kRho * vn * c * o.cd * uxp, q * c * o.cc, q * c * o.cn};
      const double mx = q * c * c * o.cm + y_qc * f[2], mz = -y_qc * f[0];
      const double scale = q * c + 1e-300;
      const double e = std::max({std::abs(f[0] - ws.f_aero_b.x[p]), std::abs(f[1] - ws.f_aero_b.y[p]),
                                 std::abs(f[2] - ws.f_aero_b.z[p]), std::abs(mx - ws.m_aero_b.x[p]) / c,
                                 std::abs(mz - ws.m_aero_b.z[p]) / c}) /
                       scale;
      worst_load = std::max(worst_load, e);
      EXPECT_LT(e, 1e-14) << "element " << p << " step " << k;
    }
  }
  std::printf("80 elements x 120 steps: batch vs lb_step one at a time: max |coefficient difference| %.1e (want 0), "
              "max load difference / (q c) %.1e (tol 1e-14)\n",
              worst_coef, worst_load);
}

TEST(RotorSectionStage, BadSetUpDataIsRejectedWithTheStationAndTheValue) {
  const SectionProperties good{0.27, 0.0, 8.0, 0.01, 0.0};
  SectionProperties bad = good;
  bad.chord_m = 0.0;
  try {
    SectionModel(4, {good, bad});
    ADD_FAILURE() << "zero chord accepted";
  } catch (const InputError& e) {
    std::printf("zero chord: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("station 1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("chord_m"), std::string::npos);
  }
  bad = good;
  bad.mass_per_length_kg_m = -1.0;
  EXPECT_THROW(SectionModel(4, {bad}), InputError);
  EXPECT_THROW(SectionModel(0, {good}), InputError);

  const SpanQuadrature q = uniform_midpoint_quadrature(kRoot, kTip, 5);
  const blade::ShapeTable ok = polynomial_modes(q.r_m, 2);
  blade::ShapeTable shifted = ok;
  shifted.r_m[2] += 1e-3;
  try {
    ModalForcing(1, q.weight_m, ok, shifted, ok);
    ADD_FAILURE() << "mismatched stations accepted";
  } catch (const InputError& e) {
    std::printf("mismatched lag stations: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("lag"), std::string::npos);
  }
  EXPECT_THROW(ModalForcing(1, std::vector<double>(4, 0.1), ok, ok, ok), InputError);
  EXPECT_THROW(midpoint_quadrature({1.0, 1.0}), InputError);
}

}  // namespace
}  // namespace rotorsim::rotor
