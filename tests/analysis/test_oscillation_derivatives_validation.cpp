// Derivatives by forced oscillation (analysis/oscillation_derivatives.hpp; its fit: test_fundamental_fit.cpp).
//  Validation (Bo105 of config/bo105.yaml at Table 1's condition, 80 kt, 914 m, 33 states, fuselage off): at a low
//  frequency (0.25 rad/s) the in-phase parts are a second method for the quasi-static derivatives of derivatives.hpp (the 19 of
//  Table 1 within 2 %); at 2 and 4 rad/s, the band of the identification's manoeuvres, they are printed beside Table 1
//  (docs/derivs_cli.md, "Forced oscillation"). Not guarded: the sign of the body acceleration told to the rotor (its
//  effect, the flapping's response to the hub's angular acceleration once the blades' rigid share is out, is below
//  what the lag check resolves: a mutation reversing it passed, tools/mutate 2026-12-18).
#include "rotorsim/analysis/oscillation_derivatives.hpp"

#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/derivatives.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace rotorsim::analysis {
namespace {

struct Bo105 {
  std::unique_ptr<aircraft::AircraftModel> model;
  AircraftTrimResult trim;
  std::unique_ptr<aircraft::AircraftState> state;
};

Bo105 trimmed_bo105() {
  config::AircraftSwitches s;
  s.fuselage = "off";
  s.wake_distortion = true;
  s.inflow_states = 33;
  s.n_elements = 20;
  s.modes_per_dof = std::array<int, 3>{6, 6, 6};
  config::AircraftConfig cfg = config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml");
  cfg.environment.altitude_m = 914.0;
  aircraft::AircraftOptions o = config::build_aircraft_options(cfg, s).options;
  o.main_rotor.dt_s = 2.0 * math::kPi / (71.0 * o.main_rotor.omega_rad_s);  // as rotorsim derivs
  o.main_rotor.peters_he.skew_refresh_tolerance = 0.0;
  Bo105 b;
  b.model = std::make_unique<aircraft::AircraftModel>(o);
  FlightCondition c;
  c.airspeed_m_s = 80.0 * 0.514444;
  b.state = std::make_unique<aircraft::AircraftState>(aircraft::make_aircraft_state(*b.model, trim_body_state(c, 0, 0)));
  aircraft::AircraftWorkspace ws(*b.model);
  b.trim = trim_aircraft(*b.model, c, {}, {}, *b.state, ws);
  return b;
}

// Table 1's 19 derivatives: (row, column) of the stability (column < 6) or control (6 + control) matrices.
struct Entry {
  const char* name;
  int row, col;
};
constexpr Entry kTable1[19] = {{"Xu", 0, 0},        {"Yv", 1, 1},        {"Zw", 2, 2},        {"Mu", 4, 0},
                               {"Mw", 4, 2},        {"Lv", 3, 1},        {"Lw", 3, 2},        {"Mq", 4, 4},
                               {"Lp", 3, 3},        {"Mp", 4, 3},        {"Lq", 3, 4},        {"Nr", 5, 5},
                               {"Lr", 3, 5},        {"Np", 5, 3},        {"Z_theta0", 2, 6},  {"M_theta1s", 4, 7},
                               {"L_theta1c", 3, 8}, {"M_theta1c", 4, 8}, {"L_theta1s", 3, 7}};

double quasi_static(const FlightDerivatives& d, const Entry& e) {
  return e.col < 6 ? d.stability(e.row, e.col) : d.control(e.row, e.col - 6);
}
double in_phase(const OscillationDerivatives& d, const Entry& e) {
  return e.col < 6 ? d.stability_in_phase(e.row, e.col) : d.control_in_phase(e.row, e.col - 6);
}
double quadrature(const OscillationDerivatives& d, const Entry& e) {
  return e.col < 6 ? d.stability_quadrature(e.row, e.col) : d.control_quadrature(e.row, e.col - 6);
}

TEST(OscillationDerivativesValidation, AtALowFrequencyTheInPhasePartsAreTheQuasiStaticDerivativesAndTheirLagIsPrinted) {
  const Bo105 b = trimmed_bo105();
  DerivativeOptions qo;
  qo.threads = 2;
  const FlightDerivatives qs = aircraft_derivatives(*b.model, b.trim, *b.state, qo);
  OscillationOptions oo;
  oo.steps.threads = 2;
  // 0.25 rad/s: one cycle of 25 s. The in-phase part departs from the quasi-static derivative at second order in
  // the frequency (a lag tau: by (w tau)^2 / 2); M_u, whose quadrature holds the rotor's inertia (a load in u_dot),
  // came within 0.99 of its 2 % at 0.5 rad/s and within 0.3 here.
  oo.frequency_rad_s = 0.25;
  oo.integrate_cycles = 1;
  const OscillationDerivatives low = oscillation_derivatives(*b.model, b.trim, *b.state, oo);
  // 2 % of max(|value|, floor), the floor as in the quasi-static validation: 1e-3 of the largest entry of the row in
  // the same unit class (velocity, rate or control columns).
  const auto floor_of = [&qs](const Entry& e) {
    const double m = e.col < 3   ? qs.stability.row(e.row).head<3>().cwiseAbs().maxCoeff()
                     : e.col < 6 ? qs.stability.row(e.row).tail<3>().cwiseAbs().maxCoeff()
                                 : qs.control.row(e.row).cwiseAbs().maxCoeff();
    return 1e-3 * m;
  };
  double worst = 0.0;
  const char* worst_name = "";
  for (const Entry& e : kTable1) {
    const double a = quasi_static(qs, e), p = in_phase(low, e), tol = 0.02 * std::max(std::abs(a), floor_of(e));
    std::printf("forced oscillation at %.2f rad/s vs quasi-static, %s: in phase %.5g, quasi-static %.5g, difference %.2e "
                "(tol %.2e); quadrature %.4g\n",
                low.frequency_rad_s, e.name, p, a, p - a, tol, quadrature(low, e));
    EXPECT_LT(std::abs(p - a), tol) << e.name;
    if (std::abs(p - a) / tol > worst) worst = std::abs(p - a) / tol, worst_name = e.name;
  }
  std::printf("largest difference in units of its tolerance: %.3f (%s)\n", worst, worst_name);
  for (const double w : {2.0, 4.0}) {
    oo.frequency_rad_s = w;
    const OscillationDerivatives d = oscillation_derivatives(*b.model, b.trim, *b.state, oo);
    for (const Entry& e : kTable1) {
      const double p = in_phase(d, e), q = quadrature(d, e), a = quasi_static(qs, e);
      std::printf("forced oscillation at %.1f rad/s, %s: in phase %.5g (%.2f of the quasi-static %.5g), quadrature %.4g, "
                  "phase %.1f deg\n",
                  w, e.name, p, p / a, a, q, math::rad_to_deg(std::atan2(q, p)));
    }
    // The rotor's damping moments lag the body rate (the flapping's response lag): the quadrature has the sign
    // opposite to the in-phase part (a load D x(t - tau) with tau > 0), at both frequencies, for roll and pitch.
    for (const Entry& e : {kTable1[8], kTable1[7]}) {
      const double tau = std::atan(-quadrature(d, e) / in_phase(d, e)) / w;  // -Q/P = tan(w tau)
      std::printf("  %s lags the rate by %.1f ms at %.1f rad/s (centre-spring flapping lag 16/(gamma Omega) = 77 ms with the [H] Lock number 5.087 at "
                  "914 m)\n", e.name, 1e3 * tau, w);
      EXPECT_GT(tau, 0.0) << e.name;
      EXPECT_LT(tau, 0.2) << e.name;  // within 2.5 times the flapping lag: the rotor answers well inside the body modes
    }
  }
}

TEST(OscillationDerivatives, BadOptionsAreRefusedByName) {
  const Bo105 b = trimmed_bo105();
  OscillationOptions o;
  o.frequency_rad_s = 0.0;
  try {
    oscillation_derivatives(*b.model, b.trim, *b.state, o);
    ADD_FAILURE() << "a zero frequency was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frequency_rad_s"), std::string::npos) << e.what();
  }
  o = OscillationOptions{};
  o.integrate_cycles = 0;
  EXPECT_THROW(oscillation_derivatives(*b.model, b.trim, *b.state, o), InputError);
  o = OscillationOptions{};
  o.steps.control_step_pct = 60.0;  // out of the steps' own range
  EXPECT_THROW(oscillation_derivatives(*b.model, b.trim, *b.state, o), InputError);
}

}  // namespace
}  // namespace rotorsim::analysis
