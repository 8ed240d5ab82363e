// Shared set-up for the inflow tests: models on Gauss–Legendre element stations and load builders.
#pragma once

#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <functional>

namespace rotorsim::inflow::test {

inline constexpr double kOmega = 44.4;   // rad/s (Bo105-like)
inline constexpr double kRadius = 4.91;  // m
inline constexpr double kRho = 1.225;    // kg/m^3

// Element stations at Gauss–Legendre nodes on [0, 1] with their weights as widths: blade sums are then
// exact quadratures of the continuous integrals for polynomial loads.
inline PetersHeOptions gauss_options(int m, int p, int blades, int elements) {
  return gauss_station_options(m, p, blades, elements, kRadius);
}

// Equally spaced blades, blade 0 at psi0.
inline Eigen::VectorXd blade_azimuths(int blades, double psi0) {
  Eigen::VectorXd a(blades);
  for (int q = 0; q < blades; ++q) a(q) = psi0 + math::kTwoPi * q / blades;
  return a;
}

// Lift per unit span (N/m) from a pressure-like shape f(rbar, psi): L = f * 2 pi R rbar / Q, so that the
// Q blades together carry an annulus loading of f (Pa-like) in the continuous limit.
inline Eigen::MatrixXd loads_from_pressure(const PetersHeModel& model, const Eigen::VectorXd& azimuths,
                                           const std::function<double(double, double)>& f) {
  Eigen::MatrixXd l(model.n_elements, model.n_blades);
  for (int q = 0; q < model.n_blades; ++q)
    for (int k = 0; k < model.n_elements; ++k) {
      const double rb = model.element_rbar(k);
      l(k, q) = f(rb, azimuths(q)) * math::kTwoPi * model.radius_m * rb / model.n_blades;
    }
  return l;
}

// Thrust coefficient computed directly from the loads (independent of the tau projection).
inline double thrust_coefficient(const PetersHeModel& model, const Eigen::MatrixXd& lift_N_m) {
  double t = 0.0;
  for (int q = 0; q < model.n_blades; ++q)
    for (int k = 0; k < model.n_elements; ++k) t += lift_N_m(k, q) * model.radius_m * model.element_width_rbar(k);
  const double tip = kOmega * model.radius_m;
  return t / (kRho * math::kPi * model.radius_m * model.radius_m * tip * tip);
}

inline InflowInputs condition(double mu, double lambda_f) {
  InflowInputs in;
  in.omega_rad_s = kOmega;
  in.density_kg_m3 = kRho;
  in.mu = mu;
  in.lambda_f = lambda_f;
  return in;
}

}  // namespace rotorsim::inflow::test
