// Shared helpers of the aero tests: data paths and the harmonic pitch driver used by several tests.
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace rotorsim::aero::test {

inline std::string airfoil_path(const std::string& file) {
  return std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/" + file;
}

inline LbModel load_model(const std::string& lb_file, LbOptions opt = {}) {
  AirfoilData d = load_airfoil(airfoil_path(lb_file));
  return LbModel(std::move(d.table), std::move(d.params), opt);
}

inline LbModel flat_plate_model(IndicialForm form, LbMode mode) {
  AirfoilData d = flat_plate_airfoil(form);
  return LbModel(std::move(d.table), std::move(d.params), LbOptions{mode, true});
}

// Harmonic pitch about the quarter chord, alpha = mean + amp sin(omega t), sampled at step ends.
struct PitchRun {
  std::vector<double> t, alpha, cn, cc, cm, cl, cd;
};

inline PitchRun run_pitch(const LbModel& m, double mean_rad, double amp_rad, double k, double mach, double speed,
                          double chord, double dt, int cycles, bool pitching = true) {
  const double omega = 2.0 * k * speed / chord;
  const double period = math::kTwoPi / omega;
  const long n = std::lround(cycles * period / dt);
  LbInput in{mean_rad, pitching ? amp_rad * omega : 0.0, mach, speed, chord, dt};
  LbState s = lb_steady_state(m, in);
  PitchRun r;
  for (long i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) * dt;
    in.alpha_rad = mean_rad + amp_rad * std::sin(omega * t);
    in.pitch_rate_rad_s = pitching ? amp_rad * omega * std::cos(omega * t) : 0.0;
    const LbOutput o = lb_step(m, s, in);
    r.t.push_back(t);
    r.alpha.push_back(in.alpha_rad);
    r.cn.push_back(o.cn);
    r.cc.push_back(o.cc);
    r.cm.push_back(o.cm);
    r.cl.push_back(o.cl);
    r.cd.push_back(o.cd);
  }
  return r;
}

}  // namespace rotorsim::aero::test
