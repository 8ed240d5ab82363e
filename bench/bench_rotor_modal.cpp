// Benchmarks of the modal response (rotor/modal_response.hpp) and the elastic rates (rotor/elastic_rates.hpp)
// at the paper's reference size: 4 blades x 18 modes (6 flap, 6 lag, 6 torsion of the Bo105 blade), per frame.
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/rotor/elastic_rates.hpp"
#include "rotorsim/rotor/modal_response.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

namespace {

using namespace rotorsim::rotor;

const ModalResponseModel& reference_model() {
  static const ModalResponseModel m = [] {
    const auto desc =
        rotorsim::config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
    const rotorsim::blade::BladeModes modes = rotorsim::blade::ModalAnalysis(desc, 20).solve(44.4, 6);
    return make_modal_response_model(modes, ModalResponseOptions{});  // 4 blades, 6 + 6 + 6, 2 ms
  }();
  return m;
}

Eigen::MatrixXd loads(const ModalResponseModel& m, double phase) {
  Eigen::MatrixXd Q(m.n_modes(), m.n_blades);
  for (int b = 0; b < m.n_blades; ++b)
    for (int j = 0; j < m.n_modes(); ++j) Q(j, b) = 10.0 * std::sin(phase + 0.7 * b + 0.3 * j);
  return Q;
}

// One frame of the propagator: 72 modes advanced under FOH forcing.
void BM_AdvanceModes_4Blades18Modes(benchmark::State& state) {
  const ModalResponseModel& m = reference_model();
  ModalState s = make_modal_state(m);
  const Eigen::MatrixXd Q0 = loads(m, 0.0), Q1 = loads(m, 0.1);
  for (auto _ : state) {
    advance_modes(m, Q0, Q1, s);
    benchmark::DoNotOptimize(s.q.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_AdvanceModes_4Blades18Modes)->Unit(benchmark::kNanosecond);

// The default elastic rates: advance + modal accelerations from the modal equation.
void BM_AdvanceAndModalRates_4Blades18Modes(benchmark::State& state) {
  const ModalResponseModel& m = reference_model();
  ModalState s = make_modal_state(m);
  const Eigen::MatrixXd Q0 = loads(m, 0.0), Q1 = loads(m, 0.1);
  Eigen::MatrixXd qdd(m.n_modes(), m.n_blades);
  for (auto _ : state) {
    advance_modes(m, Q0, Q1, s);
    modal_acceleration(m, Q1, s, qdd);
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_AdvanceAndModalRates_4Blades18Modes)->Unit(benchmark::kNanosecond);

// The paper's scheme: advance + history push + eqs 75-76.
void BM_AdvanceAndStencilRates_4Blades18Modes(benchmark::State& state) {
  const ModalResponseModel& m = reference_model();
  ModalState s = make_modal_state(m);
  StencilHistory h = make_stencil_history(m);
  const Eigen::MatrixXd Q0 = loads(m, 0.0), Q1 = loads(m, 0.1);
  Eigen::MatrixXd sv(m.n_modes(), m.n_blades), sa(m.n_modes(), m.n_blades);
  for (auto _ : state) {
    advance_modes(m, Q0, Q1, s);
    push_sample(h, s.q);
    stencil_rates(h, m.dt_s, sv, sa);
    benchmark::DoNotOptimize(sa.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_AdvanceAndStencilRates_4Blades18Modes)->Unit(benchmark::kNanosecond);

// Set-up: the 18 transitions (not on the frame path).
void BM_BuildModel_18Modes(benchmark::State& state) {
  const ModalResponseModel& m = reference_model();
  for (auto _ : state) benchmark::DoNotOptimize(make_modal_response_model(m.modes, 4, 0.002));
}
BENCHMARK(BM_BuildModel_18Modes)->Unit(benchmark::kMicrosecond);

}  // namespace
BENCHMARK_MAIN();
