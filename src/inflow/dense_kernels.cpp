// Gauss–Jordan inverse with partial pivoting, in place, and the column-blocked matrix-vector product
// (see dense_kernels.hpp).
#include "dense_kernels.hpp"

#include <cmath>
#include <utility>

namespace rotorsim::inflow {

bool invert_in_place(Eigen::MatrixXd& a, Eigen::VectorXi& pivot, Eigen::VectorXd& column) {
  const Eigen::Index n = a.rows();
  double* const d = a.data();
  double* const tw = column.data();
  for (Eigen::Index k = 0; k < n; ++k) {
    double* const ck = d + k * n;
    Eigen::Index p = k;
    double big = std::abs(ck[k]);
    for (Eigen::Index i = k + 1; i < n; ++i)
      if (std::abs(ck[i]) > big) {
        big = std::abs(ck[i]);
        p = i;
      }
    pivot(k) = static_cast<int>(p);
    if (big == 0.0) return false;
    if (p != k)
      for (Eigen::Index j = 0; j < n; ++j) std::swap(d[j * n + k], d[j * n + p]);
    // Row k scaled by 1/pivot; column k becomes the multipliers, the new column k is -t/pivot (1/pivot on
    // the diagonal), which the update below produces from the zeroed column with A(k, k) = 1/pivot.
    const double inv = 1.0 / ck[k];
    for (Eigen::Index i = 0; i < n; ++i) {
      tw[i] = ck[i];
      ck[i] = 0.0;
    }
    tw[k] = 0.0;
    ck[k] = 1.0;
    for (Eigen::Index j = 0; j < n; ++j) d[j * n + k] *= inv;
    {
      // Column updates, two columns per pass so each multiplier pair is loaded once for two updates; a
      // pair whose row-k entries are both zero is left alone (exact: x - t*0 = x), which skips work while
      // the structural zeros of Gamma (r + m odd, |j - n| != 1) survive. The multipliers are read-only here.
      const double* __restrict t = tw;
      Eigen::Index j = 0;
      for (; j + 2 <= n; j += 2) {
        double* __restrict c0 = d + j * n;
        double* __restrict c1 = c0 + n;
        const double f0 = c0[k], f1 = c1[k];
        if (f0 == 0.0 && f1 == 0.0) continue;
        for (Eigen::Index i = 0; i < n; ++i) {
          c0[i] -= t[i] * f0;
          c1[i] -= t[i] * f1;
        }
      }
      if (j < n) {
        double* __restrict c0 = d + j * n;
        const double f0 = c0[k];
        if (f0 != 0.0)
          for (Eigen::Index i = 0; i < n; ++i) c0[i] -= t[i] * f0;
      }
    }
  }
  // The row interchanges made the inverse of P A = A^-1 P^T: undo them as column swaps, last first.
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    const Eigen::Index p = pivot(k);
    if (p != k)
      for (Eigen::Index i = 0; i < n; ++i) std::swap(d[k * n + i], d[p * n + i]);
  }
  return true;
}

void matvec(const Eigen::MatrixXd& a, const double* x, double* __restrict y) {
  const Eigen::Index n = a.rows(), m = a.cols();
  const double* const d = a.data();
  if (m == 0) {
    for (Eigen::Index i = 0; i < n; ++i) y[i] = 0.0;
    return;
  }
  Eigen::Index j = 0;
  if (m >= 4) {
    const double* __restrict a0 = d;
    const double* __restrict a1 = d + n;
    const double* __restrict a2 = d + 2 * n;
    const double* __restrict a3 = d + 3 * n;
    const double x0 = x[0], x1 = x[1], x2 = x[2], x3 = x[3];
    for (Eigen::Index i = 0; i < n; ++i) y[i] = a0[i] * x0 + a1[i] * x1 + a2[i] * x2 + a3[i] * x3;
    j = 4;
  } else {
    const double* __restrict a0 = d;
    const double x0 = x[0];
    for (Eigen::Index i = 0; i < n; ++i) y[i] = a0[i] * x0;
    j = 1;
  }
  for (; j + 4 <= m; j += 4) {
    const double* __restrict a0 = d + j * n;
    const double* __restrict a1 = a0 + n;
    const double* __restrict a2 = a1 + n;
    const double* __restrict a3 = a2 + n;
    const double x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
    for (Eigen::Index i = 0; i < n; ++i) y[i] = y[i] + a0[i] * x0 + a1[i] * x1 + a2[i] * x2 + a3[i] * x3;
  }
  for (; j < m; ++j) {
    const double* __restrict a0 = d + j * n;
    const double x0 = x[j];
    for (Eigen::Index i = 0; i < n; ++i) y[i] += a0[i] * x0;
  }
}

}  // namespace rotorsim::inflow
