// Table lookup: 1-D and 2-D (bilinear) interpolation on strictly increasing grids with an explicit
// out-of-range policy, and periodic interpolation in azimuth on a uniform grid over [0, 2 pi).
// Tables are built at set-up; lookups allocate nothing.
#pragma once

#include "rotorsim/math/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim::math {

// Clamp: hold the end values outside the grid. Error: throw std::out_of_range (boundary use only).
enum class OutOfRange { Clamp, Error };

namespace detail {
inline void check_grid(const std::vector<double>& x, const char* what) {
  if (x.size() < 2) throw std::invalid_argument(std::string(what) + ": a table needs at least 2 grid points");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      throw std::invalid_argument(std::string(what) + ": grid not strictly increasing at index " + std::to_string(i));
}
// Index i with x[i] <= v <= x[i+1] and the fraction t in [0, 1] (after the policy is applied).
inline std::size_t bracket(const std::vector<double>& x, double v, OutOfRange policy, double& t) {
  const std::size_t n = x.size();
  if (!(v >= x.front() && v <= x.back())) {
    if (policy == OutOfRange::Error || std::isnan(v))
      throw std::out_of_range("table lookup at " + std::to_string(v) + " outside [" + std::to_string(x.front()) +
                              ", " + std::to_string(x.back()) + "]");
    v = std::clamp(v, x.front(), x.back());
  }
  std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  i = (i == 0) ? 0 : std::min(i - 1, n - 2);
  t = (v - x[i]) / (x[i + 1] - x[i]);
  return i;
}
}  // namespace detail

class Table1D {
 public:
  Table1D(std::vector<double> x, std::vector<double> y, OutOfRange policy = OutOfRange::Clamp)
      : x_(std::move(x)), y_(std::move(y)), policy_(policy) {
    detail::check_grid(x_, "Table1D");
    if (y_.size() != x_.size()) throw std::invalid_argument("Table1D: x and y differ in length");
  }
  double operator()(double v) const {
    double t;
    const std::size_t i = detail::bracket(x_, v, policy_, t);
    return y_[i] + t * (y_[i + 1] - y_[i]);
  }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_;
  OutOfRange policy_;
};

// values are row-major: value(ix, iy) = values[ix * ny + iy].
class Table2D {
 public:
  Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values,
          OutOfRange policy = OutOfRange::Clamp)
      : x_(std::move(x)), y_(std::move(y)), v_(std::move(values)), policy_(policy) {
    detail::check_grid(x_, "Table2D (x)");
    detail::check_grid(y_, "Table2D (y)");
    if (v_.size() != x_.size() * y_.size()) throw std::invalid_argument("Table2D: values size is not nx * ny");
  }
  double operator()(double xv, double yv) const {
    double tx, ty;
    const std::size_t i = detail::bracket(x_, xv, policy_, tx);
    const std::size_t j = detail::bracket(y_, yv, policy_, ty);
    const std::size_t ny = y_.size();
    const double v00 = v_[i * ny + j], v01 = v_[i * ny + j + 1];
    const double v10 = v_[(i + 1) * ny + j], v11 = v_[(i + 1) * ny + j + 1];
    return (1 - tx) * ((1 - ty) * v00 + ty * v01) + tx * ((1 - ty) * v10 + ty * v11);
  }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_, v_;
  OutOfRange policy_;
};

// Wraps an angle into [0, 2 pi).
inline double wrap_two_pi(double a) {
  double w = std::fmod(a, kTwoPi);
  if (w < 0) w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w;
}

// Linear interpolation of samples y[k] at psi_k = 2 pi k / n (k = 0..n-1), periodic in psi.
inline double interp_periodic(const double* y, std::size_t n, double psi_rad) {
  const double s = wrap_two_pi(psi_rad) * (static_cast<double>(n) / kTwoPi);
  std::size_t k = static_cast<std::size_t>(s);
  if (k >= n) k = n - 1;
  const double t = s - static_cast<double>(k);
  const std::size_t k1 = (k + 1 == n) ? 0 : k + 1;
  return y[k] + t * (y[k1] - y[k]);
}

}  // namespace rotorsim::math
