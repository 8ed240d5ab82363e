// Closed-form Peters–He apparent mass and inflow gain matrices (paper eqs 14–15; He 1989 closed form,
// as restated in peters_he_inflow.md §4.1 and §4.5 and cross-checked there against AeroDyn and OpenCOPTER).
#include "rotorsim/inflow/gain_matrices.hpp"

#include "rotorsim/math/legendre.hpp"
#include "rotorsim/math/units.hpp"

#include <algorithm>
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
  // The X factor depends only on the harmonics (r, m) of the row and column: evaluate it once per
  // harmonic pair, then scale the contiguous Gamma column segments (rows are grouped by r).
  double fc[kMaxHarmonic + 1], fs[kMaxHarmonic + 1];
  for (Eigen::Index b = 0; b < nc; ++b) {  // column-major fill
    const int m = set.cosine[b].r;
    if (b == 0 || set.cosine[b - 1].r != m) {
      for (int r = 0; r <= set.max_harmonic; ++r) {
        const double sign = (std::min(r, m) % 2 == 0) ? 1.0 : -1.0;
        fc[r] = (r == 0) ? x_powers(m) : x_powers(std::abs(m - r)) + sign * x_powers(m + r);
        fs[r] = x_powers(std::abs(m - r)) - sign * x_powers(m + r);
      }
    }
    const double* g = gamma_c.col(b).data();
    double* out = lc.col(b).data();
    for (Eigen::Index a = 0; a < nc; ++a) out[a] = fc[set.cosine[a].r] * g[a];
    if (m == 0) continue;
    const Eigen::Index bs = b - set.n_mean;  // sine column with the same (m, n)
    const double* gs = gamma_s.col(bs).data();
    double* outs = ls.col(bs).data();
    for (Eigen::Index a = 0; a < ns; ++a) outs[a] = fs[set.sine[a].r] * gs[a];
  }
}

}  // namespace rotorsim::inflow
