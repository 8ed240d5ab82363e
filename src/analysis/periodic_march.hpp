// Internal to the analysis module: the march to a 1P-periodic state and the revolution averages, written once for
// the isolated rotor (rotor_march.cpp: one rotor_step per frame) and the aircraft at a frozen flight condition
// (aircraft_trim.cpp: one aircraft_loads_frame per frame). The criterion, the cubic sample at the revolution's
// exact azimuth and the trapezoidal window are documented in include/rotorsim/analysis/rotor_march.hpp.
#pragma once

#include "rotorsim/analysis/rotor_march.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rotorsim::analysis::detail {

using Coordinates = std::array<double, 8>;  // flap 0, 1c, 1s, d; lag 0, 1c, 1s, d

inline Coordinates coordinates(const rotor::RotorOutputs& o) {
  return {o.flap.collective, o.flap.cos1, o.flap.sin1, o.flap.differential,
          o.lag.collective,  o.lag.cos1,  o.lag.sin1,  o.lag.differential};
}

inline bool finite(const rotor::RotorOutputs& o) {
  bool ok = o.force_on_hub_O_N.allFinite() && o.moment_on_hub_O_N_m.allFinite() && std::isfinite(o.performance.thrust_N) &&
            std::isfinite(o.performance.torque_N_m) && std::isfinite(o.lambda_mean);
  for (const double c : coordinates(o)) ok = ok && std::isfinite(c);
  return ok;
}

// 4-point Lagrange interpolation at x in [1, 2) of values at the nodes 0, 1, 2, 3.
inline Coordinates lagrange(const Coordinates& f0, const Coordinates& f1, const Coordinates& f2, const Coordinates& f3,
                            double x) {
  const double l0 = -(x - 1.0) * (x - 2.0) * (x - 3.0) / 6.0, l1 = x * (x - 2.0) * (x - 3.0) / 2.0,
               l2 = -x * (x - 1.0) * (x - 3.0) / 2.0, l3 = x * (x - 1.0) * (x - 2.0) / 6.0;
  Coordinates r{};
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = l0 * f0[i] + l1 * f1[i] + l2 * f2[i] + l3 * f3[i];
  return r;
}

// The march of rotor_march.hpp over N frames per revolution. step() advances one frame and returns its outputs
// by value (it checks them and keeps whatever else it needs), rotor_of(out) their rotor outputs;
// window(weight, index of the frame, out) sees every frame of the averaging window with its trapezoidal weight.
// Fills r.revolutions, r.periodicity_error_rad, r.periodic, r.frames and r.averaging_frames (r.averages is the
// caller's).
template <class Step, class RotorOf, class Window>
void march_periodic(double N, const MarchOptions& opt, Step&& step, RotorOf&& rotor_of, Window&& window, MarchResult& r) {
  long n = 0;  // frames stepped so far = index of the next frame
  std::array<Coordinates, 4> ring{};  // coordinates of the last four frames, frame j at ring[j % 4]
  const auto advance = [&]() {
    auto out = step();
    ring[static_cast<std::size_t>(n % 4)] = coordinates(rotor_of(out));
    ++n;
    return out;
  };

  Coordinates previous{};
  int k = 0;
  for (;;) {
    const double s = static_cast<double>(k + 1) * N;  // end of revolution k + 1, in frames from the start
    const long last = static_cast<long>(std::floor(s)) + 2;
    while (n <= last) advance();
    const auto at = [&](long j) -> const Coordinates& { return ring[static_cast<std::size_t>(j % 4)]; };
    const Coordinates sample = lagrange(at(last - 3), at(last - 2), at(last - 1), at(last), s - static_cast<double>(last - 3));
    ++k;
    if (k >= 2) {
      double err = 0.0;
      for (std::size_t i = 0; i < sample.size(); ++i) err = std::max(err, std::abs(sample[i] - previous[i]));
      r.periodicity_error_rad = err;
      if (k >= opt.min_revolutions && err < opt.periodicity_tolerance_rad) {
        r.periodic = true;
        break;
      }
    }
    if (k >= opt.max_revolutions) break;
    previous = sample;
  }
  r.revolutions = k;

  // The averaging window: exactly K N frame intervals from the next frame, the trapezoidal integral of the
  // per-frame outputs (linear between frames) divided by K N (rotor_march.hpp). Weights, for L = floor(K N) and
  // phi = K N - L: 1/2 at frame 0, 1 at frames 1 .. L-1, 1/2 + phi - phi^2/2 at frame L and phi^2/2 at L + 1.
  const double span = opt.averaging_revolutions * N;
  const long L = static_cast<long>(std::floor(span));
  const double phi = span - static_cast<double>(L);
  const long frames_in_window = phi > 0.0 ? L + 2 : L + 1;
  const long start = n;
  for (long f = 0; f < frames_in_window; ++f) {
    const double w = (f == 0 ? 0.5 : f < L ? 1.0 : f == L ? 0.5 + phi - 0.5 * phi * phi : 0.5 * phi * phi) / span;
    const long index = n;
    const auto out = advance();
    window(w, index, out);
  }
  r.averaging_frames = static_cast<int>(n - start);
  r.frames = n;
}

// The rotor's share of one window frame, and the coefficients once the window is summed (rotor_march.hpp).
inline void accumulate(RevolutionAverages& a, double w, const rotor::RotorOutputs& out) {
  a.force_on_hub_O_N += w * out.force_on_hub_O_N;
  a.moment_on_hub_O_N_m += w * out.moment_on_hub_O_N_m;
  a.thrust_N += w * out.performance.thrust_N;
  a.torque_N_m += w * out.performance.torque_N_m;
  a.power_W += w * out.performance.power_W;
  a.flap.collective += w * out.flap.collective;
  a.flap.cos1 += w * out.flap.cos1;
  a.flap.sin1 += w * out.flap.sin1;
  a.flap.differential += w * out.flap.differential;
  a.lag.collective += w * out.lag.collective;
  a.lag.cos1 += w * out.lag.cos1;
  a.lag.sin1 += w * out.lag.sin1;
  a.lag.differential += w * out.lag.differential;
  a.lambda_mean += w * out.lambda_mean;
}

inline void finish(RevolutionAverages& a, const rotor::RotorOptions& o) {
  const double omega_R = o.omega_rad_s * o.radius_m;
  const double q_area = o.density_kg_m3 * math::kPi * o.radius_m * o.radius_m * omega_R * omega_R;
  a.thrust_coefficient = a.thrust_N / q_area;
  a.roll_moment_coefficient = -a.moment_on_hub_O_N_m.x() / (q_area * o.radius_m);
  a.pitch_moment_coefficient = a.moment_on_hub_O_N_m.y() / (q_area * o.radius_m);
}

}  // namespace rotorsim::analysis::detail
