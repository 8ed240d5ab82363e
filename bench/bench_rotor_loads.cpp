// Benchmark of the rotor's element-load stage for 4 blades x 20 elements (the paper's reference
// configuration): section flow, ONE LbBatch step of all 80 elements (full L-B, NACA 0012, shed-wake lag
// off as for a rotor with dynamic inflow), D'Alembert (eqs 77-78), the rotation of df and dm to A_i, the
// modal forcing of 6 modes per DOF and the blade-root loads (eq 80). Flow history precomputed, so only
// the stage is timed. Reported per element (ns_per_element) and per stage call.
#include "polynomial_modes.hpp"
#include "rotorsim/aero/lb_batch.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/math/rotations.hpp"
#include "rotorsim/rotor/modal_forcing.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/section_loads.hpp"
#include "rotorsim/rotor/span_quadrature.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace rotorsim;
using namespace rotorsim::rotor;

constexpr std::size_t kBlades = 4, kElements = 20, kN = kBlades * kElements;
constexpr int kSteps = 71;  // 71 x 5.1 deg: a little over one revolution
constexpr double kOmega = 44.4, kDt = 0.002, kRoot = 0.5, kTip = 4.9;

blade::ShapeTable polynomial_modes(const std::vector<double>& r, int n_modes) {
  return rotorsim::test::polynomial_modes(r, n_modes, kRoot, kTip);
}

void BM_RotorLoadStage(benchmark::State& state) {
  const aero::LbBatchPath path = state.range(0) ? aero::LbBatchPath::Avx2 : aero::LbBatchPath::Portable;
  if (path == aero::LbBatchPath::Avx2 && !aero::LbBatch::avx2_available()) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  aero::AirfoilData d = config::load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca0012_lb.yaml");
  const aero::LbModel m(std::move(d.table), std::move(d.params), {aero::LbMode::Full, false});
  const SpanQuadrature quad = uniform_midpoint_quadrature(kRoot, kTip, static_cast<int>(kElements));
  const SectionModel model(kBlades, std::vector<SectionProperties>(kElements, {0.27, 0.02, 8.0, 0.012, 0.01}));
  const blade::ShapeTable shapes = polynomial_modes(quad.r_m, 6);
  const ModalForcing mf(kBlades, quad.weight_m, shapes, shapes, shapes);

  // Flow and motion history, step k at [k * kN + p]: forward flight at 70 m/s with cyclic pitch.
  const std::size_t total = kN * kSteps;
  std::vector<double> ux(total), uy(total), uz(total), rate(total), ax(total), ay(total), az(total), tdd(total);
  std::vector<Eigen::Matrix3d> R(kN);
  ElementVectorStore r_A(kN), df_A(kN), dm_A(kN);
  for (int k = 0; k < kSteps; ++k)
    for (std::size_t i = 0; i < kBlades; ++i) {
      const double psi = kOmega * kDt * k + 2.0 * M_PI * static_cast<double>(i) / kBlades;
      for (std::size_t j = 0; j < kElements; ++j) {
        const std::size_t p = i * kElements + j, h = static_cast<std::size_t>(k) * kN + p;
        const double r = quad.r_m[j];
        const double twist = 0.14 - 0.14 * (r / kTip - 0.75);
        const double theta = twist + 0.07 * std::sin(psi);
        const double ut = kOmega * r + 70.0 * std::sin(psi), up = -8.0 - 3.0 * std::cos(psi);
        ux[h] = 70.0 * std::cos(psi);
        uy[h] = -std::cos(theta) * ut + std::sin(theta) * up;
        uz[h] = std::sin(theta) * ut + std::cos(theta) * up;
        rate[h] = 0.07 * kOmega * std::cos(psi);
        ax[h] = -kOmega * kOmega * r;
        ay[h] = 3.0 * std::sin(psi);
        az[h] = 40.0 * std::cos(psi);
        tdd[h] = -0.07 * kOmega * kOmega * std::sin(psi);
        if (k == 0) {
          R[p] = math::Rx(twist);
          r_A.x[p] = r - kRoot;
        }
      }
    }
  aero::LbBatch lb(m, kN);
  lb.set_path(path);
  SectionWorkspace ws(kN);
  for (std::size_t p = 0; p < kN; ++p) {
    const double vn = std::hypot(uy[p], uz[p]);
    lb.set_steady(p, {std::atan2(uz[p], -uy[p]), rate[p], vn / 340.0, vn, 0.27, kDt});
  }
  std::vector<double> Q(mf.size());
  std::array<BladeRootLoads, kBlades> root{};
  int k = 0;
  const int part = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const std::size_t h = static_cast<std::size_t>(k) * kN;
    const SectionFlowInput flow{{&ux[h], &uy[h], &uz[h]}, &rate[h], 1.225, 340.0};
    if (part == 1) {  // the flow conditions alone
      section_flow(model, flow, ws);
      benchmark::DoNotOptimize(ws.alpha_rad.data());
      benchmark::ClobberMemory();
      if (++k == kSteps) k = 0;
      continue;
    }
    if (part == 2) {  // the flow conditions and the L-B step alone
      section_flow(model, flow, ws);
      lb.step({ws.alpha_rad.data(), flow.pitch_rate_rad_s, ws.mach.data(), ws.speed_normal_m_s.data(),
               model.chord_m().data()},
              kDt,
              {ws.cn.data(), ws.cc.data(), ws.cm.data(), ws.cl.data(), ws.cd.data(), ws.cn_circulatory.data(),
               ws.cn_impulsive.data()});
      benchmark::DoNotOptimize(ws.cn.data());
      benchmark::ClobberMemory();
      if (++k == kSteps) k = 0;
      continue;
    }
    if (part != 4) {
      section_aero_loads(model, flow, kDt, lb, ws);
      dalembert_loads(model, {{&ax[h], &ay[h], &az[h]}, &tdd[h]}, ws);
      rotate_b_to_A(kN, R.data(), ws.df_b.in(), df_A.out());
      rotate_b_to_A(kN, R.data(), ws.dm_b.in(), dm_A.out());
    }
    if (part != 3) {
      mf.generalised_forces(df_A.in(), dm_A.in(), Q.data());
      blade_root_loads(kBlades, kElements, quad.weight_m.data(), r_A.in(), df_A.in(), dm_A.in(), root.data());
    }
    benchmark::DoNotOptimize(Q.data());
    benchmark::DoNotOptimize(root.data());
    benchmark::ClobberMemory();
    if (++k == kSteps) k = 0;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kN));
  state.counters["ns_per_element"] = benchmark::Counter(static_cast<double>(state.iterations()) * kN * 1e-9,
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// Args: L-B kernel (1 = AVX2, 0 = portable SSE2); part (0 = the whole stage, 1 = section_flow alone,
// 2 = section_flow + the LbBatch step alone, 3 = the stage up to the loads in A_i, 4 = the modal forcing
// and root loads alone).
BENCHMARK(BM_RotorLoadStage)->Args({1, 0})->Args({0, 0})->Args({1, 1})->Args({1, 2})->Args({1, 3})->Args({1, 4});

}  // namespace

BENCHMARK_MAIN();
