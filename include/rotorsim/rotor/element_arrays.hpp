// Views of per-element 3-vectors as structure of arrays (x[0..n), y[0..n), z[0..n)), the layout of
// the rotor's load stage: n = N_blades x N_elements, blade-major (element j of blade i at i N_e + j).
// The caller owns the storage; a view never allocates.
#pragma once

#include <cstddef>
#include <vector>

namespace rotorsim::rotor {

struct ElementVectorsIn {
  const double* x;
  const double* y;
  const double* z;
};

struct ElementVectorsOut {
  double* x;
  double* y;
  double* z;
};

// Storage for n vectors (set-up only) with its two views.
struct ElementVectorStore {
  std::vector<double> x, y, z;
  ElementVectorStore() = default;
  explicit ElementVectorStore(std::size_t n) : x(n, 0.0), y(n, 0.0), z(n, 0.0) {}
  ElementVectorsIn in() const { return {x.data(), y.data(), z.data()}; }
  ElementVectorsOut out() { return {x.data(), y.data(), z.data()}; }
};

}  // namespace rotorsim::rotor
