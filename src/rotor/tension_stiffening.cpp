// The tension of the element loads as it stiffens the flap and lag modes (see tension_stiffening.hpp).
#include "rotorsim/rotor/tension_stiffening.hpp"

namespace rotorsim::rotor {

namespace {
// dT at each point of one blade, from the outermost inwards, carrying the tension T and the nominal T0 (into dT[0..n)).
void tension_differences(const TensionPoints& s, int blade, double& T, double& T0, double* dT) {
  for (int j = s.n - 1; j >= 0; --j) {
    const std::size_t J = static_cast<std::size_t>(j), p = static_cast<std::size_t>(blade * s.n + j);
    const double F = s.radial_load_N_m[p] * s.width_m[J];
    const double F0 = s.nominal_load_N[J];
    dT[J] = (T + 0.5 * F) - (T0 + 0.5 * F0);  // at the point's centre
    T += F;
    T0 += F0;
  }
}

// One DOF of one blade: the slope at each point (mode columns of the table, contiguous over the points), then the
// weight g = dT slope width, then Q_k -= sum_j g_j phi_k'(j): passes over columns, no chain across modes.
void add_dof(const TensionPoints& s, const blade::ShapeTable& tab, const double* dT, int first, int nk, int blade,
             const ModalState& st, double* g, Eigen::Ref<Eigen::MatrixXd> Q) {
  const int n = s.n;
  for (int j = 0; j < n; ++j) g[j] = 0.0;
  for (int k = 0; k < nk; ++k) {
    const double q = st.q(first + k, blade);
    const double* phi = tab.slope_per_m.col(k).data();
    for (int j = 0; j < n; ++j) g[j] += phi[j] * q;
  }
  for (int j = 0; j < n; ++j) g[j] *= dT[j] * s.width_m[static_cast<std::size_t>(j)];
  // Each mode's sum over the points in four interleaved partial sums (one sum would be a chain of n dependent adds).
  for (int k = 0; k < nk; ++k) {
    const double* phi = tab.slope_per_m.col(k).data();
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int j = 0;
    for (; j + 4 <= n; j += 4) {
      s0 += g[j] * phi[j];
      s1 += g[j + 1] * phi[j + 1];
      s2 += g[j + 2] * phi[j + 2];
      s3 += g[j + 3] * phi[j + 3];
    }
    for (; j < n; ++j) s0 += g[j] * phi[j];
    Q(first + k, blade) -= (s0 + s1) + (s2 + s3);
  }
}
}  // namespace

std::vector<double> nominal_radial_loads(const std::vector<double>& mass_kg_m, const std::vector<double>& r_m,
                                         const std::vector<double>& width_m, double omega_rad_s) {
  const double omega2 = omega_rad_s * omega_rad_s;
  std::vector<double> F0(r_m.size());
  for (std::size_t j = 0; j < r_m.size(); ++j) F0[j] = mass_kg_m[j] * omega2 * r_m[j] * width_m[j];
  return F0;
}

void add_tension_generalised_forces(const TensionPoints& outer, const TensionPoints& inner,
                                    const ModalResponseModel& modal, const ModalState& st, int n_blades,
                                    double* scratch, Eigen::Ref<Eigen::MatrixXd> Q) {
  double* dT_outer = scratch;
  double* dT_inner = scratch + outer.n;
  double* g = scratch + outer.n + inner.n;
  for (int i = 0; i < n_blades; ++i) {
    double T = 0.0, T0 = 0.0;
    tension_differences(outer, i, T, T0, dT_outer);
    if (inner.n > 0) tension_differences(inner, i, T, T0, dT_inner);
    for (int dof = 0; dof < 2; ++dof) {
      const int first = modal.first[dof], nk = modal.count[dof];
      add_dof(outer, dof == 0 ? *outer.flap : *outer.lag, dT_outer, first, nk, i, st, g, Q);
      if (inner.n > 0) add_dof(inner, dof == 0 ? *inner.flap : *inner.lag, dT_inner, first, nk, i, st, g, Q);
    }
  }
}

}  // namespace rotorsim::rotor
