// Brackets on the aerofoil-table grids shared by the static table and the Leishman-Beddoes node data:
// alpha periodic over [-pi, pi] with an O(1) cell index (the grid may be non-uniform), Mach held at
// the first/last row. Built at set-up; brackets are inline and allocation-free (hot path).
#pragma once

#include "rotorsim/math/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotorsim::aero {

struct Bracket {
  std::size_t i;  // lower node
  double t;       // fraction toward node i + 1, in [0, 1]
};

inline double wrap_pi(double a) noexcept {
  if (a < -math::kPi || a >= math::kPi) a -= math::kTwoPi * std::floor((a + math::kPi) / math::kTwoPi);
  return a;
}

// Strictly increasing nodes from -pi to pi. A uniform array of cells no wider than the smallest
// node spacing (at most 65536 of them) stores the node at or below each cell start, so a bracket
// is one multiply, one load and at most a few forward steps instead of a bisection.
class AlphaGrid {
 public:
  AlphaGrid() = default;
  explicit AlphaGrid(std::vector<double> nodes) : x_(std::move(nodes)) {
    double h = math::kTwoPi;
    for (std::size_t i = 1; i < x_.size(); ++i) h = std::min(h, x_[i] - x_[i - 1]);
    const std::size_t n_cells = std::min<std::size_t>(65536, static_cast<std::size_t>(std::ceil(math::kTwoPi / h)));
    inv_h_ = static_cast<double>(n_cells) / math::kTwoPi;
    cell_.resize(n_cells);
    std::size_t i = 0;
    for (std::size_t k = 0; k < n_cells; ++k) {
      const double start = -math::kPi + static_cast<double>(k) / inv_h_;
      while (i + 2 < x_.size() && x_[i + 1] <= start) ++i;
      cell_[k] = static_cast<std::uint32_t>(i);
    }
    inv_dx_.resize(x_.size() - 1);
    for (std::size_t j = 0; j + 1 < x_.size(); ++j) inv_dx_[j] = 1.0 / (x_[j + 1] - x_[j]);
  }

  // alpha wrapped into [-pi, pi) (any finite input).
  Bracket bracket(double alpha_rad) const noexcept {
    double a = wrap_pi(alpha_rad);
    if (!(a >= x_.front())) a = x_.front();  // rounding of the wrap (and NaN) land on the first node
    std::size_t k = static_cast<std::size_t>((a + math::kPi) * inv_h_);
    if (k >= cell_.size()) k = cell_.size() - 1;
    std::size_t i = cell_[k];
    while (i + 2 < x_.size() && x_[i + 1] <= a) ++i;
    const double t = (a - x_[i]) * inv_dx_[i];  // a multiply: the division is done once per cell at set-up
    return {i, std::min(t, 1.0)};
  }

  const std::vector<double>& nodes() const { return x_; }
  // The O(1) index itself, for kernels that evaluate bracket() lane-wise (LbBatch).
  const std::vector<double>& inv_dx() const { return inv_dx_; }
  const std::vector<std::uint32_t>& cells() const { return cell_; }
  double inv_cell_width() const { return inv_h_; }

 private:
  std::vector<double> x_;
  std::vector<double> inv_dx_;  // 1 / (x[i + 1] - x[i])
  std::vector<std::uint32_t> cell_;
  double inv_h_ = 0.0;
};

// The same O(1) bracket for a short increasing grid held at its end values outside (Mach rows, the
// Mach points of a parameter set): cells over [front, back] no wider than the smallest spacing store the
// node at or below each cell start, so a step finds its Mach interval without a scan or a division.
// Same values as bracket_clamped up to the rounding of t.
class ClampedGrid {
 public:
  ClampedGrid() = default;
  explicit ClampedGrid(const std::vector<double>& nodes) : x_(nodes) {
    if (x_.size() < 2) {  // a single point: every value maps onto it
      x_.assign(2, x_.empty() ? 0.0 : x_.front());
      x_.back() += 1.0;
    }
    double h = x_.back() - x_.front();
    for (std::size_t i = 1; i < x_.size(); ++i) h = std::min(h, x_[i] - x_[i - 1]);
    const double span = x_.back() - x_.front();
    const std::size_t n_cells = std::min<std::size_t>(4096, static_cast<std::size_t>(std::ceil(span / h)) + 1);
    inv_h_ = static_cast<double>(n_cells) / span;
    cell_.resize(n_cells);
    std::size_t i = 0;
    for (std::size_t k = 0; k < n_cells; ++k) {
      const double start = x_.front() + static_cast<double>(k) / inv_h_;
      while (i + 2 < x_.size() && x_[i + 1] <= start) ++i;
      cell_[k] = static_cast<std::uint32_t>(i);
    }
    inv_dx_.resize(x_.size() - 1);
    for (std::size_t j = 0; j + 1 < x_.size(); ++j) inv_dx_[j] = 1.0 / (x_[j + 1] - x_[j]);
  }

  Bracket bracket(double v) const noexcept {
    if (!(v > x_.front())) return {0, 0.0};
    if (v >= x_.back()) return {x_.size() - 2, 1.0};
    std::size_t k = static_cast<std::size_t>((v - x_.front()) * inv_h_);
    if (k >= cell_.size()) k = cell_.size() - 1;
    std::size_t i = cell_[k];
    while (i + 2 < x_.size() && x_[i + 1] <= v) ++i;
    return {i, std::min((v - x_[i]) * inv_dx_[i], 1.0)};
  }

  // The grid as used (a single point is widened to two) and its O(1) index, for lane-wise kernels.
  const std::vector<double>& nodes() const { return x_; }
  const std::vector<double>& inv_dx() const { return inv_dx_; }
  const std::vector<std::uint32_t>& cells() const { return cell_; }
  double inv_cell_width() const { return inv_h_; }

 private:
  std::vector<double> x_, inv_dx_;
  std::vector<std::uint32_t> cell_;
  double inv_h_ = 0.0;
};

// Mach held at the end rows outside the table (the table's documented behaviour); a few rows, so a
// forward scan.
inline Bracket bracket_clamped(const std::vector<double>& grid, double v) noexcept {
  const std::size_t n = grid.size();
  if (!(v > grid.front())) return {0, 0.0};
  if (v >= grid.back()) return {n - 2, 1.0};
  std::size_t i = 0;
  while (grid[i + 1] < v) ++i;
  return {i, (v - grid[i]) / (grid[i + 1] - grid[i])};
}

}  // namespace rotorsim::aero
