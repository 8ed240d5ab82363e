// Benchmarks of the rotor module: the blade-element kinematics (eqs 54-74) of 4 blades x 20 elements,
// as the rotor step calls them each frame (hub once, each blade once, each element once), and one
// element alone. Budget: the whole rotor step must fit 25 us for 80 elements.
#include "rotorsim/rotor/element_kinematics.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

namespace {

using namespace rotorsim::rotor;

struct Rotor {
  static constexpr int kBlades = 4, kElements = 20;
  HubModel hub = make_hub_model({Eigen::Vector3d(-0.0163, 0.0, -1.48), 0.0524, 0.0, Rotation::CounterClockwiseFromAbove});
  BladeRootModel root = make_blade_root_model({0.3, 0.0436, 0.0});
  std::array<ElementStation, kElements> stations;
  std::array<ElementDeflection, kBlades * kElements> deflections;
  std::array<ElementKinematics, kBlades * kElements> out;
  BodyMotion body;
  Rotor() {
    for (int j = 0; j < kElements; ++j) {
      const double r = 0.3 + 4.61 * (j + 0.5) / kElements;
      stations[j] = make_element_station(r, 0.3, 0.0, -0.14 * (r / 4.91 - 0.75));
    }
    for (int i = 0; i < kBlades * kElements; ++i) {
      const double x = (i % kElements + 0.5) / kElements;
      deflections[i] = {0.2 * x * x, 1.5 * x, -20.0 * x, 0.03 * x, -0.2 * x, 5.0 * x, 0.01 * x, 0.3, -8.0};
    }
    body.uvw_body_m_s = {60.0, 1.0, 2.0};
    body.uvw_dot_body_m_s2 = {0.3, -0.1, 0.2};
    body.pqr_body_rad_s = {0.05, -0.02, 0.03};
    body.pqr_dot_body_rad_s2 = {0.1, 0.05, -0.02};
  }
  void step(double psi0) {
    const HubMotion h = hub_motion(hub, body);  // eqs 54-56
    for (int i = 0; i < kBlades; ++i) {
      const double psi = psi0 + 2.0 * M_PI * i / kBlades;
      const double c = std::cos(psi), s = std::sin(psi);
      const BladeFrame f = blade_frame(h, root, {psi, 44.4, 0.0, 0.15, 0.03 * c - 0.05 * s,
                                                 44.4 * (-0.03 * s - 0.05 * c), 0.0});  // eqs 57-59
      for (int j = 0; j < kElements; ++j)
        element_kinematics(f, stations[j], deflections[kElements * i + j], out[kElements * i + j]);  // eqs 60-74
    }
  }
};

void BM_KinematicsFourBladesTwentyElements(benchmark::State& state) {
  Rotor rotor;
  double psi = 0.0;
  for (auto _ : state) {
    rotor.step(psi);
    benchmark::DoNotOptimize(rotor.out.data());
    benchmark::ClobberMemory();
    psi += 0.0888;  // one 2 ms frame at 44.4 rad/s
  }
  state.SetItemsProcessed(state.iterations() * Rotor::kBlades * Rotor::kElements);
  state.counters["ns_per_element"] = benchmark::Counter(static_cast<double>(Rotor::kBlades * Rotor::kElements),
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
}
BENCHMARK(BM_KinematicsFourBladesTwentyElements)->Unit(benchmark::kMicrosecond);

void BM_KinematicsOneElement(benchmark::State& state) {
  Rotor rotor;
  const BladeFrame f = blade_frame(hub_motion(rotor.hub, rotor.body), rotor.root, {0.3, 44.4, 0.0, 0.15, 0.02, 1.0, 0.0});
  ElementKinematics k;
  int j = 0;
  for (auto _ : state) {
    element_kinematics(f, rotor.stations[j], rotor.deflections[j], k);
    benchmark::DoNotOptimize(k);
    j = (j + 1) % Rotor::kElements;
  }
}
BENCHMARK(BM_KinematicsOneElement)->Unit(benchmark::kNanosecond);

}  // namespace
BENCHMARK_MAIN();
