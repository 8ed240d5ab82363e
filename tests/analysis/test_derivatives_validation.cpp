// The stability and control derivatives of the Bo105 of config/bo105.yaml (issue 16 item 1) at the paper's Table 1
// condition: straight and level at 80 kt (41.16 m/s, mu = 0.1888), ISA 914 m, built by config::build_aircraft_options
// with EXPLICIT switches (33 Peters-He states, wake distortion on, 20 elements, 6 modes per DOF; fuselage off, direct
// or neumann) at 71 frames per revolution, as rotorsim derivs builds it.
//  a. halving every perturbation step changes no derivative by more than 2 % (the criterion), each printed;
//     near-zero derivatives are held to 2 % of a floor (below); and the A from the derivatives plus the closed-form
//     rigid-body kinematics equals the A from the aircraft's own accelerations (a second method) to round-off;
//  b. Table 1 of the paper (tests/data/table1_bo105.csv) beside ours without and with the fuselage interaction
//     (direct, as the paper, and neumann): the signs against the identification majority and the count inside the
//     AFDD-DLR-NAE range, printed (NOT MET where the goal is missed); the fuselage-interaction bands
//     printed, the one we assert being the damping and control derivatives' change under 3 % (the paper's own
//     finding: 0.5 % and below 1 %, Table 1). The signs and the range count are the goals we do not all
//     meet: printed with NOT MET, not asserted.
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/derivatives.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace rotorsim::analysis {
namespace {

constexpr double kKnot = 0.514444;  // m/s
const std::string kBo105 = std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml";

struct Bo105 {
  std::unique_ptr<aircraft::AircraftModel> model;
  AircraftTrimResult trim;
  std::unique_ptr<aircraft::AircraftState> state;
  double trim_s = 0;
};

Bo105 trimmed(const std::string& fuselage) {
  config::AircraftSwitches s;
  s.fuselage = fuselage;
  s.wake_distortion = true;
  s.inflow_states = 33;
  s.n_elements = 20;
  s.modes_per_dof = std::array<int, 3>{6, 6, 6};
  config::AircraftConfig cfg = config::load_aircraft_config(kBo105);
  cfg.environment.altitude_m = 914.0;
  aircraft::AircraftOptions o = config::build_aircraft_options(cfg, s).options;
  o.main_rotor.dt_s = 2.0 * math::kPi / (71.0 * o.main_rotor.omega_rad_s);
  o.main_rotor.peters_he.skew_refresh_tolerance = 0.0;  // as rotorsim derivs (analysis/derivatives.hpp says why)
  Bo105 b;
  b.model = std::make_unique<aircraft::AircraftModel>(o);
  FlightCondition c;
  c.airspeed_m_s = 80.0 * kKnot;
  b.state = std::make_unique<aircraft::AircraftState>(aircraft::make_aircraft_state(*b.model, trim_body_state(c, 0, 0)));
  aircraft::AircraftWorkspace ws(*b.model);
  const auto t0 = std::chrono::steady_clock::now();
  b.trim = trim_aircraft(*b.model, c, {}, {}, *b.state, ws);
  b.trim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

FlightDerivatives derivs(const Bo105& b, double scale, double* seconds) {
  DerivativeOptions o;
  o.velocity_step_m_s *= scale;
  o.vertical_velocity_step_m_s *= scale;
  o.rate_step_rad_s *= scale;
  o.control_step_pct *= scale;
  const auto t0 = std::chrono::steady_clock::now();
  FlightDerivatives d = aircraft_derivatives(*b.model, b.trim, *b.state, o);
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

// The named derivatives as Table 1 names them; the control senses as rotorsim derivs (config/bo105.yaml: longitudinal
// 100 % = theta1s -11 deg, nose down: theta1s's sense is -%; lateral 100 % = right stick: theta1c's sense +%).
std::map<std::string, double> named(const FlightDerivatives& d) {
  static const char* rows = "XYZLMN";
  static const char* cols[6] = {"u", "v", "w", "p", "q", "r"};
  static const char* ctl[4] = {"theta0", "theta1s", "theta1c", "theta0tr"};
  const double sense[4] = {1.0, -1.0, 1.0, 1.0};
  std::map<std::string, double> m;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) m[std::string(1, rows[i]) + cols[j]] = d.stability(i, j);
    for (int k = 0; k < 4; ++k) m[std::string(1, rows[i]) + "_" + ctl[k]] = sense[k] * d.control(i, k);
  }
  return m;
}

TEST(DerivativesValidation, HalvingTheStepsChangesNoDerivativeByMoreThanTwoPercent) {
  const Bo105 b = trimmed("off");
  double s1 = 0, s2 = 0;
  const FlightDerivatives full = derivs(b, 1.0, &s1), half = derivs(b, 0.5, &s2);
  std::printf("Bo105 80 kt 914 m, 33 states, fuselage off: trim %.2f s; derivatives %.2f s (%ld frames, periodicity <= "
              "%.1e rad) and %.2f s at half the steps (u, v %.2g m/s, w %.2g m/s, p q r %.2g rad/s, controls %.2g %%)\n",
              b.trim_s, s1, full.frames, full.max_periodicity_error_rad, s2, full.steps[0], full.steps[2], full.steps[3],
              full.steps[6]);
  ASSERT_TRUE(full.all_periodic && half.all_periodic);
  // Each derivative: |change| <= 2 % of max(|value|, floor), the floor 1e-3 of the largest entry of its row in the
  // same unit class (velocity, rate or control columns): a derivative a thousand times below its row's largest is
  // zero for the linear model, and its relative change is the march's scatter over a near-zero number (e.g. Y_u =
  // 2.3e-4 beside Y_r = -1.28).
  int over_relative = 0, failures = 0;
  double worst = 0.0;
  const auto check = [&](const std::string& name, double a, double h, double row_max) {
    const double floor = 1e-3 * row_max, ref = std::max(std::abs(a), floor);
    const double rel = a != 0.0 ? (h - a) / a : 0.0, crit = std::abs(h - a) / ref;
    worst = std::max(worst, crit);
    const bool near_zero = std::abs(a) < floor;
    if (std::abs(rel) > 0.02) ++over_relative;
    const bool ok = crit <= 0.02;
    failures += !ok;
    std::printf("  %-11s %13.6g %13.6g  change %8.3f %%%s%s\n", name.c_str(), a, h, 100.0 * rel,
                near_zero ? "  (near zero: against the floor)" : "", ok ? "" : "  > 2 %");
    EXPECT_TRUE(ok) << name;
  };
  static const char* rows[6] = {"X", "Y", "Z", "L", "M", "N"};
  static const char* cols[6] = {"u", "v", "w", "p", "q", "r"};
  static const char* ctl[4] = {"collective", "longitudinal", "lateral", "pedal"};
  for (int i = 0; i < 6; ++i) {
    const double vmax = full.stability.row(i).head<3>().cwiseAbs().maxCoeff();
    const double rmax = full.stability.row(i).tail<3>().cwiseAbs().maxCoeff();
    const double cmax = full.control.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < 6; ++j)
      check(std::string(rows[i]) + cols[j], full.stability(i, j), half.stability(i, j), j < 3 ? vmax : rmax);
    for (int k = 0; k < 4; ++k) check(std::string(rows[i]) + "_" + ctl[k], full.control(i, k), half.control(i, k), cmax);
  }
  std::printf("halving the steps: worst change %.3f %% of max(|value|, floor) (tolerance 2 %%, the issue's); %d of 60 "
              "derivatives change by more than 2 %% of their own value (near zero), %d fail\n", 100.0 * worst,
              over_relative, failures);
  // A from the loads' derivatives + the closed-form kinematics against A from the aircraft's accelerations.
  const double e = (full.A_check - full.A).cwiseAbs().maxCoeff(), scale = full.A.cwiseAbs().maxCoeff();
  std::printf("A (derivatives + closed-form kinematics) against A (the accelerations' own differences): max difference "
              "%.3e, %.1e of max |A| = %.3f (tolerance 1e-9 of it: the rates are linear in the loads at a frozen state)\n",
              e, e / scale, scale);
  EXPECT_LT(e, 1e-9 * scale);
  for (const FlightMode& m : full.modes)
    std::printf("  mode %-28s %9.4f %+9.4fi  wn %7.4f rad/s  zeta %7.4f  t_half %7.3f s  t_double %7.3f s  (%s)\n",
                m.name.c_str(), m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_frequency_rad_s, m.damping_ratio,
                m.time_to_half_s, m.time_to_double_s, m.dominant.c_str());
}

struct PaperRow {
  std::string name, unit;
  double id[3];  // AFDD, DLR, NAE (NAN: not identified)
  double nf, wf, rel;
};

std::vector<PaperRow> table1() {
  std::ifstream in(std::string(ROTORSIM_SOURCE_DIR) + "/tests/data/table1_bo105.csv");
  std::vector<PaperRow> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    const auto num = [&](std::size_t k) { return k < c.size() && !c[k].empty() ? std::stod(c[k]) : NAN; };
    rows.push_back({c[0], c[1], {num(2), num(4), num(6)}, num(8), num(9), num(10)});
  }
  return rows;
}

