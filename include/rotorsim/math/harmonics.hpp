// Harmonic analysis of a periodic series sampled over one revolution (blade loads vs azimuth): the mean
// and the harmonics 1P..KP by least squares on the samples' own azimuths (a revolution of fixed-step frames
// is not an integer number of steps, so the samples are not exactly uniform), x(psi) ~ a0 +
// sum_k (a_k cos k psi + b_k sin k psi) = a0 + sum_k A_k cos(k psi - phi_k), A_k = hypot(a_k, b_k),
// phi_k = atan2(b_k, a_k). The vibratory part of an N_b-bladed rotor's blade load is the harmonics the hub
// passes to the fuselage, k = m N_b (Johnson, Helicopter Theory, §10.3: the rotor is a filter).
// Set-up / post-processing use: allocates.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rotorsim::math {

struct HarmonicFit {
  double mean = 0.0;
  std::vector<double> cos_coeff, sin_coeff;  // index k - 1, k = 1..K
  std::vector<double> amplitude, phase_rad;  // A_k, phi_k in (-pi, pi]
  double value(double psi_rad) const {
    double x = mean;
    for (std::size_t k = 0; k < cos_coeff.size(); ++k)
      x += cos_coeff[k] * std::cos((k + 1.0) * psi_rad) + sin_coeff[k] * std::sin((k + 1.0) * psi_rad);
    return x;
  }
  // Sum of the harmonics k = m n_blades (m >= 1, k <= K): the vibratory part, zero mean.
  double vibratory(double psi_rad, int n_blades) const {
    double x = 0.0;
    for (std::size_t k = static_cast<std::size_t>(n_blades); k <= cos_coeff.size(); k += static_cast<std::size_t>(n_blades))
      x += cos_coeff[k - 1] * std::cos(static_cast<double>(k) * psi_rad) + sin_coeff[k - 1] * std::sin(static_cast<double>(k) * psi_rad);
    return x;
  }
};

// Least-squares fit of the mean and harmonics 1..max_harmonic; needs more samples than 2 K + 1 unknowns.
inline HarmonicFit fit_harmonics(const std::vector<double>& psi_rad, const std::vector<double>& x, int max_harmonic) {
  const auto n = static_cast<Eigen::Index>(x.size());
  const int K = max_harmonic;
  if (K < 0 || psi_rad.size() != x.size() || n < 2 * K + 2)
    throw std::invalid_argument("fit_harmonics: need as many azimuths as values and more than 2 K + 1 samples");
  Eigen::MatrixXd A(n, 2 * K + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = psi_rad[static_cast<std::size_t>(i)];
    A(i, 0) = 1.0;
    for (int k = 1; k <= K; ++k) {
      A(i, 2 * k - 1) = std::cos(k * p);
      A(i, 2 * k) = std::sin(k * p);
    }
    b(i) = x[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  HarmonicFit f;
  f.mean = c(0);
  for (int k = 1; k <= K; ++k) {
    const double ak = c(2 * k - 1), bk = c(2 * k);
    f.cos_coeff.push_back(ak);
    f.sin_coeff.push_back(bk);
    f.amplitude.push_back(std::hypot(ak, bk));
    f.phase_rad.push_back(std::atan2(bk, ak));
  }
  return f;
}

}  // namespace rotorsim::math
