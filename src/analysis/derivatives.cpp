// Stability and control derivatives of the trimmed aircraft (analysis/derivatives.hpp).
#include "rotorsim/analysis/derivatives.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

namespace rotorsim::analysis {

const std::array<const char*, 10> kPerturbedNames = {"u",          "v",            "w",       "p",      "q",
                                                      "r",          "collective",   "longitudinal", "lateral", "pedal"};

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

void check_derivative_options(const DerivativeOptions& o) {
  const auto need = [](bool ok, const std::string& field, double value, const std::string& range) {
    if (!ok) throw InputError("derivatives: " + field + ": expected " + range + ", got " + number(value));
  };
  check_march_options(o.march);
  need(std::isfinite(o.velocity_step_m_s) && o.velocity_step_m_s > 0.0 && o.velocity_step_m_s <= 10.0,
       "velocity_step_m_s", o.velocity_step_m_s, "a finite step in (0, 10] m/s");
  need(std::isfinite(o.vertical_velocity_step_m_s) && o.vertical_velocity_step_m_s > 0.0 && o.vertical_velocity_step_m_s <= 10.0,
       "vertical_velocity_step_m_s", o.vertical_velocity_step_m_s, "a finite step in (0, 10] m/s");
  need(std::isfinite(o.rate_step_rad_s) && o.rate_step_rad_s > 0.0 && o.rate_step_rad_s <= 0.5, "rate_step_rad_s",
       o.rate_step_rad_s, "a finite step in (0, 0.5] rad/s");
  need(std::isfinite(o.control_step_pct) && o.control_step_pct > 0.0 && o.control_step_pct <= 10.0, "control_step_pct",
       o.control_step_pct, "a finite step in (0, 10] % of travel");
  need(o.threads >= 1 && o.threads <= kPerturbationCount, "threads", o.threads, "an integer in [1, 20]");
}

double derivative_step(const DerivativeOptions& o, int k) {
  return k < 2 ? o.velocity_step_m_s : k < 3 ? o.vertical_velocity_step_m_s : k < 6 ? o.rate_step_rad_s : o.control_step_pct;
}

double& control_of(aircraft::PilotControls& c, int k) {
  switch (k) {
    case 0: return c.collective_pct;
    case 1: return c.longitudinal_pct;
    case 2: return c.lateral_pct;
    default: return c.pedal_pct;
  }
}

Eigen::Matrix<double, 6, 8> rigid_body_jacobian(const aircraft::RigidBodyModel& b, const aircraft::RigidBodyState& s) {
  const double u = s.uvw_m_s.x(), v = s.uvw_m_s.y(), w = s.uvw_m_s.z();
  const double p = s.pqr_rad_s.x(), q = s.pqr_rad_s.y(), r = s.pqr_rad_s.z();
  const double sf = std::sin(s.euler_rad.x()), cf = std::cos(s.euler_rad.x());
  const double st = std::sin(s.euler_rad.y()), ct = std::cos(s.euler_rad.y());
  const double g = b.gravity_m_s2, Ixx = b.mass.Ixx_kg_m2, Iyy = b.mass.Iyy_kg_m2, Izz = b.mass.Izz_kg_m2,
               Ixz = b.mass.Ixz_kg_m2;
  Eigen::Matrix<double, 6, 8> J = Eigen::Matrix<double, 6, 8>::Zero();
  // Columns u v w p q r Phi Theta. Eq 39: u_dot = -(w q - v r) + X/m - g sin Theta.
  J.row(0) << 0, r, -q, 0, -w, v, 0, -g * ct;
  // Eq 40: v_dot = -(u r - w p) + Y/m + g cos Theta sin Phi.
  J.row(1) << -r, 0, p, w, 0, -u, g * ct * cf, -g * st * sf;
  // Eq 41: w_dot = -(v p - u q) + Z/m + g cos Theta cos Phi.
  J.row(2) << q, -p, 0, -v, u, 0, -g * ct * sf, -g * st * cf;
  // Eqs 42-44: the inertia terms f1 p q + f2 q r, ((Izz - Ixx) r p + Ixz (r^2 - p^2)) / Iyy, k1 p q + k2 q r.
  J.row(3) << 0, 0, 0, b.f1 * q, b.f1 * p + b.f2 * r, b.f2 * q, 0, 0;
  J.row(4) << 0, 0, 0, ((Izz - Ixx) * r - 2.0 * Ixz * p) / Iyy, 0, ((Izz - Ixx) * p + 2.0 * Ixz * r) / Iyy, 0, 0;
  J.row(5) << 0, 0, 0, b.k1 * q, b.k1 * p + b.k2 * r, b.k2 * q, 0, 0;
  return J;
}

Eigen::Matrix<double, 3, 8> euler_kinematics_jacobian(const aircraft::RigidBodyState& s) {
  const double q = s.pqr_rad_s.y(), r = s.pqr_rad_s.z();
  const double sf = std::sin(s.euler_rad.x()), cf = std::cos(s.euler_rad.x());
  const double st = std::sin(s.euler_rad.y()), ct = std::cos(s.euler_rad.y()), tt = st / ct;
  Eigen::Matrix<double, 3, 8> E = Eigen::Matrix<double, 3, 8>::Zero();
  // Eq 45: Phi_dot = p + q sin Phi tan Theta + r cos Phi tan Theta.
  E.row(0) << 0, 0, 0, 1, sf * tt, cf * tt, (q * cf - r * sf) * tt, (q * sf + r * cf) / (ct * ct);
  // Eq 46: Theta_dot = q cos Phi - r sin Phi.
  E.row(1) << 0, 0, 0, 0, cf, -sf, -(q * sf + r * cf), 0;
  // Eq 47: Psi_dot = (q sin Phi + r cos Phi) / cos Theta.
  E.row(2) << 0, 0, 0, 0, sf / ct, cf / ct, (q * cf - r * sf) / ct, (q * sf + r * cf) * st / (ct * ct);
  return E;
}

Eigen::Matrix<double, 6, 1> normalised_loads(const aircraft::RigidBodyModel& b, const aircraft::BodyForces& f) {
  const double L = f.moment_N_m.x(), M = f.moment_N_m.y(), N = f.moment_N_m.z();
  Eigen::Matrix<double, 6, 1> n;
  n << f.force_N / b.mass.mass_kg, b.f4 * L + b.f3 * N, M / b.mass.Iyy_kg_m2, b.k4 * L + b.k3 * N;
  return n;
}

std::vector<FlightMode> modes_of(const Matrix8d& A8, double reference_speed_m_s) {
  const double V = std::max(std::isfinite(reference_speed_m_s) ? reference_speed_m_s : 0.0, 10.0);
  Eigen::EigenSolver<Matrix8d> es(A8, true);
  if (es.info() != Eigen::Success) throw DivergenceError("derivatives: the eigenvalues of A did not converge");
  static const char* const kStates[8] = {"u", "v", "w", "p", "q", "r", "Phi", "Theta"};
  std::vector<FlightMode> modes;
  for (int k = 0; k < 8; ++k) {
    const std::complex<double> lambda = es.eigenvalues()(k);
    const double re = lambda.real(), im = lambda.imag(), mag = std::abs(lambda);
    if (im < 0.0) continue;  // a pair once: its upper member
    FlightMode m;
    m.eigenvalue = lambda;
    m.oscillatory = im > 1e-9 * std::max(1.0, mag);
    // Comparable magnitudes: velocities as angles (/V), rates as the angles they sweep (/|lambda|).
    const double rate_scale = std::max(mag, 1e-2);
    for (int i = 0; i < 8; ++i) {
      const double x = std::abs(es.eigenvectors()(i, k));
      m.share(i) = i < 3 ? x / V : i < 6 ? x / rate_scale : x;
    }
    const double total = m.share.sum();
    if (total > 0.0) m.share /= total;
    std::vector<int> order = {0, 1, 2, 3, 4, 5, 6, 7};
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return m.share(a) > m.share(b); });
    for (int i = 0; i < 8 && (i < 1 || m.share(order[i]) >= 0.15); ++i)
      m.dominant += std::string(i ? " " : "") + kStates[order[i]];
    const auto& s = m.share;
    const double lon = s(0) + s(2) + s(4) + s(7), lat = s(1) + s(3) + s(5) + s(6);
    const bool longitudinal = lon >= lat;
    std::string name;
    if (m.oscillatory) {
      if (longitudinal) name = s(0) > s(2) ? "phugoid" : "short period";
      else name = s(1) >= 0.1 ? "Dutch roll" : "roll-yaw oscillation";  // Dutch roll: the sideslip takes part
    } else if (longitudinal) {
      const double pitch = 0.5 * (s(4) + s(7));
      if (s(2) >= s(0) && s(2) >= pitch) name = "heave";
      else if (s(0) >= pitch) name = "speed";
      else name = "pitch";
      name += re > 0.0 ? " divergence" : " subsidence";
    } else {
      const double roll = 0.5 * (s(3) + s(6));
      if (mag < 0.5) name = "spiral";
      else if (roll >= s(1) && roll >= s(5)) name = re > 0.0 ? "roll divergence" : "roll subsidence";
      else if (s(5) >= s(1)) name = re > 0.0 ? "yaw divergence" : "yaw subsidence";
      else name = re > 0.0 ? "sideslip divergence" : "sideslip subsidence";
    }
    if (std::max(lon, lat) < 0.65) name += " (coupled)";
    m.name = name;
    m.natural_frequency_rad_s = mag;
    m.damping_ratio = mag > 0.0 ? -re / mag : 0.0;
    m.damped_frequency_rad_s = m.oscillatory ? im : 0.0;
    m.period_s = m.oscillatory ? 2.0 * 3.14159265358979323846 / im : 0.0;
    if (re < 0.0) m.time_to_half_s = std::log(2.0) / -re;
    if (re > 0.0) m.time_to_double_s = std::log(2.0) / re;
    modes.push_back(m);
  }
  std::stable_sort(modes.begin(), modes.end(), [](const FlightMode& a, const FlightMode& b) {
    if (a.oscillatory != b.oscillatory) return a.oscillatory;
    return std::abs(a.eigenvalue) < std::abs(b.eigenvalue);
  });
  return modes;
}

