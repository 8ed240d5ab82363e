// The march to a 1P-periodic state and the revolution averages (analysis/rotor_march.hpp).
#include "rotorsim/analysis/rotor_march.hpp"

#include "periodic_march.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace rotorsim::analysis {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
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
  long n = 0;  // frames stepped so far
  const auto step = [&]() -> rotor::RotorOutputs {
    const rotor::RotorOutputs out = rotor::rotor_step(m, in, dt, st, ws);
    if (!detail::finite(out))
      throw DivergenceError("rotor march: the rotor's loads or flap/lag coordinates are not finite at frame " +
                            std::to_string(n) + " (t = " + number(static_cast<double>(n) * dt) + " s)");
    ++n;
    return out;
  };
  const auto rotor_of = [](const rotor::RotorOutputs& out) -> const rotor::RotorOutputs& { return out; };
  const auto window = [&](double w, long index, const rotor::RotorOutputs& out) {
    detail::accumulate(r.averages, w, out);
    if (observer != nullptr) {
      observer->frame_weight = w;
      observer->frame(static_cast<double>(index) * dt, st, ws, out);
    }
  };
  detail::march_periodic(N, opt, step, rotor_of, window, r);
  detail::finish(r.averages, m.options());
  return r;
}

}  // namespace rotorsim::analysis