TEST(DerivativesValidation, Table1BesideOursWithoutAndWithFuselageInteraction) {
  const std::vector<PaperRow> t = table1();
  ASSERT_EQ(t.size(), 19u);
  double s = 0;
  const Bo105 off = trimmed("off");
  const auto nf = named(derivs(off, 1.0, &s));
  std::printf("fuselage off: trim %.2f s, derivatives %.2f s\n", off.trim_s, s);
  for (const std::string method : {"direct", "neumann"}) {
    const Bo105 with = trimmed(method);
    const auto wf = named(derivs(with, 1.0, &s));
    std::printf("\nfuselage %s: trim %.2f s, derivatives %.2f s. Table 1 (paper) beside ours; rel = (wf - nf) / nf\n",
                method.c_str(), with.trim_s, s);
    std::printf("  %-10s %-12s %9s %9s %8s | %9s %9s %8s | %8s %8s %8s  sign  in range\n", "deriv", "unit", "ours_nf",
                "ours_wf", "rel_%", "paper_nf", "paper_wf", "rel_%", "AFDD", "DLR", "NAE");
    int sign_nf = 0, sign_wf = 0, in_nf = 0, in_wf = 0;
    for (const PaperRow& r : t) {
      const double a = nf.at(r.name), b = wf.at(r.name);
      double lo = INFINITY, hi = -INFINITY;
      int pos = 0, neg = 0;
      for (double v : r.id)
        if (std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          (v > 0 ? pos : neg)++;
        }
      // The identification majority's sign (M_theta1c: DLR -, NAE +, AFDD none: a tie, no sign to meet).
      const int maj = pos > neg ? 1 : neg > pos ? -1 : 0;
      const auto sign_ok = [&](double v) { return maj == 0 || (v > 0) == (maj > 0); };
      const auto inside = [&](double v) { return v >= lo && v <= hi; };
      sign_nf += sign_ok(a);
      sign_wf += sign_ok(b);
      in_nf += inside(a);
      in_wf += inside(b);
      std::printf("  %-10s %-12s %9.4f %9.4f %8.2f | %9.4f %9.4f %8.3f | %8.4f %8.4f %8.4f  %s/%s  %s/%s\n", r.name.c_str(),
                  r.unit.c_str(), a, b, 100.0 * (b - a) / a, r.nf, r.wf, r.rel, r.id[0], r.id[1], r.id[2],
                  sign_ok(a) ? "ok" : "NO", sign_ok(b) ? "ok" : "NO", inside(a) ? "in" : "-", inside(b) ? "in" : "-");
    }
    std::printf("  signs of the identification majority: %d/19 nf, %d/19 wf (issue: all 19%s); inside the AFDD-DLR-NAE range: "
                "%d/19 nf, %d/19 wf (paper 8 nf, 7 wf; issue goal >= 12%s)\n", sign_nf, sign_wf,
                sign_nf == 19 && sign_wf == 19 ? ", met" : ": NOT MET", in_nf, in_wf,
                std::min(in_nf, in_wf) >= 12 ? ", met" : ": NOT MET");
    // The fuselage-interaction bands (Table 1's Rel. dev. column), printed.
    const auto rel = [&](const std::string& n) { return (wf.at(n) - nf.at(n)) / nf.at(n); };
    const double mu_factor = wf.at("Mu") / nf.at("Mu");
    std::printf("  M_u with / without interaction: %.3f (issue: a factor >= 2%s)\n", mu_factor,
                mu_factor >= 2.0 ? ", met" : ": NOT MET");
    for (const char* n : {"Lq", "Lr", "Mw", "Lw", "Lv"}) {
      const double change = std::abs(std::abs(wf.at(n)) - std::abs(nf.at(n))) / std::abs(nf.at(n));
      std::printf("  |%s| changes by %.2f %% (issue: 5-20 %%%s)\n", n, 100.0 * change,
                  change >= 0.05 && change <= 0.20 ? ", met" : ": NOT MET");
    }
    // Asserted: the damping and control derivatives move by under 3 % (the band; the paper's Table 1 has
    // 0.16-0.54 % for the damping and below 1 % for the controls: the fuselage's flow barely changes the rotor's
    // response to its own rates and controls).
    for (const char* n : {"Mq", "Lp", "Nr", "Z_theta0", "M_theta1s", "L_theta1c", "M_theta1c", "L_theta1s"}) {
      std::printf("  %-9s change %7.3f %% (asserted < 3 %%)\n", n, 100.0 * rel(n));
      EXPECT_LT(std::abs(rel(n)), 0.03) << method << " " << n;
    }
  }
}

}  // namespace
}  // namespace rotorsim::analysis
