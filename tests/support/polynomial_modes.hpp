// Shared by the rotor load-stage tests and benchmark: a ShapeTable of polynomial "modes"
// ((r - root)/(tip - root))^(k+1), k = 0..n-1, at the given stations (slopes and curvatures zero).
#pragma once

#include "rotorsim/blade/blade_modes.hpp"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace rotorsim::test {

inline blade::ShapeTable polynomial_modes(const std::vector<double>& r, int n_modes, double root_m, double tip_m) {
  blade::ShapeTable t;
  t.r_m = r;
  t.value.resize(static_cast<Eigen::Index>(r.size()), n_modes);
  for (std::size_t j = 0; j < r.size(); ++j)
    for (int k = 0; k < n_modes; ++k)
      t.value(static_cast<Eigen::Index>(j), k) = std::pow((r[j] - root_m) / (tip_m - root_m), k + 1);
  t.slope_per_m = Eigen::MatrixXd::Zero(t.value.rows(), t.value.cols());
  t.curvature_per_m2 = t.slope_per_m;
  return t;
}

}  // namespace rotorsim::test
