// The march to a 1P-periodic state and the revolution averages (analysis/rotor_march.hpp).
#include "rotorsim/analysis/rotor_march.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace rotorsim::analysis {
namespace {

using Coordinates = std::array<double, 8>;  // flap 0, 1c, 1s, d; lag 0, 1c, 1s, d

Coordinates coordinates(const rotor::RotorOutputs& o) {
  return {o.flap.collective, o.flap.cos1, o.flap.sin1, o.flap.differential,
          o.lag.collective,  o.lag.cos1,  o.lag.sin1,  o.lag.differential};
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool finite(const rotor::RotorOutputs& o) {
  bool ok = o.force_on_hub_O_N.allFinite() && o.moment_on_hub_O_N_m.allFinite() && std::isfinite(o.performance.thrust_N) &&
            std::isfinite(o.performance.torque_N_m) && std::isfinite(o.lambda_mean);
  for (const double c : coordinates(o)) ok = ok && std::isfinite(c);
  return ok;
}

void require_finite_inputs(const rotor::RotorInputs& in) {
  const auto need = [](bool ok, const char* field) {
    if (!ok) throw InputError(std::string("rotor march: inputs.") + field + ": expected finite values");
  };
  need(std::isfinite(in.theta0_rad), "theta0_rad");
  need(std::isfinite(in.theta1c_rad), "theta1c_rad");
  need(std::isfinite(in.theta1s_rad), "theta1s_rad");
  need(in.wind_body_m_s.allFinite(), "wind_body_m_s");
  need(in.body.uvw_body_m_s.allFinite() && in.body.uvw_dot_body_m_s2.allFinite() && in.body.pqr_body_rad_s.allFinite() &&
           in.body.pqr_dot_body_rad_s2.allFinite(),
       "body");
}

// 4-point Lagrange interpolation at x in [1, 2) of values at the nodes 0, 1, 2, 3.
Coordinates lagrange(const Coordinates& f0, const Coordinates& f1, const Coordinates& f2, const Coordinates& f3,
                     double x) {
  const double l0 = -(x - 1.0) * (x - 2.0) * (x - 3.0) / 6.0, l1 = x * (x - 2.0) * (x - 3.0) / 2.0,
               l2 = -x * (x - 1.0) * (x - 3.0) / 2.0, l3 = x * (x - 1.0) * (x - 2.0) / 6.0;
  Coordinates r{};
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = l0 * f0[i] + l1 * f1[i] + l2 * f2[i] + l3 * f3[i];
  return r;
}

}  // namespace

void check_march_options(const MarchOptions& o) {
  const auto need = [](bool ok, const std::string& field, double value, const std::string& range) {
    if (!ok) throw InputError("rotor march options: " + field + ": expected " + range + ", got " + number(value));
  };
  need(o.min_revolutions >= 2, "min_revolutions", o.min_revolutions, "an integer >= 2");
  need(o.max_revolutions >= o.min_revolutions && o.max_revolutions <= 100000, "max_revolutions", o.max_revolutions,
       "an integer in [min_revolutions, 100000]");
  need(std::isfinite(o.periodicity_tolerance_rad) && o.periodicity_tolerance_rad > 0.0, "periodicity_tolerance_rad",
       o.periodicity_tolerance_rad, "a finite angle > 0 (rad)");
  need(o.averaging_revolutions >= 1 && o.averaging_revolutions <= 1000, "averaging_revolutions",
       o.averaging_revolutions, "an integer in [1, 1000]");
}

double frames_per_revolution(const rotor::RotorModel& model) {
  return 2.0 * math::kPi / (model.options().omega_rad_s * model.options().dt_s);
}

MarchResult march_to_periodic(const rotor::RotorModel& m, const rotor::RotorInputs& in, const MarchOptions& opt,
                              rotor::RotorState& st, rotor::RotorWorkspace& ws, FrameObserver* observer) {
  check_march_options(opt);
  require_finite_inputs(in);
  const double dt = m.options().dt_s, N = frames_per_revolution(m);
  if (!(N >= 8.0))
    throw InputError("rotor march: frames per revolution 2 pi / (Omega dt) = " + number(N) +
                     ": expected >= 8 (the periodicity sample interpolates over 4 frames)");
  MarchResult r;
  long n = 0;  // frames stepped so far = index of the next frame
  std::array<Coordinates, 4> ring{};  // coordinates of the last four frames, frame j at ring[j % 4]
  const auto step = [&]() -> rotor::RotorOutputs {
    const rotor::RotorOutputs out = rotor::rotor_step(m, in, dt, st, ws);
    if (!finite(out))
      throw DivergenceError("rotor march: the rotor's loads or flap/lag coordinates are not finite at frame " +
                            std::to_string(n) + " (t = " + number(static_cast<double>(n) * dt) + " s)");
    ring[static_cast<std::size_t>(n % 4)] = coordinates(out);
    ++n;
    return out;
  };

  Coordinates previous{};
  int k = 0;
  for (;;) {
    const double s = static_cast<double>(k + 1) * N;  // end of revolution k + 1, in frames from the start
    const long last = static_cast<long>(std::floor(s)) + 2;
    while (n <= last) step();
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
  const long window = phi > 0.0 ? L + 2 : L + 1;
  RevolutionAverages& a = r.averages;
  const long start = n;
  for (long f = 0; f < window; ++f) {
    const double w = (f == 0 ? 0.5 : f < L ? 1.0 : f == L ? 0.5 + phi - 0.5 * phi * phi : 0.5 * phi * phi) / span;
    const double t_s = static_cast<double>(n) * dt;
    const rotor::RotorOutputs out = step();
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
    if (observer != nullptr) {
      observer->frame_weight = w;
      observer->frame(t_s, st, ws, out);
    }
  }
  const rotor::RotorOptions& o = m.options();
  const double omega_R = o.omega_rad_s * o.radius_m;
  const double q_area = o.density_kg_m3 * math::kPi * o.radius_m * o.radius_m * omega_R * omega_R;
  a.thrust_coefficient = a.thrust_N / q_area;
  a.roll_moment_coefficient = -a.moment_on_hub_O_N_m.x() / (q_area * o.radius_m);
  a.pitch_moment_coefficient = a.moment_on_hub_O_N_m.y() / (q_area * o.radius_m);
  r.averaging_frames = static_cast<int>(n - start);
  r.frames = n;
  return r;
}

}  // namespace rotorsim::analysis
