// Lagrangian modal analysis of a rotating nonuniform blade (paper §2.1): Rayleigh–Ritz on assumed
// functions, uncoupled flap, lag and torsion, giving K(Ω) q = ω² M q per degree of freedom.
// Energies (paper §2.1 states them in words, without equation numbers; x = r − e·R):
//   flap     T = ½∫m ẇ² dr,  U = ½∫EI_F w''² dr + ½∫T(r) w'² dr + ½K_β w'(e·R)²
//   lag      as flap with EI_L, K_ζ, minus the in-plane centrifugal softening ½Ω²∫m v² dr
//   torsion  T = ½∫I_θ θ̇² dr, U = ½∫GJ θ'² dr + ½Ω²∫(I_θ − 2I_ζζ) θ² dr (propeller moment) + ½K_θ θ(e·R)²
//   tension  T(r) = Ω² ∫_r^R m(ρ) ρ dρ, ρ from the rotor centre (so the root offset is included).
// Pretwist and c.g. offset do not enter: the paper's modal analysis is uncoupled (the rotor model keeps
// the inertial coupling), and the tension-torsion (trapeze) term is neglected.
#pragma once

#include "rotorsim/blade/blade_description.hpp"
#include "rotorsim/blade/blade_modes.hpp"
#include "rotorsim/blade/shape_functions.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>

namespace rotorsim::blade {

class ModalAnalysis {
 public:
  // Precomputes the Ω-independent matrices of each degree of freedom with `n_functions` assumed
  // functions (1..kMaxAssumedFunctions). Throws std::invalid_argument on a non-physical blade.
  explicit ModalAnalysis(const BladeDescription& blade, int n_functions = 20);

  const BladeDescription& blade() const { return blade_; }
  int n_functions() const { return n_functions_; }

  // First `n_modes` modes (1..n_functions) of every degree of freedom at rotor speed omega_rad_s >= 0.
  // frequency_per_rev is ω / reference_omega_rad_s (default: the blade's nominal speed).
  BladeModes solve(double omega_rad_s, int n_modes = 6) const;
  BladeModes solve(double omega_rad_s, int n_modes, double reference_omega_rad_s) const;
  ModeSet solve(Dof dof, double omega_rad_s, int n_modes, double reference_omega_rad_s) const;

  // M and K(Ω) = K0 + Ω² K2 in the assumed-function coordinates (Jacobi-scaled: diag(M) = 1).
  struct DofMatrices {
    std::shared_ptr<const AssumedFunctions> basis;
    Eigen::MatrixXd mass;        // M
    Eigen::MatrixXd stiffness0;  // K0: elastic strain energy and root spring
    Eigen::MatrixXd stiffness2;  // K2: centrifugal terms per Ω² (tension, lag softening, propeller moment)
    Eigen::VectorXd scale;       // coefficient of function k = scale(k) × scaled coordinate k
    Eigen::VectorXd tip;         // function values at the tip, and on a 201-point span grid (normalisation)
    Eigen::MatrixXd scan;
  };
  const DofMatrices& matrices(Dof dof) const { return dofs_[static_cast<std::size_t>(dof)]; }

 private:
  BladeDescription blade_;
  int n_functions_;
  std::array<DofMatrices, 3> dofs_;
};

}  // namespace rotorsim::blade
