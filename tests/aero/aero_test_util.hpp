// Shared helpers of the aero tests: data paths and the harmonic pitch driver used by several tests.
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace rotorsim::aero::test {

inline std::string airfoil_path(const std::string& file) {
  return std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/" + file;
}

inline LbModel load_model(const std::string& lb_file, LbOptions opt = {}) {
  AirfoilData d = config::load_airfoil(airfoil_path(lb_file));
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

// The dynamic-stall case of issue 5 (NACA 0012, alpha = 10 + 10 sin wt deg, k = 0.1, M = 0.3, 2 ms):
// extremes and loop integrals over the last of 4 cycles, and the static extremes over 0..20 deg.
struct StallLoop {
  double cn_max = -1e9, cm_min = 1e9, loop_cn = 0, loop_cm = 0, alpha_at_cn_max = 0, alpha_at_cm_min = 0;
  bool cm_min_on_downstroke = false;
  double st_cn_max = -1e9, st_cm_min = 1e9;
};

inline StallLoop naca0012_stall_loop() {
  constexpr double kChord = 0.27, kMach = 0.3, kSpeed = 0.3 * 340.29, kK = 0.1, kDt = 0.002;
  const LbModel m = load_model("naca0012_lb.yaml");
  const double mean = 10.0 * M_PI / 180.0, amp = 10.0 * M_PI / 180.0;
  const PitchRun r = run_pitch(m, mean, amp, kK, kMach, kSpeed, kChord, kDt, 4);
  const double omega = 2 * kK * kSpeed / kChord;
  const std::size_t per = static_cast<std::size_t>(std::lround(2 * M_PI / omega / kDt));
  StallLoop l;
  for (std::size_t i = r.t.size() - per; i < r.t.size(); ++i) {
    if (r.cn[i] > l.cn_max) l.cn_max = r.cn[i], l.alpha_at_cn_max = r.alpha[i];
    if (r.cm[i] < l.cm_min) {
      l.cm_min = r.cm[i], l.alpha_at_cm_min = r.alpha[i];
      l.cm_min_on_downstroke = r.alpha[i] < r.alpha[i - 1];
    }
    // Loop integrals (trapezoid): > 0 for a clockwise loop in the (alpha, coefficient) plane.
    const double da = r.alpha[i] - r.alpha[i - 1];
    l.loop_cn += 0.5 * (r.cn[i] + r.cn[i - 1]) * da;
    l.loop_cm += 0.5 * (r.cm[i] + r.cm[i - 1]) * da;
  }
  for (double a_deg = 0.0; a_deg <= 20.0; a_deg += 0.01) {
    const double a = a_deg * M_PI / 180.0;
    const auto st = m.table().lookup(a, kMach);
    l.st_cn_max = std::max(l.st_cn_max, st.cl * std::cos(a) + st.cd * std::sin(a));
    l.st_cm_min = std::min(l.st_cm_min, st.cm);
  }
  return l;
}

}  // namespace rotorsim::aero::test
