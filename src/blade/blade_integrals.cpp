// Blade mass and mass moments (exact for linear-between-rows tables) and the Lock number.
#include "rotorsim/blade/blade_integrals.hpp"

#include "rotorsim/math/gauss_legendre.hpp"

#include <cmath>

namespace rotorsim::blade {

BladeIntegrals blade_integrals(const BladeDescription& b) {
  const auto& s = b.stations;
  // Integrands are at most cubic in r on each row interval: 2 Gauss points are exact.
  const math::GaussLegendreRule unit = math::gauss_legendre(2, 0.0, 1.0);
  BladeIntegrals out{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i + 1 < s.r_m.size(); ++i) {
    const double a = s.r_m[i], h = s.r_m[i + 1] - s.r_m[i];
    for (Eigen::Index g = 0; g < unit.nodes.size(); ++g) {
      const double t = unit.nodes(g), w = unit.weights(g) * h;
      const double r = a + t * h;
      const double m = s.mass_kg_per_m[i] + t * (s.mass_kg_per_m[i + 1] - s.mass_kg_per_m[i]);
      const double x = r - b.root_offset_m;
      out.mass_kg += w * m;
      out.first_moment_kg_m += w * m * r;
      out.flap_inertia_kg_m2 += w * m * r * r;
      out.hinge_inertia_kg_m2 += w * m * x * x;
    }
  }
  return out;
}

double lock_number(double rho, double a, double c, double R, double I_beta) {
  return rho * a * c * std::pow(R, 4) / I_beta;
}

}  // namespace rotorsim::blade
