// Assumed deformation functions of the Lagrangian modal analysis (paper §2.1), on ξ = (r − e·R)/(R − e·R).
// Flexibility-weighted integrated Legendre functions: the highest derivative is P_k(2ξ−1)·S₀/S(ξ), with S the
// blade's bending (EI) or torsional (GJ) stiffness, so a step or kink in the stiffness table is represented
// exactly by every function (the internal moment S·w'' stays polynomial) and the series converges fast on
// nonuniform blades; for a uniform blade they are the plain integrated Legendre polynomials. The root
// conditions hold exactly. Evaluation allocates nothing.
#pragma once

#include "rotorsim/math/gauss_legendre.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotorsim::blade {

// Highest number of assumed functions per degree of freedom.
inline constexpr int kMaxAssumedFunctions = 48;

enum class BasisKind {
  BendingClamped,  // w(0) = w'(0) = 0:  w''_k = P_k(2ξ−1) S₀/S(ξ), k = 0..n−1
  BendingHinged,   // w(0) = 0: the rigid rotation ξ, then n−1 clamped functions
  TorsionFixed,    // θ(0) = 0: θ'_k = P_k(2ξ−1) S₀/S(ξ)
  TorsionFree,     // root on a spring: the rigid rotation 1, then n−1 fixed functions
};

class AssumedFunctions {
 public:
  // `r_m` and `stiffness` are the blade table (stiffness linear between rows); r_m.front() is the root.
  AssumedFunctions(BasisKind kind, int n, const std::vector<double>& r_m, const std::vector<double>& stiffness);

  BasisKind kind() const { return kind_; }
  int size() const { return n_; }
  // Edges in ξ of the integration sub-intervals: the table rows, with intervals split so the stiffness
  // varies by at most a factor 2 within each (keeps Gauss quadrature of 1/S converged to rounding).
  const std::vector<double>& edges() const { return edges_; }

  // value[k], d1[k] = d/dξ and d2[k] = d²/dξ² of the n functions at ξ ∈ [0, 1] (arrays of at least n).
  void evaluate(double xi, double* value, double* d1, double* d2) const;

 private:
  double weight(std::size_t j, double xi) const;  // S₀/S(ξ) on sub-interval j
  // ∫_{a_j}^{xi} P_k w ds and ∫_{a_j}^{xi} s P_k w ds for the weighted family, added into I0, I1.
  void partial(std::size_t j, double xi, double* I0, double* I1) const;

  BasisKind kind_;
  int n_;
  int n_weighted_;  // functions generated from P_k (n, or n − 1 after the rigid rotation)
  double s0_;       // reference stiffness: the root value
  std::vector<double> edges_, s_lo_, s_hi_;  // sub-interval edges and stiffness at their ends
  Eigen::MatrixXd prefix0_, prefix1_;        // (edge j, k): ∫₀^{edge_j} P_k w ds and ∫₀^{edge_j} s P_k w ds
  math::GaussLegendreRule rule_;             // on [0, 1]
};

}  // namespace rotorsim::blade
