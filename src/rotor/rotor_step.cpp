// The rotor's frame step (rotor_model.hpp; docs/rotor.md "The frame step", stages 1-8 in that order).
// Allocation-free: every array is the workspace's or the state's.
#include "rotorsim/rotor/rotor_model.hpp"
#include "rotorsim/rotor/tension_stiffening.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/aero/table_grid.hpp"
#include "rotorsim/rotor/elastic_rates.hpp"
#include "rotorsim/rotor/flow_angle.hpp"
#include "rotorsim/math/lanes.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rotorsim::rotor {
namespace {

constexpr double kTwoPi = 2.0 * math::kPi;
constexpr int kMaxModesPerDof = 20;  // RotorOptions::modes_per_dof is checked to 0..20 (rotor_setup.cpp)

// Stage 1 for one blade: root state at psi_i (c, s: its cos and sin) with the cyclic of eq 64
// (theta_c = theta1c cos + theta1s sin).
BladeRootState root_state(const RotorModel& m, const RotorInputs& in, double psi, double c, double s) {
  const double W = m.options_.omega_rad_s;
  BladeRootState r;
  r.psi_rad = psi;
  r.omega_rad_s = W;
  r.theta0_rad = in.theta0_rad;
  r.theta_c_rad = in.theta1c_rad * c + in.theta1s_rad * s;
  r.theta_c_dot_rad_s = W * (-in.theta1c_rad * s + in.theta1s_rad * c);
  r.theta_c_ddot_rad_s2 = -W * W * r.theta_c_rad;
  return r;
}

// Stage 4 and the per-element outputs of stages 2-3 for Lanes<T>::n elements j of one blade (element
// p = p0 + j): the air velocity relative to the section in b, the section's rates and acceleration, R_b_from_A
// (R_b_from_C Rx(theta_c): columns B0, c B1 - s B2, s B1 + c B2), the element's position in A_i and in O.
// Written over lanes like blade_element_kinematics; the same operations in the same order as the
// per-element Eigen expressions they replace (in this SSE2 build Matrix3d * Vector3d sums rows 0-1 as
// (a + b) + c and row 2 as a + (b + c); Matrix3d^T * Vector3d sums every row as (a + b) + c):
// rotor_frame_path_tests holds these outputs bit for bit against the element-by-element formulation.
struct LocalFlowBlade {
  const Eigen::Vector3d& wind_C;
  const Eigen::Matrix3d& R_C_from_body;
  const Eigen::Vector3d& lambda_dir_C;
  const Eigen::Matrix3d& R_C_from_O;
  const Eigen::Vector3d& r_root_O_m;
};

template <class T>
struct Lanes;
template <>
struct Lanes<double> {
  static double load(const double* p) { return *p; }
  static void store(double* p, double v) { *p = v; }
  static double lane(double v, int) { return v; }
  static constexpr int n = 1;
};
#if defined(__SSE2__)
typedef double v2d __attribute__((vector_size(16)));
template <>
struct Lanes<v2d> {
  static v2d load(const double* p) { return math::load_lanes<v2d>(p); }
  static void store(double* p, v2d v) { math::store_lanes(p, v); }
  static double lane(v2d v, int l) { return v[l]; }
  static constexpr int n = 2;
};
#endif

// The angle L-B keeps in its history (aero/leishman_beddoes.cpp, condition_alpha): wrapped to [-pi, pi), reversed
// flow folded onto the forward half (a shift in the history is a difference of these).
inline double lb_angle(double alpha_rad) {
  const double w = aero::wrap_pi(alpha_rad);
  return w > 0.5 * math::kPi ? math::kPi - w : (w < -0.5 * math::kPi ? -math::kPi - w : w);
}

template <class T>
inline void local_flow_lanes(const LocalFlowBlade& b, const BladeKinematicsArrays& ka, const double* lambda_blade, int j,
                             std::size_t p0, RotorWorkspace& ws) {
  using Ln = Lanes<T>;
  const std::size_t p = p0 + static_cast<std::size_t>(j);
  T R[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R[r][c] = Ln::load(ka.R_b_from_C[3 * r + c] + j);
  const T lambda = Ln::load(lambda_blade + j);
  const T fx = Ln::load(ws.fuselage_induced_body_m_s.x.data() + p), fy = Ln::load(ws.fuselage_induced_body_m_s.y.data() + p),
          fz = Ln::load(ws.fuselage_induced_body_m_s.z.data() + p);
  // air_C = wind_C + R_C_from_body fus_body + lambda lambda_dir_C
  const Eigen::Matrix3d& B = b.R_C_from_body;
  const T Bf[3] = {B(0, 0) * fx + B(0, 1) * fy + B(0, 2) * fz, B(1, 0) * fx + B(1, 1) * fy + B(1, 2) * fz,
                   B(2, 0) * fx + (B(2, 1) * fy + B(2, 2) * fz)};
  T air[3];
  for (int r = 0; r < 3; ++r) air[r] = b.wind_C(r) + Bf[r] + lambda * b.lambda_dir_C(r);
  // u_b = R_b_from_C air_C - v_p_b
  const T Rair[3] = {R[0][0] * air[0] + R[0][1] * air[1] + R[0][2] * air[2],
                     R[1][0] * air[0] + R[1][1] * air[1] + R[1][2] * air[2],
                     R[2][0] * air[0] + (R[2][1] * air[1] + R[2][2] * air[2])};
  double* const u_b[3] = {ws.u_air_b.x.data(), ws.u_air_b.y.data(), ws.u_air_b.z.data()};
  const double* const v_b[3] = {ka.v_p_b_m_s.x, ka.v_p_b_m_s.y, ka.v_p_b_m_s.z};
  for (int r = 0; r < 3; ++r) Ln::store(u_b[r] + p, Rair[r] - Ln::load(v_b[r] + j));
  Ln::store(ws.pitch_rate_rad_s.data() + p, Ln::load(ka.pitch_rate_rad_s + j));
  Ln::store(ws.a_p_b.x.data() + p, Ln::load(ka.a_p_b_m_s2.x + j));
  Ln::store(ws.a_p_b.y.data() + p, Ln::load(ka.a_p_b_m_s2.y + j));
  Ln::store(ws.a_p_b.z.data() + p, Ln::load(ka.a_p_b_m_s2.z + j));
  Ln::store(ws.theta_ddot_rad_s2.data() + p, Ln::load(ka.pitch_accel_rad_s2 + j));
  for (int l = 0; l < Ln::n; ++l) {  // the loads are resolved in C_i (stage 1): R_b_from_C itself
    Eigen::Matrix3d& M = ws.R_b_from_A[p + static_cast<std::size_t>(l)];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) M(r, c) = Ln::lane(R[r][c], l);
  }
  // r_p_C (the root frame's position of the element), r_O = r_root_O + R_C_from_O^T r_p_C
  const T rx = Ln::load(ka.r_p_C_m.x + j), ry = Ln::load(ka.r_p_C_m.y + j), rz = Ln::load(ka.r_p_C_m.z + j);
  Ln::store(ws.r_p_A.x.data() + p, rx);
  Ln::store(ws.r_p_A.y.data() + p, ry);
  Ln::store(ws.r_p_A.z.data() + p, rz);
  const Eigen::Matrix3d& O = b.R_C_from_O;
  Ln::store(ws.r_p_O_m.x.data() + p, b.r_root_O_m.x() + (O(0, 0) * rx + O(1, 0) * ry + O(2, 0) * rz));
  Ln::store(ws.r_p_O_m.y.data() + p, b.r_root_O_m.y() + (O(0, 1) * rx + O(1, 1) * ry + O(2, 1) * rz));
  Ln::store(ws.r_p_O_m.z.data() + p, b.r_root_O_m.z() + (O(0, 2) * rx + O(1, 2) * ry + O(2, 2) * rz));
}

// Stage 2 for blade i: deflections of all its elements from the modal coordinates (accelerations left at 0,
// see rotor_model.hpp stage 2), into the columns of d (n_elements x 6: w_flap, w_flap_dot, w_lag, w_lag_dot,
// theta_torsion, theta_torsion_dot). Up to 8 elements at a time with the sums over the modes held in
// registers; each element still sums its modes in order from 0 (the per-element loop's bits).
template <class T, int P>
inline void deflection_lanes(const double* const* phi, const double* q, const double* q_dot, int n_modes, int j,
                             double* w, double* w_dot) {
  using Ln = Lanes<T>;
  T a[P], b[P];  // P groups of Lanes<T>::n elements: 2P independent sums in flight (latency hidden)
  for (int c = 0; c < P; ++c) a[c] = b[c] = T{};  // +0.0: the sums start at 0 as before
  for (int k = 0; k < n_modes; ++k) {
    for (int c = 0; c < P; ++c) {
      const T f = Ln::load(phi[k] + j + c * Ln::n);
      a[c] += f * q[k];
      b[c] += f * q_dot[k];
    }
  }
  for (int c = 0; c < P; ++c) {
    Ln::store(w + j + c * Ln::n, a[c]);
    Ln::store(w_dot + j + c * Ln::n, b[c]);
  }
}

// table: the flap, lag and torsion shapes at d's rows (the elements', or the inertia-only points').
void deflections(const blade::ShapeTable* const table[3], const ModalResponseModel& mm, const ModalState& st, int i,
                 Eigen::MatrixXd& d) {
  const int ne = static_cast<int>(d.rows());
  for (int dof = 0; dof < 3; ++dof) {
    double* w = d.col(2 * dof).data();
    double* w_dot = d.col(2 * dof + 1).data();
    const int nk = mm.count[dof];
    const double* phi[kMaxModesPerDof];
    for (int k = 0; k < nk; ++k) phi[k] = table[dof]->value.col(k).data();
    // Pointer arithmetic, not &q(first, i): a DOF without modes has first == rows (or the matrix no rows at all, rigid
    // blades), where forming that reference is undefined behaviour (found by the full asan run) though nothing is read.
    const double* q = nk ? st.q.col(i).data() + mm.first[dof] : nullptr;
    const double* q_dot = nk ? st.q_dot.col(i).data() + mm.first[dof] : nullptr;
    int j = 0;
#if defined(__SSE2__)
    for (; j + 8 <= ne; j += 8) deflection_lanes<v2d, 4>(phi, q, q_dot, nk, j, w, w_dot);
    for (; j + 2 <= ne; j += 2) deflection_lanes<v2d, 1>(phi, q, q_dot, nk, j, w, w_dot);
#endif
    for (; j < ne; ++j) deflection_lanes<double, 1>(phi, q, q_dot, nk, j, w, w_dot);
  }
}

// The kinematics views of a blade's columns (stages 2-3): deflection n x 6, kinematics n x 20.
BladeDeflectionArrays deflection_views(Eigen::MatrixXd& d) {
  auto c = [&d](int k) { return d.col(k).data(); };
  return {c(0), c(1), c(2), c(3), c(4), c(5)};
}
BladeKinematicsArrays kinematics_views(Eigen::MatrixXd& k) {
  auto c = [&k](int j) { return k.col(j).data(); };
  return {{c(0), c(1), c(2)}, {c(3), c(4), c(5)}, {c(6), c(7), c(8)}, c(9), c(10),
          {c(11), c(12), c(13), c(14), c(15), c(16), c(17), c(18), c(19)}};
}

// Stages 2-3 for blade i's inertia-only points (root_inertia.hpp): the acceleration, torsional acceleration,
// R_b_from_C and position in C_i of each, into the workspace's slots of blade i.
void root_inertia_kinematics(const RotorModel& m, const ModalState& st, const BladeFrame& f, int i,
                             RootInertiaWorkspace& rw) {
  const RootInertiaPoints& rp = m.root_inertia;
  const int n = rp.size();
  const blade::ShapeTable* table[3] = {&rp.flap, &rp.lag, &rp.torsion};
  deflections(table, m.modal, st, i, rw.deflection);
  const BladeKinematicsArrays ka = kinematics_views(rw.kinematics);
  blade_element_kinematics(f, rp.stations.data(), n, deflection_views(rw.deflection), ka);
  for (int j = 0; j < n; ++j) {
    const std::size_t p = static_cast<std::size_t>(i * n + j);
    rw.a_p_b.x[p] = ka.a_p_b_m_s2.x[j];
    rw.a_p_b.y[p] = ka.a_p_b_m_s2.y[j];
    rw.a_p_b.z[p] = ka.a_p_b_m_s2.z[j];
    rw.theta_ddot_rad_s2[p] = ka.pitch_accel_rad_s2[j];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rw.R_b_from_C[p](r, c) = ka.R_b_from_C[3 * r + c][j];
    rw.r_p_A.x[p] = ka.r_p_C_m.x[j];
    rw.r_p_A.y[p] = ka.r_p_C_m.y[j];
    rw.r_p_A.z[p] = ka.r_p_C_m.z[j];
  }
}

double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

}  // namespace

