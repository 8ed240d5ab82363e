// The blade's inertia-only points inboard of the aerodynamic cut-out (root_inertia.hpp).
#include "rotorsim/rotor/root_inertia.hpp"

namespace rotorsim::rotor {

void root_inertia_quadrature(int n, double root_offset_m, double root_cutout_m, std::vector<double>& r_m,
                             std::vector<double>& width_m) {
  r_m.clear();
  width_m.clear();
  const double span = root_cutout_m - root_offset_m;
  if (n <= 0 || !(span > 0.0)) return;
  const double w = span / n;
  for (int k = 0; k < n; ++k) {
    r_m.push_back(root_offset_m + (k + 0.5) * w);
    width_m.push_back(w);
  }
}

RootInertiaWorkspace::RootInertiaWorkspace(const RootInertiaPoints& p, int n_blades, int n_modes)
    : deflection(Eigen::MatrixXd::Zero(p.size(), 6)),
      kinematics(Eigen::MatrixXd::Zero(p.size(), 20)),
      a_p_b(static_cast<std::size_t>(n_blades * p.size())),
      r_p_A(static_cast<std::size_t>(n_blades * p.size())),
      df_A(static_cast<std::size_t>(n_blades * p.size())),
      dm_A(static_cast<std::size_t>(n_blades * p.size())),
      theta_ddot_rad_s2(static_cast<std::size_t>(n_blades * p.size()), 0.0),
      R_b_from_C(static_cast<std::size_t>(n_blades * p.size()), Eigen::Matrix3d::Identity()),
      Q(Eigen::MatrixXd::Zero(n_modes, n_blades)),
      root(static_cast<std::size_t>(n_blades)) {
  if (p.sections) sections.emplace(p.sections->size());  // its aerodynamic loads stay zero
}

void root_inertia_loads(const RootInertiaPoints& p, RootInertiaWorkspace& ws) noexcept {
  if (!p.sections || p.size() == 0) return;
  const SectionModel& sm = *p.sections;
  dalembert_loads(sm, {ws.a_p_b.in(), ws.theta_ddot_rad_s2.data()}, *ws.sections);
  rotate_b_to_A(sm.size(), ws.R_b_from_C.data(), ws.sections->df_b.in(), ws.df_A.out());
  rotate_b_to_A(sm.size(), ws.R_b_from_C.data(), ws.sections->dm_b.in(), ws.dm_A.out());
  p.forcing->generalised_forces(ws.df_A.in(), ws.dm_A.in(), ws.Q.data());
  blade_root_loads(sm.n_blades(), sm.n_elements(), p.width_m.data(), ws.r_p_A.in(), ws.df_A.in(), ws.dm_A.in(),
                   ws.root.data());
}

}  // namespace rotorsim::rotor
