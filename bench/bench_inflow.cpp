// Benchmarks of the Peters–He inflow frame (forcing + state update + inflow at every element) and of the
// L(X) refresh, 4 blades x 20 elements; targets in docs/performance.md (62 states <= 5 us, 96 <= 10 us).
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/math/units.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace rotorsim::inflow;

PetersHeOptions options(int m, int p, bool distortion, double tolerance = 1e-3) {
  PetersHeOptions o;
  o.skew_refresh_tolerance = tolerance;
  o.max_harmonic = m;
  o.max_power = p;
  o.n_blades = 4;
  o.radius_m = 4.91;
  for (int k = 0; k < 20; ++k) {  // 20 equal elements from 0.2 R to the tip
    o.element_width_rbar.push_back(0.04);
    o.element_rbar.push_back(0.2 + 0.04 * (k + 0.5));
  }
  o.distortion.enabled = distortion;
  o.distortion.curvature_gain_constant = 1.5;
  o.distortion.tau_x_coefficient = o.distortion.tau_s_coefficient = o.distortion.tau_r_coefficient = 0.679;
  return o;
}

void frame(benchmark::State& st, int m, int p, bool distortion, double mu, double tolerance = 1e-3) {
  const PetersHeModel model = make_peters_he_model(options(m, p, distortion, tolerance));
  PetersHeWorkspace ws(model);
  PetersHeState s = make_state(model);
  s.lambda_m = 0.05;
  InflowInputs in;
  in.omega_rad_s = 44.4;
  in.mu = mu;
  in.lambda_f = 0.01;
  in.pitch_rate_bar = distortion ? 0.004 : 0.0;
  Eigen::MatrixXd lift(20, 4), out(20, 4);
  Eigen::VectorXd az(4);
  for (int q = 0; q < 4; ++q) az(q) = q * rotorsim::math::kTwoPi / 4;
  for (int q = 0; q < 4; ++q)
    for (int k = 0; k < 20; ++k) lift(k, q) = 3000.0 * model.element_rbar(k) * (1.0 + 0.2 * std::sin(az(q)));
  // Settle so that X no longer moves: the timed frames are the steady per-frame cost (no L refresh).
  for (int n = 0; n < 3000; ++n) step(model, in, lift, az, 0.002, s, ws);
  int refreshed = 0;
  for (auto _ : st) {
    az.array() += 0.0888;
    refreshed += step(model, in, lift, az, 0.002, s, ws).refreshed;
    inflow_at_elements(model, s, az, out, ws);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["states"] = model.set.total();
  st.counters["refresh_per_frame"] = benchmark::Counter(refreshed, benchmark::Counter::kAvgIterations);
}

void refresh(benchmark::State& st, int m, int p) {
  const PetersHeModel model = make_peters_he_model(options(m, p, false));
  PetersHeWorkspace ws(model);
  double x = 0.3;
  for (auto _ : st) {
    x = (x > 0.9) ? 0.3 : x + 0.01;
    refresh_gain(model, x, ws);
    benchmark::DoNotOptimize(ws.inv_c.data());
  }
  st.counters["states"] = model.set.total();
}

// Config default skew tolerance 5e-3 (config/bo105.yaml); hover has no X motion, so no refresh at all.
BENCHMARK_CAPTURE(frame, states15_mu02, 4, 4, false, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states33_mu02, 4, 8, false, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states47_mu02, 6, 9, false, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states62_hover, 8, 10, false, 0.0, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states62_mu02, 8, 10, false, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states62_mu02_distortion, 8, 10, true, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states62_mu02_tol1e3, 8, 10, false, 0.2, 1e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states96_hover, 8, 14, false, 0.0, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states96_mu02, 8, 14, false, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame, states96_mu02_distortion, 8, 14, true, 0.2, 5e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(refresh, states62, 8, 10)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(refresh, states96, 8, 14)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
