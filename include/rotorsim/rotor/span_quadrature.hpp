// Radial quadrature of the blade-element loads (set-up only): the element stations and the weight of
// each station in the span integrals of the modal forcing and the root loads (eq 80's integrals over
// [eR, R]). Two rules: the blade-element midpoint rule (weights = element widths, the usual choice and
// the paper's) and Gauss-Legendre (exact for polynomial load x shape products of degree <= 2n - 1).
#pragma once

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/gauss_legendre.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace rotorsim::rotor {

struct SpanQuadrature {
  std::vector<double> r_m;       // stations from the rotor centre, increasing
  std::vector<double> weight_m;  // weight of each station (m); they sum to the span covered
};

// Elements between consecutive edges (e.g. equal annuli): stations at the element centres, weights the
// element widths. Throws InputError unless the edges (>= 2) strictly increase.
inline SpanQuadrature midpoint_quadrature(const std::vector<double>& edges_m) {
  if (edges_m.size() < 2) throw InputError("span quadrature: expected at least 2 element edges");
  SpanQuadrature q;
  for (std::size_t j = 0; j + 1 < edges_m.size(); ++j) {
    if (!(edges_m[j + 1] > edges_m[j]))
      throw InputError("span quadrature: element edges must strictly increase (edge " + std::to_string(j + 1) + ")");
    q.r_m.push_back(0.5 * (edges_m[j] + edges_m[j + 1]));
    q.weight_m.push_back(edges_m[j + 1] - edges_m[j]);
  }
  return q;
}

// n equal-width elements on [root, tip].
inline SpanQuadrature uniform_midpoint_quadrature(double root_m, double tip_m, int n) {
  if (n < 1 || !(tip_m > root_m)) throw InputError("span quadrature: expected n >= 1 and tip > root");
  std::vector<double> edges(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j <= n; ++j) edges[static_cast<std::size_t>(j)] = root_m + (tip_m - root_m) * j / n;
  return midpoint_quadrature(edges);
}

// Gauss-Legendre nodes and weights on [root, tip] (n = 1..64).
inline SpanQuadrature gauss_quadrature(double root_m, double tip_m, int n) {
  if (n < 1 || n > 64 || !(tip_m > root_m)) throw InputError("span quadrature: expected 1 <= n <= 64 and tip > root");
  const math::GaussLegendreRule g = math::gauss_legendre(n, root_m, tip_m);
  SpanQuadrature q;
  for (int j = 0; j < n; ++j) {
    q.r_m.push_back(g.nodes(j));
    q.weight_m.push_back(g.weights(j));
  }
  return q;
}

}  // namespace rotorsim::rotor
