// Small dense kernels of the inflow frame, private to src/inflow: the in-place inverse of the L(X) refresh
// (Gauss–Jordan with partial pivoting) and the matrix-vector product of the RK4 stages, forcing and inflow
// (paper eqs 13–16).
#pragma once

#include <Eigen/Core>

namespace rotorsim::inflow {

// Replaces `a` (square, column-major) by its inverse. `pivot` (size n) and `column` (size n) are
// caller-owned scratch, so nothing is allocated. Every inner loop runs down a contiguous column, which
// at the 20–60 row sizes of the inflow blocks is several times faster than Eigen's blocked LU followed
// by its triangular-solve inverse (n^3 multiply-adds either way). Deterministic: fixed loop order, no
// threading. Returns false when a pivot is exactly zero (singular matrix; `a` is then unspecified).
bool invert_in_place(Eigen::MatrixXd& a, Eigen::VectorXi& pivot, Eigen::VectorXd& column);

// y = A x for a column-major A (rows x cols, leading dimension = rows); y must not overlap A or x.
// Four columns per pass over y, so each y pair is loaded and stored once per four multiply-adds; at the
// 20–60 sizes here this needs about a quarter fewer instructions than Eigen's general gemv path, whose
// set-up and remainder handling dominate at these sizes. Summation order is fixed (column by column), so
// results are deterministic.
void matvec(const Eigen::MatrixXd& a, const double* x, double* y);

}  // namespace rotorsim::inflow
