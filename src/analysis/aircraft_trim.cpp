// The free-flight trim of the aircraft (analysis/aircraft_trim.hpp).
#include "rotorsim/analysis/aircraft_trim.hpp"

#include "kinsol_newton.hpp"
#include "periodic_march.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

namespace rotorsim::analysis {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

std::string number(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

std::string deg(double rad) { return number(math::rad_to_deg(rad), 5) + " deg"; }

void check_condition(const FlightCondition& c) {
  const auto need = [](bool ok, const std::string& field, double value, const std::string& range) {
    if (!ok) throw InputError("aircraft trim: condition." + field + ": expected " + range + ", got " + number(value));
  };
  need(std::isfinite(c.airspeed_m_s) && c.airspeed_m_s >= 0.0, "airspeed_m_s", c.airspeed_m_s, "a finite speed >= 0");
  need(std::isfinite(c.flight_path_rad) && std::abs(c.flight_path_rad) < 0.5 * math::kPi, "flight_path_rad",
       c.flight_path_rad, "a finite angle, |gamma| < 90 deg");
  need(std::isfinite(c.sideslip_rad) && std::abs(c.sideslip_rad) < 0.5 * math::kPi, "sideslip_rad", c.sideslip_rad,
       "a finite angle, |beta| < 90 deg");
  need(std::isfinite(c.turn_rate_rad_s), "turn_rate_rad_s", c.turn_rate_rad_s, "a finite rate (rad/s)");
}

// Unknowns in KINSOL's order: collective, longitudinal, lateral, pedal (% of travel), Theta, Phi (rad).
AircraftTrimPoint point_from(const Eigen::VectorXd& u) { return {{u(0), u(1), u(2), u(3)}, u(4), u(5)}; }
Eigen::VectorXd vector_from(const AircraftTrimPoint& p) {
  Eigen::VectorXd u(6);
  u << p.controls.collective_pct, p.controls.longitudinal_pct, p.controls.lateral_pct, p.controls.pedal_pct, p.pitch_rad,
      p.roll_rad;
  return u;
}

const char* const kControlNames[4] = {"collective", "longitudinal cyclic", "lateral cyclic", "pedal"};

double angular_reference(const aircraft::AircraftModel& m, const AircraftTrimOptions& o) {
  return o.angular_reference_rad_s2 > 0.0 ? o.angular_reference_rad_s2
                                          : m.options().gravity_m_s2 / m.rotor->options().radius_m;
}

// The trim as a Newton problem (kinsol_newton.hpp): a residual evaluation marches from the current state.
struct AircraftTrimProblem final : detail::NewtonProblem {
  const aircraft::AircraftModel* model = nullptr;
  FlightCondition condition;
  const AircraftTrimOptions* options = nullptr;
  aircraft::AircraftState* state = nullptr;
  aircraft::AircraftWorkspace* ws = nullptr;
  int evaluations = 0;
  long frames = 0;
  AircraftMarchResult last_march;  // of the last trial evaluation
  std::string outside;             // the last trial point outside the controls' travel, in words
  std::optional<aircraft::AircraftState> saved[2];  // AircraftState has no default

  AircraftTrimProblem() { subject = "aircraft"; }
  void save_state(int slot) override { saved[slot] = *state; }
  void restore_state(int slot) override { *state = *saved[slot]; }

  detail::Evaluation evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& residual, bool trial) override {
    for (int i = 0; i < 4; ++i) {
      if (!(u(i) >= 0.0 && u(i) <= 100.0)) {
        outside = std::string(kControlNames[i]) + " at " + number(u(i), 4) + " % (outside its travel 0-100 %)";
        return detail::Evaluation::Outside;
      }
    }
    if (evaluations >= options->max_residual_evaluations) {
      failure = "the budget of " + std::to_string(options->max_residual_evaluations) +
                " residual evaluations (marches) was spent";
      return detail::Evaluation::Stop;
    }
    ++evaluations;
    const aircraft::AircraftState before = *state;  // restored if the aircraft diverges at this point
    const AircraftTrimPoint p = point_from(u);
    AircraftMarchResult march;
    try {
      state->body = trim_body_state(condition, p.pitch_rad, p.roll_rad);
      // A steady trim has zero accelerations: the rotor's one-frame-lag body accelerations are zero (header).
      state->last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero()};
      MarchOptions mo = options->march;
      if (!trial && options->jacobian_periodicity_tolerance_rad > 0.0)
        mo.periodicity_tolerance_rad = options->jacobian_periodicity_tolerance_rad;
      march = march_aircraft_to_periodic(*model, p.controls, mo, *state, *ws);
    } catch (const DivergenceError&) {
      *state = before;
      throw;
    }
    frames += march.rotor.frames;
    residual = aircraft_trim_residual(*model, march, *options);
    if (trial) last_march = march;
    return detail::Evaluation::Done;
  }
};

