// Blade-root force and moment by the station quadrature of eq 80 (rotor/root_loads.hpp).
#include "rotorsim/rotor/root_loads.hpp"

namespace rotorsim::rotor {

void blade_root_loads(std::size_t n_blades, std::size_t n_elements, const double* weight_m, ElementVectorsIn r_p_A_m,
                      ElementVectorsIn df_A_N_m, ElementVectorsIn dm_A_Nm_m, BladeRootLoads* out) noexcept {
  for (std::size_t i = 0; i < n_blades; ++i) {
    double F[3] = {0.0, 0.0, 0.0}, T[3] = {0.0, 0.0, 0.0};
    for (std::size_t j = 0; j < n_elements; ++j) {
      const std::size_t p = i * n_elements + j;
      const double w = weight_m[j];
      const double fx = df_A_N_m.x[p], fy = df_A_N_m.y[p], fz = df_A_N_m.z[p];
      const double rx = r_p_A_m.x[p], ry = r_p_A_m.y[p], rz = r_p_A_m.z[p];
      F[0] += w * fx;
      F[1] += w * fy;
      F[2] += w * fz;
      // (80): r x df + dm.
      T[0] += w * ((ry * fz - rz * fy) + dm_A_Nm_m.x[p]);
      T[1] += w * ((rz * fx - rx * fz) + dm_A_Nm_m.y[p]);
      T[2] += w * ((rx * fy - ry * fx) + dm_A_Nm_m.z[p]);
    }
    out[i].force_N = Eigen::Vector3d(F[0], F[1], F[2]);
    out[i].moment_Nm = Eigen::Vector3d(T[0], T[1], T[2]);
  }
}

}  // namespace rotorsim::rotor
