// Blade-root loads from the element loads (paper eq 80, integrated form, and the root force
// F_i = integral of df over [eR, R]): the force and moment each blade exerts on its root, about the
// origin of A_i, by the station quadrature (rotor/span_quadrature.hpp). For the hub-load stage.
//   F_i^A      = sum_j w_j df^A(r_j)
//   T_i,root^A = sum_j w_j ( r_p/A_i^A(r_j) x df^A(r_j) + dm^A(r_j) )                       (80)
// with r_p/A_i^A the position of the deflected element from the root (eq 60), df, dm per unit span
// (eqs 77-78) resolved in A_i. In O (eqs 77-78's [T_i^b]^-1 = A_i^-1 [R_b_from_A]^-1): the A_i result
// rotated by A_i^-1 (root_loads_in_O). The hinge-offset moment r_A_i/O x F_i (after eq 79's text) and
// the clockwise-rotor mirror (rotor_frames.hpp; a moment is a pseudovector, so it maps with -mirror_O)
// are the hub stage's.
#pragma once

#include "rotorsim/rotor/element_arrays.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace rotorsim::rotor {

struct BladeRootLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // about the blade root (origin of A_i)
};

// Root loads of every blade in its own A_i: out[0..n_blades). Arrays are n_blades x n_elements,
// blade-major; weight_m has n_elements values. Allocates nothing.
void blade_root_loads(std::size_t n_blades, std::size_t n_elements, const double* weight_m, ElementVectorsIn r_p_A_m,
                      ElementVectorsIn df_A_N_m, ElementVectorsIn dm_A_Nm_m, BladeRootLoads* out) noexcept;

// The same loads resolved in O: A_i^-1 = R_A_from_O^T applied to both (eq 80 in O).
inline BladeRootLoads root_loads_in_O(const BladeRootLoads& in_A, const Eigen::Matrix3d& R_A_from_O) noexcept {
  return {R_A_from_O.transpose() * in_A.force_N, R_A_from_O.transpose() * in_A.moment_Nm};
}

}  // namespace rotorsim::rotor