void check_trim_input(const FlightCondition& c, const AircraftTrimOptions& o, const AircraftTrimPoint& g) {
  const auto need = [](bool ok, const std::string& field, double value, const std::string& range) {
    if (!ok) throw InputError("aircraft trim: " + field + ": expected " + range + ", got " + number(value));
  };
  check_condition(c);
  check_march_options(o.march);
  need(o.max_iterations >= 1 && o.max_iterations <= 1000, "max_iterations", o.max_iterations, "an integer in [1, 1000]");
  need(std::isfinite(o.relative_tolerance) && o.relative_tolerance > 0.0 && o.relative_tolerance < 1.0,
       "relative_tolerance", o.relative_tolerance, "a finite number in (0, 1)");
  need(o.max_residual_evaluations >= 1 && o.max_residual_evaluations <= 100000, "max_residual_evaluations",
       o.max_residual_evaluations, "an integer in [1, 100000]");
  need(std::isfinite(o.jacobian_step_pct) && o.jacobian_step_pct > 0.0 && o.jacobian_step_pct <= 10.0,
       "jacobian_step_pct", o.jacobian_step_pct, "a finite step in (0, 10] % of travel");
  need(std::isfinite(o.jacobian_step_rad) && o.jacobian_step_rad > 0.0 && o.jacobian_step_rad < 0.2,
       "jacobian_step_rad", o.jacobian_step_rad, "a finite angle in (0, 0.2) rad");
  need(std::isfinite(o.max_step_pct) && o.max_step_pct > 0.0, "max_step_pct", o.max_step_pct, "a finite step > 0 (%)");
  need(std::isfinite(o.max_step_rad) && o.max_step_rad > 0.0, "max_step_rad", o.max_step_rad, "a finite angle > 0 (rad)");
  need(o.max_setup_calls >= 1, "max_setup_calls", o.max_setup_calls, "an integer >= 1");
  need(std::isfinite(o.jacobian_periodicity_tolerance_rad) && o.jacobian_periodicity_tolerance_rad >= 0.0,
       "jacobian_periodicity_tolerance_rad", o.jacobian_periodicity_tolerance_rad,
       "a finite angle >= 0 (rad; 0: march.periodicity_tolerance_rad)");
  need(std::isfinite(o.angular_reference_rad_s2) && o.angular_reference_rad_s2 >= 0.0, "angular_reference_rad_s2",
       o.angular_reference_rad_s2, "a finite number >= 0 (0: g / R)");
  const double pct[4] = {g.controls.collective_pct, g.controls.longitudinal_pct, g.controls.lateral_pct,
                         g.controls.pedal_pct};
  for (int i = 0; i < 4; ++i)
    need(std::isfinite(pct[i]) && pct[i] >= 0.0 && pct[i] <= 100.0, std::string("guess ") + kControlNames[i], pct[i],
         "a finite control in [0, 100] % of travel");
  need(std::isfinite(g.pitch_rad) && std::abs(g.pitch_rad) < 0.5 * math::kPi, "guess pitch_rad", g.pitch_rad,
       "a finite angle, |Theta| < 90 deg");
  need(std::isfinite(g.roll_rad) && std::abs(g.roll_rad) < 0.5 * math::kPi, "guess roll_rad", g.roll_rad,
       "a finite angle, |Phi| < 90 deg");
}

}  // namespace