// One step of the rotor's own length dt_s (the frame over RotorOptions::steps_per_frame).
static RotorOutputs rotor_own_step(const RotorModel& m, const RotorInputs& in, double dt_s, RotorState& st, RotorWorkspace& ws) {
  const RotorOptions& o = m.options_;
  const int nb = o.n_blades, ne = o.n_elements;
  const double W = o.omega_rad_s, WR = W * o.radius_m;
  const double inv_span = 1.0 / (o.radius_m - o.root_offset_m);

  // 1. Hub motion (eqs 54-56); the wind and the fuselage velocity go to the computational O.
  const HubMotion hub = hub_motion(m.hub, in.body);
  const Eigen::Vector3d wind_O = m.hub.R_O_from_body * in.wind_body_m_s;
  const Eigen::Vector3d v_rel_hub_O = wind_O - hub.v_hub_O_m_s;  // air over the hub, computational O
  const double mu = std::hypot(v_rel_hub_O.x(), v_rel_hub_O.y()) / WR;
  const double lambda_f = -v_rel_hub_O.z() / WR;  // free stream down through the disc
  if (o.fuselage) {  // the operator's onset of this frame (rotor_model.hpp, "Fuselage-induced velocity")
    panel::FuselageOnset& fo = ws.fuselage_onset;
    fo.v_air_body = in.wind_body_m_s - in.body.uvw_body_m_s;
    fo.omega_body = in.body.pqr_body_rad_s;
    const double lambda_wake = m.peters_he ? st.peters_he.lambda_m : o.prescribed_inflow_ratio;
    fo.w_wake_m_s = lambda_wake * WR;
    fo.wake_skew_rad = m.peters_he ? 2.0 * std::atan(st.peters_he.distortion.skew_x)
                                   : std::atan2(mu, lambda_f + lambda_wake);
    o.fuselage->prepare(fo);
  }
  // Views of the workspace's per-blade columns (stages 2-3).
  const BladeDeflectionArrays deflection_arrays = deflection_views(ws.deflection);
  const BladeKinematicsArrays ka = kinematics_views(ws.kinematics);
  const blade::ShapeTable* const element_shapes[3] = {&m.flap, &m.lag, &m.torsion};
  for (int i = 0; i < nb; ++i) {
    ws.psi_blade_rad[i] = wrap_2pi(st.psi_rad + kTwoPi * i / nb);  // psi_i = Omega t + 2 pi i / N_b
    ws.azimuth_rad(i) = ws.psi_blade_rad[i];
  }
  if (o.fuselage && m.fuselage_row_lookup)  // element j at station j: each blade's row at once, the same bits
    for (int i = 0; i < nb; ++i) {
      const std::size_t p0 = static_cast<std::size_t>(i * ne);
      o.fuselage->induced_velocity_row(ws.fuselage_onset, ne, ws.psi_blade_rad[i],
                                       ws.fuselage_induced_body_m_s.x.data() + p0,
                                       ws.fuselage_induced_body_m_s.y.data() + p0,
                                       ws.fuselage_induced_body_m_s.z.data() + p0);
    }
  if (m.peters_he) inflow::inflow_at_elements(*m.peters_he, st.peters_he, ws.azimuth_rad, ws.lambda_elements, *ws.peters_he);
  const bool shift_wake_rate = m.peters_he && o.impulsive_excludes_wake_rate && st.has_lambda_previous;

  for (int i = 0; i < nb; ++i) {
    const double cos_psi = std::cos(ws.psi_blade_rad[i]), sin_psi = std::sin(ws.psi_blade_rad[i]);
    const BladeRootState rs = root_state(m, in, ws.psi_blade_rad[i], cos_psi, sin_psi);
    BladeFrame& f = ws.frames[i];
    f = blade_frame(hub, m.root, rs, cos_psi, sin_psi);
    // The loads are resolved, projected on the modes and summed at the root in C_i (R_C_from_O = Rx(theta0 +
    // theta_c) B Z Psi, element_kinematics.cpp), the frame the elastic deflections are laid out in (eq 60: flap
    // along z_C, lag along -y_C): the generalised forces are then the virtual work of the loads on the
    // displacements the kinematics use. (Projected in A_i, without the cyclic, a lift leaked into the lag modes
    // by sin theta_c: docs/rotor.md.) The workspace's "root frame" arrays hold C_i.
    ws.R_A_from_O[i] = f.R_C_from_O;
    const Eigen::Vector3d lambda_dir_C = -WR * f.R_C_from_O.col(2);  // a unit inflow ratio, down through the disc
    const Eigen::Vector3d wind_C = f.R_C_from_O * wind_O;
    const Eigen::Matrix3d R_C_from_body = f.R_C_from_O * m.hub.R_O_from_body;
    // Equivalent tip flap and lag angles (eq 61 at R) for the multi-blade coordinates.
    double w_tip_flap = 0.0, w_tip_lag = 0.0, w_tip_flap_dot = 0.0;
    for (int k = 0; k < m.modal.count[0]; ++k) {
      w_tip_flap += m.tip_flap(k) * st.modal.q(m.modal.first[0] + k, i);
      w_tip_flap_dot += m.tip_flap(k) * st.modal.q_dot(m.modal.first[0] + k, i);
    }
    for (int k = 0; k < m.modal.count[1]; ++k) w_tip_lag += m.tip_lag(k) * st.modal.q(m.modal.first[1] + k, i);
    ws.flap_rad[i] = std::asin(w_tip_flap * inv_span);
    ws.lag_rad[i] = std::asin(w_tip_lag * inv_span);
    // d/dt asin(w / L) = w_dot / (L cos beta)
    ws.flap_rate_rad_s[i] = w_tip_flap_dot * inv_span / std::cos(ws.flap_rad[i]);
    if (o.fuselage && !m.fuselage_row_lookup)  // the operator's velocity at each element (rotor_model.hpp, "Fuselage-induced velocity")
      for (int j = 0; j < ne; ++j) {
        const std::size_t p = static_cast<std::size_t>(i * ne + j);
        const int ir = m.fuselage_radial_index[static_cast<std::size_t>(j)];
        const Eigen::Vector3d fus_body =
            ir >= 0 ? o.fuselage->induced_velocity(ws.fuselage_onset, ir, ws.psi_blade_rad[i])
                    : o.fuselage->induced_velocity_at(ws.fuselage_onset, m.r_m[static_cast<std::size_t>(j)],
                                                      ws.psi_blade_rad[i]);
        ws.fuselage_induced_body_m_s.x[p] = fus_body.x();
        ws.fuselage_induced_body_m_s.y[p] = fus_body.y();
        ws.fuselage_induced_body_m_s.z[p] = fus_body.z();
      }
    // 2-3. Elastic deflections and element kinematics (eqs 60-74), all elements of the blade at once.
    deflections(element_shapes, m.modal, st.modal, i, ws.deflection);
    blade_element_kinematics(f, m.stations.data(), ne, deflection_arrays, ka);
    if (m.root_inertia.size() > 0) root_inertia_kinematics(m, st.modal, f, i, ws.root_inertia);
    // 4. Air velocity relative to the section: wind + inflow (down through the disc: -z_O) + fuselage - element.
    const LocalFlowBlade b{wind_C, R_C_from_body, lambda_dir_C, f.R_C_from_O, f.r_root_O_m};
    const double* lambda = ws.lambda_elements.col(i).data();
    if (!m.peters_he) ws.lambda_elements.col(i).setConstant(o.prescribed_inflow_ratio);
    int j = 0;
#if defined(__SSE2__)
    for (; j + 2 <= ne; j += 2) local_flow_lanes<v2d>(b, ka, lambda, j, static_cast<std::size_t>(i * ne), ws);
#endif
    for (; j < ne; ++j) local_flow_lanes<double>(b, ka, lambda, j, static_cast<std::size_t>(i * ne), ws);
    if (shift_wake_rate)  // the angle change this frame's inflow change makes (rotor_model.hpp)
      for (int e = 0; e < ne; ++e) {
        const std::size_t p = static_cast<std::size_t>(i * ne + e);
        const Eigen::Vector3d d = ws.R_b_from_A[p] * lambda_dir_C;  // a unit inflow ratio's air velocity in b
        const double dl = lambda[e] - st.lambda_previous(e, i);
        const double uy = ws.u_air_b.y[p], uz = ws.u_air_b.z[p];
        ws.alpha_wake_shift_rad[p] =
            lb_angle(flow_atan2(uz, -uy + 0.0)) - lb_angle(flow_atan2(uz - dl * d.z(), -(uy - dl * d.y()) + 0.0));
      }
  }
  if (shift_wake_rate) st.lb.shift_alpha_history(ws.alpha_wake_shift_rad.data());
  if (m.peters_he) {
    st.lambda_previous = ws.lambda_elements;
    st.has_lambda_previous = true;
  }

  // 5. Section loads: one LbBatch step for all elements, D'Alembert (eqs 77-78), loads to A_i,
  // generalised forces, root loads (eq 80).
  const SectionFlowInput flow{ws.u_air_b.in(), ws.pitch_rate_rad_s.data(), o.density_kg_m3, o.speed_of_sound_m_s};
  section_aero_loads(m.sections, flow, dt_s, st.lb, ws.sections);
  dalembert_loads(m.sections, {ws.a_p_b.in(), ws.theta_ddot_rad_s2.data()}, ws.sections);
  rotate_b_to_A(m.size(), ws.R_b_from_A.data(), ws.sections.df_b.in(), ws.df_A.out());
  rotate_b_to_A(m.size(), ws.R_b_from_A.data(), ws.sections.dm_b.in(), ws.dm_A.out());
  m.forcing->generalised_forces(ws.df_A.in(), ws.dm_A.in(), ws.Q.data());
  const bool root_points = m.root_inertia.size() > 0;
  if (root_points) {  // the blade inboard of the cut-out: its inertia in Q and at the root (eq 80 from eR)
    root_inertia_loads(m.root_inertia, ws.root_inertia);
    ws.Q += ws.root_inertia.Q;
  }
  if (o.tension_from_loads) {  // the tension of the loads, less the modes' nominal one (tension_stiffening.hpp)
    const TensionPoints elements{ne, m.width_m.data(), m.nominal_radial_load_N.data(), ws.df_A.x.data(), &m.flap,
                                 &m.lag};
    TensionPoints inner;
    if (root_points)
      inner = {m.root_inertia.size(), m.root_inertia.width_m.data(), m.root_nominal_radial_load_N.data(),
               ws.root_inertia.df_A.x.data(), &m.root_inertia.flap, &m.root_inertia.lag};
    add_tension_generalised_forces(elements, inner, m.modal, st.modal, nb, ws.tension_scratch.data(), ws.Q);
  }
  const int l0 = m.modal.first[1], nl = m.modal.count[1];
  for (int i = 0; i < nb; ++i)  // the lag softening counted once (rotor_model.hpp, stage 5)
    for (int k = 0; k < nl; ++k) {
      double Qk = ws.Q(l0 + k, i);  // in a register: the same subtractions in the same order
      for (int l = 0; l < nl; ++l) Qk -= m.lag_softening(k, l) * st.modal.q(l0 + l, i);
      ws.Q(l0 + k, i) = Qk;
    }
  blade_root_loads(static_cast<std::size_t>(nb), static_cast<std::size_t>(ne), m.width_m.data(), ws.r_p_A.in(),
                   ws.df_A.in(), ws.dm_A.in(), ws.root_A.data());
  if (root_points)
    for (int i = 0; i < nb; ++i) {
      ws.root_A[i].force_N += ws.root_inertia.root[i].force_N;
      ws.root_A[i].moment_Nm += ws.root_inertia.root[i].moment_Nm;
    }

  // 6. Modal response: one exact FOH step, the end load extrapolated 2 Q(t_n) - Q(t_n - h) for omega h <= 1,
  // held at Q(t_n) for the stiffer modes (rotor_model.hpp, stage 6).
  if (!st.has_Q_previous) st.Q_previous = ws.Q;
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < m.modal.n_modes(); ++k)
      ws.Q_end(k, i) = ws.Q(k, i) + m.end_load_extrapolation(k) * (ws.Q(k, i) - st.Q_previous(k, i));
  st.Q_previous = ws.Q;
  st.has_Q_previous = true;
  // Eq 80 complete at the root: the element loads leave out the elastic acceleration's D'Alembert load (stage 2)
  // and the torsion propeller moment (stage 5); add them with q'' = Q/M - 2 zeta w q' - w^2 q and q at t_n
  // (RotorModel::root_force_per_qddot). Without them the hub moments miss the blades' elastic inertia.
  modal_acceleration(m.modal, ws.Q, st.modal, ws.q_ddot);
  for (int i = 0; i < nb; ++i) {
    BladeRootLoads& r = ws.root_A[i];
    for (int k = m.modal.first[0]; k < m.modal.first[0] + m.modal.count[0]; ++k) {
      r.force_N.z() += m.root_force_per_qddot(k) * ws.q_ddot(k, i);
      r.moment_Nm.y() += m.root_moment_per_qddot(k) * ws.q_ddot(k, i);
    }
    for (int k = m.modal.first[1]; k < m.modal.first[1] + m.modal.count[1]; ++k) {
      r.force_N.y() += m.root_force_per_qddot(k) * ws.q_ddot(k, i);
      r.moment_Nm.z() += m.root_moment_per_qddot(k) * ws.q_ddot(k, i);
    }
    for (int k = m.modal.first[2]; k < m.modal.first[2] + m.modal.count[2]; ++k)
      r.moment_Nm.x() += m.root_moment_per_qddot(k) * ws.q_ddot(k, i) + m.root_moment_per_q(k) * st.modal.q(k, i);
  }
  advance_modes(m.modal, ws.Q, ws.Q_end, st.modal);

  // 7. Inflow: the aerodynamic force along z_O per unit span (thrust direction) drives Peters-He, and the
  // multi-blade flap rates the wake distortion (eqs 17-18): beta1c = (2/N) sum beta_i cos psi_i, so
  // d/dt beta1c = (2/N) sum (beta_i' cos psi_i - Omega beta_i sin psi_i), and beta1s likewise.
  RotorOutputs out;
  for (int i = 0; i < nb; ++i) {
    const double c = std::cos(ws.psi_blade_rad[i]), s = std::sin(ws.psi_blade_rad[i]);
    out.flap_1c_rate_rad_s += ws.flap_rate_rad_s[i] * c - W * ws.flap_rad[i] * s;
    out.flap_1s_rate_rad_s += ws.flap_rate_rad_s[i] * s + W * ws.flap_rad[i] * c;
  }
  out.flap_1c_rate_rad_s *= 2.0 / nb;
  out.flap_1s_rate_rad_s *= 2.0 / nb;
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
    ii.mu = mu;
    ii.lambda_f = lambda_f;
    ii.wind_azimuth_rad = ii.mu > 0.0 ? wrap_2pi(std::atan2(v_rel_hub_O.y(), v_rel_hub_O.x())) : 0.0;
    ii.pitch_rate_bar = hub.omega_O_rad_s.y() / W;   // nose-up turns the aft (psi = 0) side down
    ii.roll_rate_bar = -hub.omega_O_rad_s.x() / W;   // moves the psi = 90 deg side down
    ii.beta1c_rate_bar = out.flap_1c_rate_rad_s / W;  // beta1c > 0 raises the psi = 0 side
    ii.beta1s_rate_bar = out.flap_1s_rate_rad_s / W;  // beta1s > 0 raises the psi = 90 deg side
    out.lambda_mean = st.peters_he.lambda_m;
    // The lift of t_n is held over the frame while the blades turn through [psi_i, psi_i + Omega dt]: its time
    // average over the frame projects at the mid-frame azimuth (RotorOptions::inflow_forcing_mid_frame); by
    // default at psi_i, the frame's start (see the option for why).
    if (o.inflow_forcing_mid_frame)
      for (int i = 0; i < nb; ++i) ws.azimuth_rad(i) = wrap_2pi(ws.psi_blade_rad[i] + 0.5 * W * dt_s);
    if (o.implicit_wake_coupling) {  // -dL/dlambda of each element, attached flow (rotor_model.hpp)
      inflow::PetersHeWorkspace& pw = *ws.peters_he;
      pw.implicit_lift = true;
      for (int i = 0; i < nb; ++i) pw.lift_azimuth_rad(i) = ws.psi_blade_rad[i];  // where the lift was evaluated
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < ne; ++j) {
          const std::size_t p = static_cast<std::size_t>(i * ne + j);
          const double M = std::min(ws.sections.mach[p], 0.9);
          const double a = 2.0 * math::kPi / std::sqrt(1.0 - M * M);
          pw.lift_slope(j, i) = 0.5 * o.density_kg_m3 * m.sections.chord_m()[p] * a * WR * std::abs(ws.u_air_b.y[p]);
        }
    }
    if (o.inflow_forcing_extrapolated && !o.implicit_wake_coupling) {  // second-order forcing (rotor_model.hpp)
      const inflow::PetersHeModel& ph = *m.peters_he;
      inflow::PetersHeWorkspace& pw = *ws.peters_he;
      if (!st.has_lift_previous) st.lift_previous_N_m = ws.lift_N_m;
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < ne; ++j) {
          const double l = ws.lift_N_m(j, i);
          ws.lift_extrapolated_N_m(j, i) = l + 0.5 * (l - st.lift_previous_N_m(j, i));
          st.lift_previous_N_m(j, i) = l;
        }
      st.has_lift_previous = true;
      if (!m.all_wake_states_extrapolated) {  // the fast states keep the held lift's forcing
        inflow::generalized_forcing(ph, ws.lift_N_m, ws.azimuth_rad, W, o.density_kg_m3, pw);
        ws.tau_held_c = pw.tau_c;
        ws.tau_held_s = pw.tau_s;
      }
      inflow::generalized_forcing(ph, ws.lift_extrapolated_N_m, ws.azimuth_rad, W, o.density_kg_m3, pw);
      if (!m.all_wake_states_extrapolated) {
        pw.tau_c = (m.wake_forcing_extrapolated_c.array() > 0.5).select(pw.tau_c, ws.tau_held_c);
        pw.tau_s = (m.wake_forcing_extrapolated_s.array() > 0.5).select(pw.tau_s, ws.tau_held_s);
      }
      inflow::advance(ph, ii, dt_s, st.peters_he, pw);
    } else {
      inflow::step(*m.peters_he, ii, ws.lift_N_m, ws.azimuth_rad, dt_s, st.peters_he, *ws.peters_he);
    }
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

RotorOutputs rotor_step(const RotorModel& m, const RotorInputs& in, double dt_s, RotorState& st, RotorWorkspace& ws) {
  const RotorOptions& o = m.options_;
  if (!(std::abs(dt_s - o.dt_s) <= 1e-12 * o.dt_s))
    throw InputError("rotor_step: dt_s must equal the model's dt_s (the modal transitions are built for it)");
  const int k = o.steps_per_frame;
  if (k == 1) return rotor_own_step(m, in, dt_s, st, ws);
  const double h = dt_s / k;
  const RotorOutputs first = rotor_own_step(m, in, h, st, ws);
  RotorInputs later = in;
  for (int i = 1; i < k; ++i) {  // the body moves on along the frame's accelerations
    later.body.uvw_body_m_s = in.body.uvw_body_m_s + (i * h) * in.body.uvw_dot_body_m_s2;
    later.body.pqr_body_rad_s = in.body.pqr_body_rad_s + (i * h) * in.body.pqr_dot_body_rad_s2;
    rotor_own_step(m, later, h, st, ws);
  }
  return first;
}

}  // namespace rotorsim::rotor
