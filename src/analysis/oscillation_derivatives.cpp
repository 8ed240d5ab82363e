// Derivatives by forced oscillation (analysis/oscillation_derivatives.hpp).
#include "rotorsim/analysis/oscillation_derivatives.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/LU>

#include <atomic>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace rotorsim::analysis {

void FundamentalFit::add(double t_s, const Eigen::Matrix<double, 6, 1>& y) {
  const Eigen::Vector3d b(1.0, std::sin(w_ * t_s), std::cos(w_ * t_s));
  normal_ += b * b.transpose();
  rhs_ += b * y.transpose();
  ++n_;
}

FundamentalFit::Result FundamentalFit::result() const {
  if (n_ < 3) throw InputError("forced oscillation: the fit needs at least three samples, got " + std::to_string(n_));
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal_);
  if (!lu.isInvertible())
    throw InputError("forced oscillation: singular fit (the samples do not span a cycle of the frequency)");
  const Eigen::Matrix<double, 3, 6> c = lu.solve(rhs_);
  return {c.row(1).transpose(), c.row(2).transpose(), c.row(0).transpose()};
}

namespace {

void check(const OscillationOptions& o) {
  const auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("forced oscillation: " + what);
  };
  need(std::isfinite(o.frequency_rad_s) && o.frequency_rad_s >= 0.05 && o.frequency_rad_s <= 20.0,
       "frequency_rad_s: expected a finite frequency in [0.05, 20] rad/s, got " + std::to_string(o.frequency_rad_s));
  need(o.settle_cycles >= 1 && o.settle_cycles <= 1000, "settle_cycles: expected an integer in [1, 1000], got " +
                                                            std::to_string(o.settle_cycles));
  need(o.integrate_cycles >= 1 && o.integrate_cycles <= 1000,
       "integrate_cycles: expected an integer in [1, 1000], got " + std::to_string(o.integrate_cycles));
  need(std::isfinite(o.min_settle_s) && o.min_settle_s >= 0.0 && o.min_settle_s <= 600.0,
       "min_settle_s: expected a finite time in [0, 600] s, got " + std::to_string(o.min_settle_s));
  check_derivative_options(o.steps);
}

}  // namespace

OscillationDerivatives oscillation_derivatives(const aircraft::AircraftModel& model, const AircraftTrimResult& trim,
                                               const aircraft::AircraftState& trimmed, const OscillationOptions& o) {
  check(o);
  const double w = o.frequency_rad_s, dt = model.dt_s(), period = 2.0 * M_PI / w;
  const int settle_cycles = std::max(o.settle_cycles, static_cast<int>(std::ceil(o.min_settle_s / period)));
  const long n_settle = std::lround(settle_cycles * period / dt), n_fit = std::lround(o.integrate_cycles * period / dt);
  for (int k = 6; k < 10; ++k) {  // a control's oscillation must stay on its travel
    aircraft::PilotControls c = trim.point.controls;
    const double x = control_of(c, k - 6), a = derivative_step(o.steps, k);
    if (!(x - a >= 0.0 && x + a <= 100.0))
      throw InputError("forced oscillation: the " + std::string(kPerturbedNames[k]) + " oscillation, trim " +
                       std::to_string(x) + " % +- " + std::to_string(a) + " %, leaves the travel [0, 100] %");
  }
  const Eigen::Matrix<double, 6, 1> y_trim = normalised_loads(model.body, trim.march.total);

  std::array<FundamentalFit::Result, 10> fits;
  std::array<std::exception_ptr, 10> errors{};
  std::atomic<int> next{0};
  const auto work = [&]() {
    aircraft::AircraftWorkspace ws(model);
    for (int k = next++; k < 10; k = next++) {
      try {
        aircraft::AircraftState s = trimmed;
        const double a = derivative_step(o.steps, k);
        FundamentalFit fit(w);
        for (long n = 0; n < n_settle + n_fit; ++n) {
          const double t = static_cast<double>(n) * dt, sn = std::sin(w * t), cs = std::cos(w * t);
          s.body = trim.body;
          s.last_rates = aircraft::RigidBodyRates{};
          aircraft::PilotControls c = trim.point.controls;
          if (k < 3) {
            s.body.uvw_m_s(k) += a * sn;
            s.last_rates.uvw_dot_m_s2(k) = a * w * cs;
          } else if (k < 6) {
            s.body.pqr_rad_s(k - 3) += a * sn;
            s.last_rates.pqr_dot_rad_s2(k - 3) = a * w * cs;
          } else {
            control_of(c, k - 6) += a * sn;
          }
          const aircraft::AircraftOutputs out = aircraft::aircraft_loads_frame(model, c, Eigen::Vector3d::Zero(), dt, s, ws);
          if (n >= n_settle) fit.add(t, (normalised_loads(model.body, out.total) - y_trim) / a);
        }
        fits[static_cast<std::size_t>(k)] = fit.result();
      } catch (const DivergenceError& e) {
        errors[static_cast<std::size_t>(k)] = std::make_exception_ptr(
            DivergenceError("forced oscillation of " + std::string(kPerturbedNames[k]) + ": " + e.what()));
      } catch (...) {
        errors[static_cast<std::size_t>(k)] = std::current_exception();
      }
    }
  };
  const int threads = std::min(o.steps.threads, 10);
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  OscillationDerivatives d;
  d.frequency_rad_s = w;
  for (int k = 0; k < 10; ++k) {
    const FundamentalFit::Result& f = fits[static_cast<std::size_t>(k)];
    if (k < 6) {
      d.stability_in_phase.col(k) = f.in_phase;
      d.stability_quadrature.col(k) = f.quadrature;
    } else {
      d.control_in_phase.col(k - 6) = f.in_phase;
      d.control_quadrature.col(k - 6) = f.quadrature;
    }
  }
  d.frames = 10 * (n_settle + n_fit);
  return d;
}

}  // namespace rotorsim::analysis