aircraft::RigidBodyState trim_body_state(const FlightCondition& c, double pitch_rad, double roll_rad,
                                         double* flight_path_error_rad) {
  check_condition(c);
  if (!(std::isfinite(pitch_rad) && std::isfinite(roll_rad)))
    throw InputError("aircraft trim: the attitudes must be finite (Theta " + number(pitch_rad) + ", Phi " +
                     number(roll_rad) + " rad)");
  const double V = c.airspeed_m_s, sb = std::sin(c.sideslip_rad), cb = std::cos(c.sideslip_rad);
  const double sT = std::sin(pitch_rad), cT = std::cos(pitch_rad), sP = std::sin(roll_rad), cP = std::cos(roll_rad);
  // A cos alpha + B sin alpha = -sin gamma - C (header): the down component of R^T (u, v, w) over V.
  const double A = -cb * sT, B = cb * cP * cT, C = sb * sP * cT;
  const double R = std::hypot(A, B), rhs = -std::sin(c.flight_path_rad) - C;
  double alpha = 0.0, gamma_error = 0.0;
  if (R > 1e-12) {
    const double arg = std::clamp(rhs / R, -1.0, 1.0);
    const double delta = std::atan2(B, A), spread = std::acos(arg);
    const auto wrap = [](double a) { return std::remainder(a, 2.0 * math::kPi); };
    const double a1 = wrap(delta - spread), a2 = wrap(delta + spread);
    alpha = std::abs(a1) <= std::abs(a2) ? a1 : a2;
    // The actual flight path of the clamped case: sin gamma = -(A cos alpha + B sin alpha + C).
    gamma_error = std::asin(std::clamp(-(A * std::cos(alpha) + B * std::sin(alpha) + C), -1.0, 1.0)) - c.flight_path_rad;
  }
  if (V == 0.0) gamma_error = 0.0;  // hover: no flight path
  if (flight_path_error_rad != nullptr) *flight_path_error_rad = gamma_error;
  aircraft::RigidBodyState s;
  s.uvw_m_s = V * Eigen::Vector3d(std::cos(alpha) * cb, sb, std::sin(alpha) * cb);
  const double psi_dot = c.turn_rate_rad_s;
  s.pqr_rad_s = psi_dot * Eigen::Vector3d(-sT, sP * cT, cP * cT);
  s.euler_rad = {roll_rad, pitch_rad, 0.0};
  return s;
}

AircraftMarchResult march_aircraft_to_periodic(const aircraft::AircraftModel& m, const aircraft::PilotControls& controls,
                                               const MarchOptions& opt, aircraft::AircraftState& st,
                                               aircraft::AircraftWorkspace& ws) {
  check_march_options(opt);
  const double dt = m.dt_s(), N = frames_per_revolution(*m.rotor);
  if (!(N >= 8.0))
    throw InputError("aircraft march: frames per revolution 2 pi / (Omega dt) = " + number(N) +
                     ": expected >= 8 (the periodicity sample interpolates over 4 frames)");
  AircraftMarchResult r;
  const Eigen::Vector3d still_air = Eigen::Vector3d::Zero();
  long n = 0;
  const auto step = [&]() -> aircraft::AircraftOutputs {
    const aircraft::AircraftOutputs out = aircraft::aircraft_loads_frame(m, controls, still_air, dt, st, ws);
    if (!(detail::finite(out.rotor) && out.rates.uvw_dot_m_s2.allFinite() && out.rates.pqr_dot_rad_s2.allFinite()))
      throw DivergenceError("aircraft march: the loads, the rates or the flap/lag coordinates are not finite at frame " +
                            std::to_string(n) + " of the march");
    ++n;
    return out;
  };
  const auto rotor_of = [](const aircraft::AircraftOutputs& out) -> const rotor::RotorOutputs& { return out.rotor; };
  const auto add = [](aircraft::BodyForces& sum, double w, const aircraft::BodyForces& f) {
    sum.force_N += w * f.force_N;
    sum.moment_N_m += w * f.moment_N_m;
  };
  const auto window = [&](double w, long, const aircraft::AircraftOutputs& out) {
    detail::accumulate(r.rotor.averages, w, out.rotor);
    // The rates are linear in the loads at the frozen body state: their mean is the rates of the mean loads.
    r.uvw_dot_m_s2 += w * out.rates.uvw_dot_m_s2;
    r.pqr_dot_rad_s2 += w * out.rates.pqr_dot_rad_s2;
    add(r.main_rotor, w, out.main_rotor);
    add(r.tail_rotor, w, out.tail_rotor);
    add(r.horizontal_stabiliser, w, out.horizontal_stabiliser);
    add(r.vertical_fin, w, out.vertical_fin);
    add(r.fuselage, w, out.fuselage);
    add(r.total, w, out.total);
    r.tail_rotor_thrust_N += w * out.tail.thrust_N;
    r.tail_rotor_power_W += w * out.tail.power_W;
  };
  detail::march_periodic(N, opt, step, rotor_of, window, r.rotor);
  detail::finish(r.rotor.averages, m.rotor->options());
  return r;
}

