// The rotor's frame step (rotor_model.hpp; docs/rotor.md "The frame step", stages 1-8 in that order).
// Allocation-free: every array is the workspace's or the state's.
#include "rotorsim/rotor/rotor_model.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace rotorsim::rotor {
namespace {

constexpr double kTwoPi = 2.0 * math::kPi;

// Stage 1 for one blade: root state at psi_i with the cyclic of eq 64 (theta_c = theta1c cos + theta1s sin).
BladeRootState root_state(const RotorModel& m, const RotorInputs& in, double psi) {
  const double c = std::cos(psi), s = std::sin(psi), W = m.options_.omega_rad_s;
  BladeRootState r;
  r.psi_rad = psi;
  r.omega_rad_s = W;
  r.theta0_rad = in.theta0_rad;
  r.theta_c_rad = in.theta1c_rad * c + in.theta1s_rad * s;
  r.theta_c_dot_rad_s = W * (-in.theta1c_rad * s + in.theta1s_rad * c);
  r.theta_c_ddot_rad_s2 = -W * W * r.theta_c_rad;
  return r;
}

// Stage 2 for blade i: deflections of all its elements from the modal coordinates (accelerations left at 0,
// see rotor_model.hpp stage 2), into the columns of d (n_elements x 6: w_flap, w_flap_dot, w_lag, w_lag_dot,
// theta_torsion, theta_torsion_dot). Mode by mode down the elements (the shape tables' columns), so the
// elements' sums are independent and vectorise; each element still sums its modes in order from 0.
void deflections(const RotorModel& m, const ModalState& st, int i, Eigen::MatrixXd& d) {
  const auto& mm = m.modal;
  const blade::ShapeTable* table[3] = {&m.flap, &m.lag, &m.torsion};
  const int ne = static_cast<int>(d.rows());
  for (int dof = 0; dof < 3; ++dof) {
    double* w = d.col(2 * dof).data();
    double* w_dot = d.col(2 * dof + 1).data();
    for (int j = 0; j < ne; ++j) w[j] = w_dot[j] = 0.0;
    for (int k = 0; k < mm.count[dof]; ++k) {
      const double* phi = table[dof]->value.col(k).data();
      const double q = st.q(mm.first[dof] + k, i), q_dot = st.q_dot(mm.first[dof] + k, i);
      for (int j = 0; j < ne; ++j) {
        w[j] += phi[j] * q;
        w_dot[j] += phi[j] * q_dot;
      }
    }
  }
}

double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

}  // namespace

