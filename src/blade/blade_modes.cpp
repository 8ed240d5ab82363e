// Mode-shape sampling: the normalised assumed-function series evaluated at arbitrary radial stations.
#include "rotorsim/blade/blade_modes.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace rotorsim::blade {

const char* to_string(Normalisation n) { return n == Normalisation::TipUnity ? "tip_unity" : "max_unity"; }

ModeSet::ModeSet(Dof dof, std::shared_ptr<const AssumedFunctions> basis, double root_offset_m, double span_m,
                 Eigen::MatrixXd coefficients, std::vector<Mode> modes)
    : dof_(dof), basis_(std::move(basis)), root_offset_m_(root_offset_m), span_m_(span_m),
      coefficients_(std::move(coefficients)), modes_(std::move(modes)) {}

ShapeSample ModeSet::sample(int i, double r_m) const {
  const double xi = (r_m - root_offset_m_) / span_m_;
  // Stations a rounding error outside the blade are accepted; anything else is a caller's bug.
  if (!(xi >= -1e-12 && xi <= 1.0 + 1e-12) || i < 0 || i >= size())
    throw std::out_of_range("ModeSet::sample: station " + std::to_string(r_m) + " m or mode " +
                            std::to_string(i) + " outside the blade");
  const double x = xi < 0.0 ? 0.0 : (xi > 1.0 ? 1.0 : xi);
  const int n = n_functions();
  std::array<double, kMaxAssumedFunctions> v, d1, d2;
  basis_->evaluate(x, v.data(), d1.data(), d2.data());
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double c = coefficients_(k, i);
    s0 += c * v[static_cast<std::size_t>(k)];
    s1 += c * d1[static_cast<std::size_t>(k)];
    s2 += c * d2[static_cast<std::size_t>(k)];
  }
  return {s0, s1 / span_m_, s2 / (span_m_ * span_m_)};
}

ShapeTable ModeSet::sample(const std::vector<double>& r_m) const {
  const auto ns = static_cast<Eigen::Index>(r_m.size());
  ShapeTable t{r_m, Eigen::MatrixXd(ns, size()), Eigen::MatrixXd(ns, size()), Eigen::MatrixXd(ns, size())};
  for (Eigen::Index s = 0; s < ns; ++s)
    for (int i = 0; i < size(); ++i) {
      const ShapeSample p = sample(i, r_m[static_cast<std::size_t>(s)]);
      t.value(s, i) = p.value;
      t.slope_per_m(s, i) = p.slope_per_m;
      t.curvature_per_m2(s, i) = p.curvature_per_m2;
    }
  return t;
}

}  // namespace rotorsim::blade