Eigen::Matrix<double, 6, 1> aircraft_trim_residual(const aircraft::AircraftModel& m, const AircraftMarchResult& march,
                                                   const AircraftTrimOptions& o) {
  Vector6d r;
  r.head<3>() = march.uvw_dot_m_s2 / m.options().gravity_m_s2;
  r.tail<3>() = march.pqr_dot_rad_s2 / angular_reference(m, o);
  return r;
}

AircraftTrimResult trim_aircraft(const aircraft::AircraftModel& model, const FlightCondition& condition,
                                 const AircraftTrimOptions& options, const AircraftTrimPoint& guess,
                                 aircraft::AircraftState& state, aircraft::AircraftWorkspace& ws) {
  check_trim_input(condition, options, guess);
  AircraftTrimProblem c;
  c.model = &model;
  c.condition = condition;
  c.options = &options;
  c.state = &state;
  c.ws = &ws;

  detail::NewtonSettings settings;
  settings.unknown_scale.resize(6);
  settings.jacobian_step.resize(6);
  for (int i = 0; i < 4; ++i) {
    settings.unknown_scale(i) = 1.0 / options.max_step_pct;
    settings.jacobian_step(i) = options.jacobian_step_pct;
  }
  for (int i = 4; i < 6; ++i) {
    settings.unknown_scale(i) = 1.0 / options.max_step_rad;
    settings.jacobian_step(i) = options.jacobian_step_rad;
  }
  settings.function_norm_tolerance = 0.5 * options.relative_tolerance;  // as the rotor trim (header)
  settings.max_iterations = options.max_iterations;
  settings.max_setup_calls = options.max_setup_calls;
  // Warm start: a guess whose march already meets KINSOL's target (half the tolerance, periodic) is the trim, after
  // one march. (KINSOL accepts an initial guess only below 0.01 fnormtol: re-trimming a trimmed state cost a Newton
  // step, 8 marches, 13814 frames at 80 kt.) Otherwise KINSOL starts from the state this march left.
  detail::NewtonOutcome o;
  bool accepted = false;
  try {
    Eigen::VectorXd f(6);
    const Eigen::VectorXd u0 = vector_from(guess);
    if (c.evaluate(u0, f, true) == detail::Evaluation::Done && f.cwiseAbs().maxCoeff() < settings.function_norm_tolerance &&
        c.last_march.rotor.periodic) {
      o.have_last = true;
      o.last_u = u0;
      o.last_f = f;
      o.reason = "the guess meets the tolerance";
      accepted = true;
    }
  } catch (const DivergenceError&) {
    ++c.diverged;  // KINSOL's first evaluation will meet it again and say so
  }
  if (!accepted) o = detail::kinsol_newton(c, vector_from(guess), settings);

  AircraftTrimResult r;
  r.condition = condition;
  r.angular_reference_rad_s2 = angular_reference(model, options);
  r.iterations = static_cast<int>(o.iterations);
  r.residual_evaluations = c.evaluations;
  r.frames = c.frames;
  if (o.have_last) {
    r.point = point_from(o.last_u);
    r.residual = o.last_f;
    r.march = c.last_march;
  } else {
    r.point = guess;
    r.residual.setConstant(std::nan(""));
  }
  r.body = trim_body_state(condition, r.point.pitch_rad, r.point.roll_rad, &r.flight_path_error_rad);
  const rotor::MainRotorAngles angles = rotor::main_rotor_angles(
      model.options().main_rigging,
      {r.point.controls.collective_pct, r.point.controls.longitudinal_pct, r.point.controls.lateral_pct});
  r.theta0_rad = angles.theta0_rad;
  r.theta1s_rad = angles.theta1s_rad;
  r.theta1c_rad = angles.theta1c_rad;
  r.tail_collective_rad = model.options().pedal.angle_rad(r.point.controls.pedal_pct);
  // The state is left at the returned point's march (the last trial evaluation), with that point's body and zero
  // rates; a Jacobian column never leaves it elsewhere (kinsol_newton.hpp).
  state.body = r.body;
  state.last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  state.has_rates_before = false;  // the flight from the trim starts from its zero accelerations, not extrapolated
  r.converged = o.have_last && r.residual.cwiseAbs().maxCoeff() < options.relative_tolerance && r.march.rotor.periodic &&
                std::abs(r.flight_path_error_rad) < 1e-9;
  if (r.converged) return r;

  std::ostringstream m;
  m << "aircraft trim: not trimmed at V = " << number(condition.airspeed_m_s) << " m/s ("
    << number(condition.airspeed_m_s / 0.514444, 4) << " kt), flight path " << deg(condition.flight_path_rad)
    << ", sideslip " << deg(condition.sideslip_rad) << ", turn rate " << number(math::rad_to_deg(condition.turn_rate_rad_s), 4)
    << " deg/s, density " << number(model.rotor->options().density_kg_m3, 5) << " kg/m^3. ";
  if (o.have_last) {
    const aircraft::PilotControls& k = r.point.controls;
    m << "Last iterate: collective " << number(k.collective_pct, 5) << " %, longitudinal " << number(k.longitudinal_pct, 5)
      << " %, lateral " << number(k.lateral_pct, 5) << " %, pedal " << number(k.pedal_pct, 5) << " %, pitch "
      << deg(r.point.pitch_rad) << ", roll " << deg(r.point.roll_rad) << "; residuals (u_dot, v_dot, w_dot over g; p_dot, "
      << "q_dot, r_dot over " << number(r.angular_reference_rad_s2, 4) << " rad/s^2) [";
    for (int i = 0; i < 6; ++i) m << (i ? ", " : "") << number(r.residual(i), 4);
    m << "] (tolerance " << number(options.relative_tolerance) << "); periodicity error "
      << number(r.march.rotor.periodicity_error_rad, 3) << " rad (tolerance "
      << number(options.march.periodicity_tolerance_rad, 3) << (r.march.rotor.periodic ? ", periodic" : ", NOT periodic")
      << " after " << r.march.rotor.revolutions << " revolutions)";
    if (std::abs(r.flight_path_error_rad) >= 1e-9)
      m << "; the attitudes admit no velocity on the flight path (off by " << deg(r.flight_path_error_rad) << ")";
    m << ". ";
  } else {
    m << "No residual could be evaluated from the guess. ";
  }
  if (!c.outside.empty()) m << "A trial point had the " << c.outside << ". ";
  m << "Solver: " << o.reason << " after " << r.iterations << " iterations and " << r.residual_evaluations << " marches";
  if (c.diverged > 0) m << " (" << c.diverged << " trial points diverged)";
  if (!o.kinsol_message.empty()) m << "; KINSOL: " << o.kinsol_message;
  // Not one point could be marched, the aircraft diverged at each one tried: a divergence, not a bad request.
  if (!o.have_last && c.diverged > 0) throw DivergenceError(m.str());
  throw InputError(m.str());
}