RotorOutputs rotor_step(const RotorModel& m, const RotorInputs& in, double dt_s, RotorState& st, RotorWorkspace& ws) {
  const RotorOptions& o = m.options_;
  if (!(std::abs(dt_s - o.dt_s) <= 1e-12 * o.dt_s))
    throw InputError("rotor_step: dt_s must equal the model's dt_s (the modal transitions are built for it)");
  const int nb = o.n_blades, ne = o.n_elements;
  const double W = o.omega_rad_s, WR = W * o.radius_m;
  const double inv_span = 1.0 / (o.radius_m - o.root_offset_m);

  // 1. Hub motion (eqs 54-56); the wind and the fuselage velocity go to the computational O.
  const HubMotion hub = hub_motion(m.hub, in.body);
  const Eigen::Vector3d wind_O = m.hub.R_O_from_body * in.wind_body_m_s;
  // Views of the workspace's per-blade columns (stages 2-3).
  auto dc = [&ws](int c) { return ws.deflection.col(c).data(); };
  const BladeDeflectionArrays deflection_arrays{dc(0), dc(1), dc(2), dc(3), dc(4), dc(5)};
  auto kc = [&ws](int c) { return ws.kinematics.col(c).data(); };
  const BladeKinematicsArrays ka{{kc(0), kc(1), kc(2)}, {kc(3), kc(4), kc(5)}, {kc(6), kc(7), kc(8)}, kc(9), kc(10),
                                 {kc(11), kc(12), kc(13), kc(14), kc(15), kc(16), kc(17), kc(18), kc(19)}, kc(20), kc(21)};
  for (int i = 0; i < nb; ++i) {
    ws.psi_blade_rad[i] = wrap_2pi(st.psi_rad + kTwoPi * i / nb);  // psi_i = Omega t + 2 pi i / N_b
    ws.azimuth_rad(i) = ws.psi_blade_rad[i];
  }
  if (m.peters_he) inflow::inflow_at_elements(*m.peters_he, st.peters_he, ws.azimuth_rad, ws.lambda_elements, *ws.peters_he);

  for (int i = 0; i < nb; ++i) {
    const BladeRootState rs = root_state(m, in, ws.psi_blade_rad[i]);
    BladeFrame& f = ws.frames[i];
    f = blade_frame(hub, m.root, rs);
    // Rx(theta_c): C_i from A_i (element_kinematics.cpp: R_C_from_O = Rx(theta0 + theta_c) B Z Psi).
    const double cc = std::cos(rs.theta_c_rad), sc = std::sin(rs.theta_c_rad);
    Eigen::Matrix3d R_C_from_A;
    R_C_from_A << 1.0, 0.0, 0.0, 0.0, cc, sc, 0.0, -sc, cc;
    ws.R_A_from_O[i] = R_C_from_A.transpose() * f.R_C_from_O;
    const Eigen::Vector3d lambda_dir_C = -WR * f.R_C_from_O.col(2);  // a unit inflow ratio, down through the disc
    const Eigen::Vector3d wind_C = f.R_C_from_O * wind_O;
    const Eigen::Matrix3d R_C_from_body = f.R_C_from_O * m.hub.R_O_from_body;
    // Equivalent tip flap and lag angles (eq 61 at R) for the multi-blade coordinates.
    double w_tip_flap = 0.0, w_tip_lag = 0.0;
    for (int k = 0; k < m.modal.count[0]; ++k) w_tip_flap += m.tip_flap(k) * st.modal.q(m.modal.first[0] + k, i);
    for (int k = 0; k < m.modal.count[1]; ++k) w_tip_lag += m.tip_lag(k) * st.modal.q(m.modal.first[1] + k, i);
    ws.flap_rad[i] = std::asin(w_tip_flap * inv_span);
    ws.lag_rad[i] = std::asin(w_tip_lag * inv_span);
    // 2-3. Elastic deflections and element kinematics (eqs 60-74), all elements of the blade at once.
    deflections(m, st.modal, i, ws.deflection);
    blade_element_kinematics(f, m.stations.data(), ne, deflection_arrays, ka);
    for (int j = 0; j < ne; ++j) {
      const std::size_t p = static_cast<std::size_t>(i * ne + j);
      ElementKinematics k;  // the fields stage 4 reads (blade_element_kinematics gives the x_b rates only)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) k.R_b_from_C(r, c) = ka.R_b_from_C[3 * r + c][j];
      k.v_p_b_m_s = {ka.v_p_b_m_s.x[j], ka.v_p_b_m_s.y[j], ka.v_p_b_m_s.z[j]};
      k.a_p_b_m_s2 = {ka.a_p_b_m_s2.x[j], ka.a_p_b_m_s2.y[j], ka.a_p_b_m_s2.z[j]};
      k.r_p_C_m = {ka.r_p_C_m.x[j], ka.r_p_C_m.y[j], ka.r_p_C_m.z[j]};
      k.omega_b_b_rad_s.x() = ka.pitch_rate_rad_s[j];
      k.alpha_b_b_rad_s2.x() = ka.pitch_accel_rad_s2[j];
      // 4. Air velocity relative to the section: wind + inflow (down through the disc: -z_O) + fuselage - element.
      const double lambda = m.peters_he ? ws.lambda_elements(j, i) : o.prescribed_inflow_ratio;
      const Eigen::Vector3d fus_body(ws.fuselage_induced_body_m_s.x[p], ws.fuselage_induced_body_m_s.y[p],
                                     ws.fuselage_induced_body_m_s.z[p]);
      const Eigen::Vector3d air_C = wind_C + R_C_from_body * fus_body + lambda * lambda_dir_C;
      const Eigen::Vector3d u_b = k.R_b_from_C * air_C - k.v_p_b_m_s;
      ws.u_air_b.x[p] = u_b.x();
      ws.u_air_b.y[p] = u_b.y();
      ws.u_air_b.z[p] = u_b.z();
      ws.pitch_rate_rad_s[p] = k.omega_b_b_rad_s.x();
      ws.a_p_b.x[p] = k.a_p_b_m_s2.x();
      ws.a_p_b.y[p] = k.a_p_b_m_s2.y();
      ws.a_p_b.z[p] = k.a_p_b_m_s2.z();
      ws.theta_ddot_rad_s2[p] = k.alpha_b_b_rad_s2.x();
      // R_b_from_C Rx(theta_c): columns (B0, c B1 - s B2, s B1 + c B2).
      Eigen::Matrix3d& RbA = ws.R_b_from_A[p];
      RbA.col(0) = k.R_b_from_C.col(0);
      RbA.col(1) = cc * k.R_b_from_C.col(1) - sc * k.R_b_from_C.col(2);
      RbA.col(2) = sc * k.R_b_from_C.col(1) + cc * k.R_b_from_C.col(2);
      const Eigen::Vector3d r_A = R_C_from_A.transpose() * k.r_p_C_m;
      ws.r_p_A.x[p] = r_A.x();
      ws.r_p_A.y[p] = r_A.y();
      ws.r_p_A.z[p] = r_A.z();
      const Eigen::Vector3d r_O = r_p_O_m(f, k);
      ws.r_p_O_m.x[p] = r_O.x();
      ws.r_p_O_m.y[p] = r_O.y();
      ws.r_p_O_m.z[p] = r_O.z();
    }
  }

  // 5. Section loads: one LbBatch step for all elements, D'Alembert (eqs 77-78), loads to A_i,
  // generalised forces, root loads (eq 80).
  const SectionFlowInput flow{ws.u_air_b.in(), ws.pitch_rate_rad_s.data(), o.density_kg_m3, o.speed_of_sound_m_s};
  section_aero_loads(m.sections, flow, dt_s, st.lb, ws.sections);
  dalembert_loads(m.sections, {ws.a_p_b.in(), ws.theta_ddot_rad_s2.data()}, ws.sections);
  rotate_b_to_A(m.size(), ws.R_b_from_A.data(), ws.sections.df_b.in(), ws.df_A.out());
  rotate_b_to_A(m.size(), ws.R_b_from_A.data(), ws.sections.dm_b.in(), ws.dm_A.out());
  m.forcing->generalised_forces(ws.df_A.in(), ws.dm_A.in(), ws.Q.data());
  const int l0 = m.modal.first[1], nl = m.modal.count[1];
  for (int i = 0; i < nb; ++i)  // the lag softening counted once (rotor_model.hpp, stage 5)
    for (int k = 0; k < nl; ++k)
      for (int l = 0; l < nl; ++l) ws.Q(l0 + k, i) -= m.lag_softening(k, l) * st.modal.q(l0 + l, i);
  blade_root_loads(static_cast<std::size_t>(nb), static_cast<std::size_t>(ne), m.width_m.data(), ws.r_p_A.in(),
                   ws.df_A.in(), ws.dm_A.in(), ws.root_A.data());

  // 6. Modal response: one exact FOH step, the end load extrapolated 2 Q(t_n) - Q(t_n - h) for omega h <= 1,
  // held at Q(t_n) for the stiffer modes (rotor_model.hpp, stage 6).
  if (!st.has_Q_previous) st.Q_previous = ws.Q;
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < m.modal.n_modes(); ++k)
      ws.Q_end(k, i) = ws.Q(k, i) + m.end_load_extrapolation(k) * (ws.Q(k, i) - st.Q_previous(k, i));
  st.Q_previous = ws.Q;
  st.has_Q_previous = true;
  advance_modes(m.modal, ws.Q, ws.Q_end, st.modal);

  // 7. Inflow: the aerodynamic force along z_O per unit span (thrust direction) drives Peters-He.
  RotorOutputs out;
  const Eigen::Vector3d v_rel_hub_O = wind_O - hub.v_hub_O_m_s;  // air over the hub, computational O
  for (int i = 0; i < nb; ++i) {
    const Eigen::Vector3d z_O_in_A = ws.R_A_from_O[i].col(2);
    for (int j = 0; j < ne; ++j) {
      const std::size_t p = static_cast<std::size_t>(i * ne + j);
      const Eigen::Vector3d f_b(ws.sections.f_aero_b.x[p], ws.sections.f_aero_b.y[p], ws.sections.f_aero_b.z[p]);
      ws.lift_N_m(j, i) = z_O_in_A.dot(ws.R_b_from_A[p].transpose() * f_b);
    }
  }
  if (m.peters_he) {
    inflow::InflowInputs ii;
    ii.omega_rad_s = W;
    ii.density_kg_m3 = o.density_kg_m3;
    ii.mu = std::hypot(v_rel_hub_O.x(), v_rel_hub_O.y()) / WR;
    ii.lambda_f = -v_rel_hub_O.z() / WR;
    ii.wind_azimuth_rad = ii.mu > 0.0 ? wrap_2pi(std::atan2(v_rel_hub_O.y(), v_rel_hub_O.x())) : 0.0;
    ii.pitch_rate_bar = hub.omega_O_rad_s.y() / W;   // nose-up turns the aft (psi = 0) side down
    ii.roll_rate_bar = -hub.omega_O_rad_s.x() / W;   // moves the psi = 90 deg side down
    out.lambda_mean = st.peters_he.lambda_m;
    inflow::step(*m.peters_he, ii, ws.lift_N_m, ws.azimuth_rad, dt_s, st.peters_he, *ws.peters_he);
  } else {
    out.lambda_mean = o.prescribed_inflow_ratio;
  }

  // 8. Hub loads: eq 80's root loads summed over the blades in O with the root offset's r_A x F, back to
  // the true O (mirror; a moment is axial), on the body about the CG (eqs 81-82).
  Eigen::Vector3d F_O = Eigen::Vector3d::Zero(), M_O = Eigen::Vector3d::Zero();
  for (int i = 0; i < nb; ++i) {
    const BladeFrame& f = ws.frames[i];
    const BladeRootLoads l = root_loads_in_O(ws.root_A[i], ws.R_A_from_O[i]);
    F_O += l.force_N;
    M_O += l.moment_Nm + f.r_root_O_m.cross(l.force_N);
  }
  const Eigen::Matrix3d mirror = mirror_O(o.hub.rotation);
  out.force_on_hub_O_N = mirror * F_O;
  out.moment_on_hub_O_N_m = m.hub.axial_sign * (mirror * M_O);
  out.body = rotor_loads_on_body(mirror * m.hub.R_O_from_body, m.hub.hub_position_body_m, out.force_on_hub_O_N,
                                 out.moment_on_hub_O_N_m);
  out.performance = rotor_performance(out.force_on_hub_O_N, out.moment_on_hub_O_N_m, W,
                                      o.hub.rotation == Rotation::CounterClockwiseFromAbove);

  // Multi-blade flap and lag (eqs 48-50) of the equivalent tip angles at t_n (stage 2).
  out.flap = multiblade(ws.flap_rad, std::span<const double>(ws.psi_blade_rad));
  out.lag = multiblade(ws.lag_rad, std::span<const double>(ws.psi_blade_rad));

  st.psi_rad = wrap_2pi(st.psi_rad + W * dt_s);
  return out;
}

}  // namespace rotorsim::rotor
