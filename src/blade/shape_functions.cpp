// Flexibility-weighted integrated Legendre assumed functions (paper §2.1 "finite series of assumed
// deformation functions"). With f_k(s) = P_k(2s−1)·S₀/S(s):
//   bending  w_k'' = f_k, w_k' = ∫₀^ξ f_k, w_k = ∫₀^ξ (ξ − s) f_k ds = ξ w_k' − ∫₀^ξ s f_k ds;
//   torsion  θ_k' = f_k, θ_k = ∫₀^ξ f_k, θ_k'' = 2 P_k'(2ξ−1) S₀/S + P_k (S₀/S)'.
// Prefix integrals to every sub-interval edge are precomputed; the last partial interval is integrated
// by Gauss–Legendre at each evaluation.
#include "rotorsim/blade/shape_functions.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace rotorsim::blade {

namespace {

constexpr int kTerms = kMaxAssumedFunctions + 2;
// Gauss points per sub-interval: exact for the degree <= 2·48 polynomial factor, and 1/S (S varying by
// at most 2× in a sub-interval, so its pole lies ≥ one interval length away) converges to rounding.
constexpr int kGauss = 56;

// P_0..P_m and P'_0..P'_m at t by the three-term recurrences.
void legendre(double t, int m, double* P, double* dP) {
  P[0] = 1.0;
  dP[0] = 0.0;
  if (m >= 1) {
    P[1] = t;
    dP[1] = 1.0;
  }
  for (int k = 1; k < m; ++k) {
    P[k + 1] = ((2.0 * k + 1.0) * t * P[k] - k * P[k - 1]) / (k + 1.0);
    dP[k + 1] = dP[k - 1] + (2.0 * k + 1.0) * P[k];  // (2k+1) P_k = P'_{k+1} − P'_{k−1}
  }
}

}  // namespace

AssumedFunctions::AssumedFunctions(BasisKind kind, int n, const std::vector<double>& r_m,
                                   const std::vector<double>& stiffness)
    : kind_(kind), n_(n), rule_(math::gauss_legendre(kGauss, 0.0, 1.0)) {
  if (n < 1 || n > kMaxAssumedFunctions) throw std::invalid_argument("AssumedFunctions: n out of range");
  if (r_m.size() < 2 || stiffness.size() != r_m.size())
    throw std::invalid_argument("AssumedFunctions: table sizes differ");
  const bool rigid_first = kind == BasisKind::BendingHinged || kind == BasisKind::TorsionFree;
  n_weighted_ = rigid_first ? n - 1 : n;
  s0_ = stiffness.front();
  const double e = r_m.front(), L = r_m.back() - r_m.front();
  edges_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < r_m.size(); ++i) {
    const double a = stiffness[i], b = stiffness[i + 1];
    const double ratio = std::max(a, b) / std::min(a, b);
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::log(ratio) / std::log(2.0) - 1e-12)));
    // Split where S = a (b/a)^(p/pieces): a geometric ladder, so S changes by <= 2× in every piece.
    double s_prev = a;
    for (int p = 1; p <= pieces; ++p) {
      const double s_next = p == pieces ? b : a * std::pow(b / a, static_cast<double>(p) / pieces);
      const double f = (s_next - a) / (b - a);
      s_lo_.push_back(s_prev);
      s_hi_.push_back(s_next);
      edges_.push_back(p == pieces ? (r_m[i + 1] - e) / L : (r_m[i] + f * (r_m[i + 1] - r_m[i]) - e) / L);
      s_prev = s_next;
    }
  }
  edges_.back() = 1.0;
  const std::size_t m = s_lo_.size();
  const int nw = std::max(n_weighted_, 1);
  prefix0_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m + 1), nw);
  prefix1_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m + 1), nw);
  std::array<double, kTerms> I0{}, I1{};
  for (std::size_t j = 0; j < m; ++j) {
    I0.fill(0.0);
    I1.fill(0.0);
    if (n_weighted_ > 0) partial(j, edges_[j + 1], I0.data(), I1.data());
    for (int k = 0; k < n_weighted_; ++k) {
      prefix0_(static_cast<Eigen::Index>(j + 1), k) = prefix0_(static_cast<Eigen::Index>(j), k) + I0[k];
      prefix1_(static_cast<Eigen::Index>(j + 1), k) = prefix1_(static_cast<Eigen::Index>(j), k) + I1[k];
    }
  }
}

double AssumedFunctions::weight(std::size_t j, double xi) const {
  const double a = edges_[j], b = edges_[j + 1];
  return s0_ / (s_lo_[j] + (xi - a) / (b - a) * (s_hi_[j] - s_lo_[j]));
}

void AssumedFunctions::partial(std::size_t j, double xi, double* I0, double* I1) const {
  const double a = edges_[j], h = xi - a;
  if (h <= 0.0) return;
  std::array<double, kTerms> P{}, dP{};
  for (Eigen::Index g = 0; g < rule_.nodes.size(); ++g) {
    const double s = a + rule_.nodes(g) * h, w = rule_.weights(g) * h * weight(j, s);
    legendre(2.0 * s - 1.0, n_weighted_, P.data(), dP.data());
    for (int k = 0; k < n_weighted_; ++k) {
      I0[k] += w * P[k];
      I1[k] += w * s * P[k];
    }
  }
}

void AssumedFunctions::evaluate(double xi, double* value, double* d1, double* d2) const {
  const int off = n_ - n_weighted_;
  if (off == 1) {
    // The rigid rotation: ξ (hinge) or 1 (pitch on the control spring).
    const bool hinge = kind_ == BasisKind::BendingHinged;
    value[0] = hinge ? xi : 1.0;
    d1[0] = hinge ? 1.0 : 0.0;
    d2[0] = 0.0;
  }
  if (n_weighted_ == 0) return;
  const auto it = std::upper_bound(edges_.begin(), edges_.end(), xi);
  const std::size_t j = std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - edges_.begin() - 1, 0)),
                                 s_lo_.size() - 1);
  std::array<double, kTerms> I0{}, I1{}, P{}, dP{};
  partial(j, xi, I0.data(), I1.data());
  legendre(2.0 * xi - 1.0, n_weighted_, P.data(), dP.data());
  const double w = weight(j, xi);
  const auto J = static_cast<Eigen::Index>(j);
  const bool bending = kind_ == BasisKind::BendingClamped || kind_ == BasisKind::BendingHinged;
  // d(S₀/S)/dξ on this sub-interval (S linear in ξ).
  const double dS = (s_hi_[j] - s_lo_[j]) / (edges_[j + 1] - edges_[j]);
  const double dw = -w * w * dS / s0_;
  for (int k = 0; k < n_weighted_; ++k) {
    const double F0 = prefix0_(J, k) + I0[k], F1 = prefix1_(J, k) + I1[k];
    if (bending) {
      value[off + k] = xi * F0 - F1;
      d1[off + k] = F0;
      d2[off + k] = P[k] * w;
    } else {
      value[off + k] = F0;
      d1[off + k] = P[k] * w;
      d2[off + k] = 2.0 * dP[k] * w + P[k] * dw;
    }
  }
}

}  // namespace rotorsim::blade