FlightDerivatives derivatives_from_loads(const aircraft::RigidBodyModel& body, const aircraft::RigidBodyState& trim_body,
                                         const aircraft::PilotControls& trim_controls, const DerivativeOptions& o,
                                         const LoadFunction& loads, DerivativeProgress* progress) {
  check_derivative_options(o);
  FlightDerivatives d;
  for (int k = 0; k < 10; ++k) d.steps[k] = derivative_step(o, k);
  // The perturbed inputs, checked before any march.
  std::array<aircraft::RigidBodyState, kPerturbationCount> bodies;
  std::array<aircraft::PilotControls, kPerturbationCount> controls;
  for (int i = 0; i < kPerturbationCount; ++i) {
    const int k = i / 2;
    const double h = (i % 2 == 0 ? 1.0 : -1.0) * d.steps[k];
    bodies[i] = trim_body;
    controls[i] = trim_controls;
    if (k < 3) bodies[i].uvw_m_s(k) += h;
    else if (k < 6) bodies[i].pqr_rad_s(k - 3) += h;
    else {
      double& c = control_of(controls[i], k - 6);
      c += h;
      if (!(c >= 0.0 && c <= 100.0))
        throw InputError("derivatives: the " + std::string(kPerturbedNames[k]) + " perturbation: trim " +
                         number(c - h) + " % " + (h > 0 ? "+ " : "- ") + number(d.steps[k]) +
                         " % leaves the travel [0, 100] %");
    }
    d.perturbations[i].index = i;
    d.perturbations[i].step = h;
  }
  // The marches, each from its own inputs only (so any thread count gives the same numbers).
  std::array<std::exception_ptr, kPerturbationCount> errors{};
  std::atomic<int> next{0};
  std::mutex progress_mutex;
  int done = 0;
  const auto work = [&](int worker) {
    for (int i = next++; i < kPerturbationCount; i = next++) {
      try {
        PerturbationResult r = loads(worker, bodies[i], controls[i]);
        r.index = i;
        r.step = d.perturbations[i].step;
        d.perturbations[i] = r;
      } catch (const DivergenceError& e) {
        errors[i] = std::make_exception_ptr(DivergenceError(
            "derivatives: the " + std::string(kPerturbedNames[i / 2]) + (i % 2 == 0 ? "+" : "-") + " perturbation: " + e.what()));
      } catch (...) {
        errors[i] = std::current_exception();
      }
      if (progress != nullptr && !errors[i]) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress->perturbed(++done, kPerturbationCount, d.perturbations[i]);
      }
    }
  };
  if (o.threads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < o.threads; ++t) pool.emplace_back(work, t);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  // Central differences of the normalised loads (the derivatives) and of the accelerations (A_check).
  for (int k = 0; k < 10; ++k) {
    const PerturbationResult& plus = d.perturbations[2 * k];
    const PerturbationResult& minus = d.perturbations[2 * k + 1];
    const double two_h = 2.0 * d.steps[k];
    aircraft::BodyForces dl;
    dl.force_N = (plus.loads.force_N - minus.loads.force_N) / two_h;
    dl.moment_N_m = (plus.loads.moment_N_m - minus.loads.moment_N_m) / two_h;
    const Eigen::Matrix<double, 6, 1> column = normalised_loads(body, dl);
    const Eigen::Vector2d unprimed(dl.moment_N_m.x() / body.mass.Ixx_kg_m2, dl.moment_N_m.z() / body.mass.Izz_kg_m2);
    if (k < 6) {
      d.stability.col(k) = column;
      d.unprimed_stability.col(k) = unprimed;
      d.A_check.col(k) = (plus.rates - minus.rates) / two_h;
    } else {
      d.control.col(k - 6) = column;
      d.unprimed_control.col(k - 6) = unprimed;
    }
  }
  for (const PerturbationResult& r : d.perturbations) {
    d.max_periodicity_error_rad = std::max(d.max_periodicity_error_rad, r.periodicity_error_rad);
    d.frames += r.frames;
    d.all_periodic = d.all_periodic && r.periodic;
  }
  // The linear system (header): the derivatives plus the rigid body's kinematics at the trim.
  const Eigen::Matrix<double, 6, 8> J = rigid_body_jacobian(body, trim_body);
  const Eigen::Matrix<double, 3, 8> E = euler_kinematics_jacobian(trim_body);
  d.A = d.stability + J.leftCols<6>();
  d.A_attitude = J.rightCols<2>();
  d.A8.topLeftCorner<6, 6>() = d.A;
  d.A8.topRightCorner<6, 2>() = d.A_attitude;
  d.A8.bottomRows<2>() = E.topRows<2>();
  d.B8.topRows<6>() = d.control;
  d.A9.topLeftCorner<8, 8>() = d.A8;
  d.A9.row(8).head<8>() = E.row(2);
  d.modes = modes_of(d.A8, trim_body.uvw_m_s.norm());
  return d;
}

