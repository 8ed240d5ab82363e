// Result of the modal analysis: natural frequencies, generalised masses and mode shapes of one
// degree of freedom, sampleable (value, slope, curvature) at any radial station without allocating.
#pragma once

#include "rotorsim/blade/blade_description.hpp"
#include "rotorsim/blade/shape_functions.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace rotorsim::blade {

// How a mode shape is scaled. Sign: the normalising value is positive.
enum class Normalisation {
  TipUnity,  // φ(R) = +1: the modal coordinate is the tip deflection (m) or tip twist (rad)
  MaxUnity,  // used only when |φ(R)| < 1e-3 max|φ|: the largest |φ| on the span is +1
};
const char* to_string(Normalisation n);

struct Mode {
  Dof dof;
  int number;                  // 1 = lowest
  double frequency_rad_s;
  double frequency_per_rev;    // ω / Ω_reference (the nominal rotor speed; defined at Ω = 0 too)
  // ∫ m φ² dr (kg) for flap and lag; ∫ I_θ φ² dr (kg m²) for torsion, with the shape normalised below.
  double generalised_mass;
  Normalisation normalisation;
};

// φ, dφ/dr and d²φ/dr² of one mode at one station (φ dimensionless: deflection per unit modal coordinate).
struct ShapeSample {
  double value;
  double slope_per_m;
  double curvature_per_m2;
};

// Mode shapes sampled at a list of stations: (station, mode) matrices.
struct ShapeTable {
  std::vector<double> r_m;
  Eigen::MatrixXd value, slope_per_m, curvature_per_m2;
};

class ModeSet {
 public:
  ModeSet() = default;
  ModeSet(Dof dof, std::shared_ptr<const AssumedFunctions> basis, double root_offset_m, double span_m,
          Eigen::MatrixXd coefficients, std::vector<Mode> modes);

  Dof dof() const { return dof_; }
  int size() const { return static_cast<int>(modes_.size()); }
  const Mode& mode(int i) const { return modes_[static_cast<std::size_t>(i)]; }
  const std::vector<Mode>& modes() const { return modes_; }
  int n_functions() const { return static_cast<int>(coefficients_.rows()); }
  const AssumedFunctions& basis() const { return *basis_; }
  // Assumed-function coefficients of each mode (column i = mode i), shape already normalised.
  const Eigen::MatrixXd& coefficients() const { return coefficients_; }

  // Mode `i` (0-based) at r_m ∈ [e·R, R] measured from the rotor centre. Allocates nothing.
  ShapeSample sample(int i, double r_m) const;
  // Every mode at every station (set-up use).
  ShapeTable sample(const std::vector<double>& r_m) const;

 private:
  Dof dof_ = Dof::Flap;
  std::shared_ptr<const AssumedFunctions> basis_;  // shared with the analysis; immutable
  double root_offset_m_ = 0.0;
  double span_m_ = 1.0;
  Eigen::MatrixXd coefficients_;
  std::vector<Mode> modes_;
};

struct BladeModes {
  double omega_rad_s;
  double reference_omega_rad_s;
  std::array<ModeSet, 3> sets;  // indexed by Dof
  const ModeSet& operator[](Dof d) const { return sets[static_cast<std::size_t>(d)]; }
};

}  // namespace rotorsim::blade
