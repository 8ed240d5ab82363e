// Generalised (modal) forces of the elastic rotor: the loads per unit span of every element projected
// on the flap, lag and torsion mode shapes sampled at the element stations (blade::ShapeTable, sampled
// once at set-up), all blades at once. Allocation-free after set-up.
//
// Sign conventions (one place; the modal coordinates of the blade module are deflections per unit q):
//   flap     w_F along +z_A  (up, eq 60: z = (r - eR) sin beta)
//   lag      w_L along -y_A  (lag back, against the rotation: eq 60 y = -(r - eR) sin zeta)
//   torsion  theta_T about +x_A (nose-up)
// The generalised force of mode k of DOF d is the virtual work of the loads on a unit q_k, with the
// station quadrature (weights w_j, rotor/span_quadrature.hpp):
//   Q_F,k = sum_j w_j phi_F,k(r_j)   f_z^A(r_j)
//   Q_L,k = sum_j w_j phi_L,k(r_j) (-f_y^A(r_j))
//   Q_T,k = sum_j w_j phi_T,k(r_j)   m_x^A(r_j)
// Why A and these components: the modes come from the linear analysis of the undeformed blade
// (blade/modal_analysis.hpp), whose displacement directions are fixed in A_i: a unit flap coordinate
// moves a station by phi_F e_z^A, a unit lag coordinate by -phi_L e_y^A, a unit torsion coordinate
// turns it by phi_T about e_x^A, so the virtual work is f^A . delta u^A + m^A . delta theta^A. The
// loads must therefore be resolved in A_i (rotate_b_to_A; a load still in b would mix flap and lag by
// the section pitch). f_x^A (radial) does no work on these modes: the centrifugal stiffening it causes
// is in the modal frequencies already.
// Units: Q_F, Q_L in N (per m of tip deflection: the shapes are dimensionless), Q_T in N m.
//
// What to project is the caller's decision: the modal equation M (q'' + 2 zeta w q' + w^2 q) = Q already
// carries the inertia of the elastic motion along the mode (M q'') and the centrifugal stiffness
// (w^2), so an inertial load that contains them (a_p of the kinematics includes the elastic
// acceleration) must not be projected whole or those terms count twice. The projection is linear, so
// aerodynamic and inertial loads may be projected separately (two calls) and combined as needed.
#pragma once

#include "rotorsim/blade/blade_modes.hpp"
#include "rotorsim/rotor/element_arrays.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace rotorsim::rotor {

class ModalForcing {
 public:
  // weight_m: the quadrature weight of each station (n_elements); flap, lag, torsion: each DOF's
  // modes sampled at the same stations (ShapeTable::r_m, the weights' stations). Any number of modes
  // per DOF, 0 included. Throws InputError on mismatched sizes or stations.
  ModalForcing(std::size_t n_blades, const std::vector<double>& weight_m, const blade::ShapeTable& flap,
               const blade::ShapeTable& lag, const blade::ShapeTable& torsion);

  std::size_t n_blades() const noexcept { return n_blades_; }
  std::size_t n_elements() const noexcept { return n_elements_; }
  std::size_t n_modes(blade::Dof d) const noexcept { return n_modes_[static_cast<std::size_t>(d)]; }
  std::size_t modes_per_blade() const noexcept { return modes_per_blade_; }
  // Q layout: blade-major, then flap, lag, torsion modes: Q[index(i, d, k)], size n_blades x modes_per_blade.
  std::size_t index(std::size_t blade, blade::Dof d, std::size_t k) const noexcept {
    return blade * modes_per_blade_ + offset_[static_cast<std::size_t>(d)] + k;
  }
  std::size_t size() const noexcept { return n_blades_ * modes_per_blade_; }

  // Q of every mode of every blade from the force f_A (N/m) and moment m_A (N m/m) per unit span of
  // every element resolved in A_i (n_blades x n_elements, blade-major). Writes Q[0..size()).
  void generalised_forces(ElementVectorsIn f_A_N_m, ElementVectorsIn m_A_Nm_m, double* Q) const noexcept;

 private:
  std::size_t n_blades_ = 0, n_elements_ = 0, modes_per_blade_ = 0;
  std::array<std::size_t, 3> n_modes_{}, offset_{};
  // w_j phi_k(r_j) of each mode of each DOF, station-major within a DOF: [offset_[d] n_e + j n_modes_[d] + k].
  std::vector<double> weighted_shape_;
};

}  // namespace rotorsim::rotor
