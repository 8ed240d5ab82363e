// The lift's response to the inflow, implicit over a step (implicit_lift_coupling.hpp).
#include "rotorsim/inflow/implicit_lift_coupling.hpp"

#include "rotorsim/math/units.hpp"

#include <cmath>

namespace rotorsim::inflow {
namespace {

// Per state the azimuthal factor at psi: cos(m_i psi) for the cosine states, then sin(m_s psi) for the sine states
// (m = 0..M by the angle-addition recurrence, one cos and sin per call).
void state_trig(const PetersHeModel& model, double psi, PetersHeWorkspace& ws, Eigen::VectorXd& out) {
  const double c1 = std::cos(psi), s1 = std::sin(psi);
  ws.harm_c(0) = 1.0;
  ws.harm_s(0) = 0.0;
  for (Eigen::Index m = 1; m < ws.harm_c.size(); ++m) {
    ws.harm_c(m) = ws.harm_c(m - 1) * c1 - ws.harm_s(m - 1) * s1;
    ws.harm_s(m) = ws.harm_s(m - 1) * c1 + ws.harm_c(m - 1) * s1;
  }
  const int nc = model.n_cos();
  for (int i = 0; i < nc; ++i) out(i) = ws.harm_c(model.harmonic_c(i));
  for (int s = 0; s < model.n_sin(); ++s) out(nc + s) = ws.harm_s(model.harmonic_s(s));
}

}  // namespace

void implicit_lift_correction(const PetersHeModel& model, const InflowInputs& in, double h, PetersHeWorkspace& ws) {
  const int nc = model.n_cos(), ns = model.n_sin(), n0 = model.set.n_mean, n = nc + ns;
  const double r3 = model.radius_m * model.radius_m * model.radius_m;
  const double scale = 1.0 / (math::kPi * in.density_kg_m3 * in.omega_rad_s * in.omega_rad_s * r3);
  Eigen::MatrixXd& K = ws.implicit_k;
  K.setZero();
  ws.rhs.setZero();
  ws.delta.head(nc) = ws.a0;  // x_n, wind axes (scratch until the increment below)
  ws.delta.tail(ns) = ws.b0;
  for (int q = 0; q < model.n_blades; ++q) {
    // Wind-axis azimuths (psi_w = psi - beta_w, §4.3): the forcing's projection (ws.blade_azimuth_rad), the lift's
    // evaluation at the step's start and the blade there a step later (h = Omega dt of azimuth).
    const double psi_0 = ws.lift_azimuth_rad(q) - in.wind_azimuth_rad;
    state_trig(model, ws.blade_azimuth_rad(q) - in.wind_azimuth_rad, ws, ws.trig_p);
    state_trig(model, psi_0, ws, ws.trig_0);
    state_trig(model, psi_0 + h, ws, ws.trig_1);
    for (int k = 0; k < model.n_elements; ++k) {
      const double g = ws.lift_slope(k, q);
      if (g == 0.0) continue;
      // p: the element's row of generalized_forcing (1/2 for m = 0); s_0, s_1: its rows of eq 13's inflow.
      for (int i = 0; i < n; ++i) {
        const int radial = i < nc ? i : i - nc + n0;  // a sine state shares its cosine partner's radial shape
        const double w = (i < n0 ? 0.5 : 1.0) * scale * model.phi_weighted_t(radial, k);
        const double phi = model.phi_elements(k, radial);
        ws.row_p(i) = w * ws.trig_p(i);
        ws.row_s0(i) = phi * ws.trig_0(i);
        ws.row_s1(i) = phi * ws.trig_1(i);
      }
      ws.row_p *= g;  // plain vectors in the rank-one update: no temporary
      K.noalias() += ws.row_p * ws.row_s1.transpose();
      // The blade-seen inflow's change the states' rotation alone makes, (s_1 - s_0) . x_n: without it a pattern
      // that turns with the blades (the m = N_b states in hover) would read as a change of the blades' inflow.
      ws.rhs += (ws.row_s1 - ws.row_s0).dot(ws.delta) * ws.row_p;
    }
  }
  // (I + (h/2) M^-1 G_1) D' = D - (h/2) M^-1 sum p g (s_1 - s_0) . x_n
  ws.delta.head(nc) = ws.a - ws.a0;
  ws.delta.tail(ns) = ws.b - ws.b0;
  for (int i = 0; i < n; ++i) {
    const double w = 0.5 * h * (i < nc ? model.inv_mass_c(i) : model.inv_mass_s(i - nc));
    K.row(i) *= w;
    K(i, i) += 1.0;
    ws.delta(i) -= w * ws.rhs(i);
  }
  ws.implicit_lu.compute(K);
  ws.rhs = ws.delta;
  ws.delta = ws.implicit_lu.solve(ws.rhs);
  ws.a = ws.a0 + ws.delta.head(nc);
  ws.b = ws.b0 + ws.delta.tail(ns);
}

}  // namespace rotorsim::inflow
