// Closed-form Peters–He matrices: apparent mass K_n^m, the coefficients Gamma_jn^rm and the skewed-wake
// inflow gain matrices L^c(X), L^s(X) of paper eqs 14–15 (He's closed form, peters_he_inflow.md §4.1, §4.5).
#pragma once

#include "rotorsim/inflow/state_set.hpp"

#include <Eigen/Core>

namespace rotorsim::inflow {

// K_n^m = (2/pi) H_n^m (diagonal of M^c and M^s, eqs 14–15).
double apparent_mass(int m, int n);

// Gamma_jn^rm: response (r, j) to load (m, n).
double gamma_coefficient(int r, int j, int m, int n);

// Gamma matrices of the cosine and sine sets (X-independent part of L).
Eigen::MatrixXd gamma_matrix(const std::vector<HarmonicIndex>& set);

// Fills Lc and Ls (already sized to the cosine / sine set) at skew parameter X in [0, 1]:
//   L^c row r = 0: X^m Gamma; rows r >= 1: [X^|m-r| + (-1)^min(r,m) X^(m+r)] Gamma;
//   L^s:           [X^|m-r| - (-1)^min(r,m) X^(m+r)] Gamma.
// Allocation-free; `x_powers` must hold at least 2M+1 entries of scratch.
void fill_gain_matrices(const StateSet& set, const Eigen::MatrixXd& gamma_c, const Eigen::MatrixXd& gamma_s,
                        double x, Eigen::VectorXd& x_powers, Eigen::MatrixXd& lc, Eigen::MatrixXd& ls);

}  // namespace rotorsim::inflow