std::vector<AircraftTrimResult> trim_aircraft_sweep(const aircraft::AircraftModel& model, const FlightCondition& condition,
                                                    const std::vector<double>& airspeeds_m_s,
                                                    const AircraftTrimOptions& options, const AircraftTrimPoint& guess,
                                                    aircraft::AircraftState& state, aircraft::AircraftWorkspace& ws,
                                                    TrimProgress* progress) {
  for (std::size_t i = 0; i < airspeeds_m_s.size(); ++i) {
    const double v = airspeeds_m_s[i];
    if (!(std::isfinite(v) && v >= 0.0))
      throw InputError("aircraft trim sweep: airspeeds_m_s[" + std::to_string(i) + "]: expected a finite speed >= 0, got " +
                       number(v));
  }
  std::vector<AircraftTrimResult> results;
  results.reserve(airspeeds_m_s.size());
  AircraftTrimPoint start = guess;
  for (std::size_t i = 0; i < airspeeds_m_s.size(); ++i) {
    FlightCondition c = condition;
    c.airspeed_m_s = airspeeds_m_s[i];
    try {
      results.push_back(trim_aircraft(model, c, options, start, state, ws));
    } catch (const InputError& e) {
      throw InputError("aircraft trim sweep: point " + std::to_string(i + 1) + " of " +
                       std::to_string(airspeeds_m_s.size()) + " (V = " + number(c.airspeed_m_s) + " m/s): " + e.what());
    } catch (const DivergenceError& e) {
      throw DivergenceError("aircraft trim sweep: point " + std::to_string(i + 1) + " of " +
                            std::to_string(airspeeds_m_s.size()) + " (V = " + number(c.airspeed_m_s) + " m/s): " + e.what());
    }
    start = results.back().point;
    if (progress != nullptr) progress->trimmed(i, airspeeds_m_s.size(), results.back(), state);
  }
  return results;
}

}  // namespace rotorsim::analysis