FlightDerivatives aircraft_derivatives(const aircraft::AircraftModel& model, const AircraftTrimResult& trim,
                                       const aircraft::AircraftState& trimmed, const DerivativeOptions& options,
                                       DerivativeProgress* progress) {
  check_derivative_options(options);
  std::vector<aircraft::AircraftWorkspace> workspaces;
  workspaces.reserve(static_cast<std::size_t>(options.threads));
  for (int t = 0; t < options.threads; ++t) workspaces.emplace_back(model);
  const LoadFunction march = [&](int worker, const aircraft::RigidBodyState& body, const aircraft::PilotControls& c) {
    aircraft::AircraftState s = trimmed;  // every perturbation from the trimmed rotor, wake and tail-rotor states
    s.body = body;
    // Quasi-steady: the perturbed motion is held, so the rotor sees no body acceleration (as in the trim).
    s.last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    const AircraftMarchResult m = march_aircraft_to_periodic(model, c, options.march, s, workspaces[static_cast<std::size_t>(worker)]);
    PerturbationResult r;
    r.loads = m.total;
    r.rates << m.uvw_dot_m_s2, m.pqr_dot_rad_s2;
    r.periodicity_error_rad = m.rotor.periodicity_error_rad;
    r.frames = m.rotor.frames;
    r.periodic = m.rotor.periodic;
    return r;
  };
  return derivatives_from_loads(model.body, trim.body, trim.point.controls, options, march, progress);
}

}  // namespace rotorsim::analysis
