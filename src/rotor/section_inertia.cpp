// D'Alembert's sum of the aerodynamic and inertial loads of every element (paper eqs 77-78, per unit
// span, in b) and the rotation of per-element vectors from b to A_i (conventions in section_loads.hpp).
#include "rotorsim/rotor/section_loads.hpp"

#include <cassert>

namespace rotorsim::rotor {

void dalembert_loads(const SectionModel& model, const SectionInertiaInput& in, SectionWorkspace& ws) noexcept {
  const std::size_t n = model.size();
  assert(ws.size() == n);
  const double* m = model.mass_per_length_kg_m().data();
  const double* ip = model.polar_inertia_per_length_kg_m().data();
  const double* y_cg = model.cg_ahead_of_ea_m().data();
  for (std::size_t p = 0; p < n; ++p) {
    const double ax = in.a_p_b_m_s2.x[p], ay = in.a_p_b_m_s2.y[p], az = in.a_p_b_m_s2.z[p];
    // (77): df = f_aero - rho A a_p.
    ws.df_b.x[p] = ws.f_aero_b.x[p] - m[p] * ax;
    ws.df_b.y[p] = ws.f_aero_b.y[p] - m[p] * ay;
    ws.df_b.z[p] = ws.f_aero_b.z[p] - m[p] * az;
    // (78): dm = m_aero - rho I_p (theta_ddot, 0, 0) - rho A (r_off x a_p), r_off = (0, Y_offset, 0):
    // r_off x a_p = (Y a_z, 0, -Y a_x).
    const double my = m[p] * y_cg[p];
    ws.dm_b.x[p] = ws.m_aero_b.x[p] - ip[p] * in.theta_ddot_rad_s2[p] - my * az;
    ws.dm_b.y[p] = ws.m_aero_b.y[p];
    ws.dm_b.z[p] = ws.m_aero_b.z[p] + my * ax;
  }
}

void rotate_b_to_A(std::size_t n, const Eigen::Matrix3d* R_b_from_A, ElementVectorsIn v_b,
                   ElementVectorsOut v_A) noexcept {
  for (std::size_t p = 0; p < n; ++p) {
    const Eigen::Matrix3d& R = R_b_from_A[p];
    const double x = v_b.x[p], y = v_b.y[p], z = v_b.z[p];
    // v_A = R^T v_b: column k of R dotted with v_b.
    v_A.x[p] = R(0, 0) * x + R(1, 0) * y + R(2, 0) * z;
    v_A.y[p] = R(0, 1) * x + R(1, 1) * y + R(2, 1) * z;
    v_A.z[p] = R(0, 2) * x + R(1, 2) * y + R(2, 2) * z;
  }
}

}  // namespace rotorsim::rotor
