// Closed-form Peters–He apparent mass and inflow gain matrices (paper eqs 14–15; He 1989 closed form,
// as restated in peters_he_inflow.md §4.1 and §4.5 and cross-checked there against AeroDyn and OpenCOPTER).
#include "rotorsim/inflow/gain_matrices.hpp"

#include "rotorsim/math/legendre.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <cstdlib>

namespace rotorsim::inflow {

double apparent_mass(int m, int n) { return (2.0 / math::kPi) * math::legendre_h(n, m); }

double gamma_coefficient(int r, int j, int m, int n) {
  const double hh = std::sqrt(math::legendre_h(n, m) * math::legendre_h(j, r));
  if ((r + m) % 2 == 0) {
    const int e = (n + j - 2 * r) / 2;  // n + j even here, since r + j and m + n are both odd
    const double sign = (e % 2 == 0) ? 1.0 : -1.0;
    const double d = static_cast<double>(n - j);
    return sign * 2.0 * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)) /
           (hh * (n + j) * (n + j + 2.0) * (d * d - 1.0));
  }
  if (std::abs(j - n) != 1) return 0.0;
  const double sgn = (r > m) ? 1.0 : -1.0;  // r != m since r + m is odd
  return (math::kPi / 2.0) * sgn / (hh * std::sqrt((2.0 * n + 1.0) * (2.0 * j + 1.0)));
}

Eigen::MatrixXd gamma_matrix(const std::vector<HarmonicIndex>& set) {
  const auto n = static_cast<Eigen::Index>(set.size());
  Eigen::MatrixXd g(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      g(a, b) = gamma_coefficient(set[a].r, set[a].j, set[b].r, set[b].j);
  return g;
}

void fill_gain_matrices(const StateSet& set, const Eigen::MatrixXd& gamma_c, const Eigen::MatrixXd& gamma_s,
                        double x, Eigen::VectorXd& x_powers, Eigen::MatrixXd& lc, Eigen::MatrixXd& ls) {
  x_powers(0) = 1.0;
  for (Eigen::Index k = 1; k < x_powers.size(); ++k) x_powers(k) = x_powers(k - 1) * x;
  const auto nc = static_cast<Eigen::Index>(set.cosine.size());
  const auto ns = static_cast<Eigen::Index>(set.sine.size());
  for (Eigen::Index b = 0; b < nc; ++b) {  // column-major fill
    const int m = set.cosine[b].r;
    for (Eigen::Index a = 0; a < nc; ++a) {
      const int r = set.cosine[a].r;
      double f;
      if (r == 0) {
        f = x_powers(m);
      } else {
        const int l = std::min(r, m);
        f = x_powers(std::abs(m - r)) + ((l % 2 == 0) ? 1.0 : -1.0) * x_powers(m + r);
      }
      lc(a, b) = f * gamma_c(a, b);
    }
  }
  for (Eigen::Index b = 0; b < ns; ++b) {
    const int m = set.sine[b].r;
    for (Eigen::Index a = 0; a < ns; ++a) {
      const int r = set.sine[a].r;
      const int l = std::min(r, m);
      const double f = x_powers(std::abs(m - r)) - ((l % 2 == 0) ? 1.0 : -1.0) * x_powers(m + r);
      ls(a, b) = f * gamma_s(a, b);
    }
  }
}

}  // namespace rotorsim::inflow
