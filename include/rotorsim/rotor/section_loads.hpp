// Blade-element loads of the elastic rotor, all elements of all blades at once (structure of arrays,
// n = N_blades x N_elements, blade-major): the flow conditions of each section (angle of attack, Mach,
// yawed-flow sweep, reversed flow), the section loads through one aero::LbBatch step, turned into force
// and moment per unit span in the element frame b, and D'Alembert's sum of aerodynamic and inertial
// loads (paper eqs 77-78, the bracketed part, per unit span, still in b). Allocation-free after set-up.
//
// Element frame b (math/rotations.hpp R_b_from_O, eq 74): x_b outward along the elastic axis, y_b along
// the chord towards the leading edge, z_b normal to the chord, up (the suction side at positive alpha).
// The origin of b is the element's point on the elastic axis.
//
// Flow conditions, from u = the velocity of the AIR relative to the section in b (the caller forms it:
// wind + Peters-He inflow + fuselage-induced velocity - element velocity, all resolved in b):
//   alpha   = atan2(u_z, -u_y)   (rotor/flow_angle.hpp) air from ahead (u_y < 0) and from below (u_z > 0): alpha > 0;
//                                 air from the trailing edge (u_y > 0): |alpha| near pi (reversed flow;
//                                 the aerofoil tables cover -pi..pi and L-B reflects alpha onto
//                                 [-pi/2, pi/2] for its lags, aero/leishman_beddoes.cpp condition_alpha)
//   V_n     = sqrt(u_y^2 + u_z^2) the speed normal to the span: the 2-D aerofoil sees only this
//   M       = V_n / a,  q_n = rho V_n^2 / 2
//   sweep   = atan2(u_x, V_n)     the yaw angle of the flow (u_x > 0: air moving outward); not used by
//                                 the loads below, so not computed on the frame path (flow_sweep_rad)
// Yawed flow: the independence (sweep) principle of swept-wing theory: the pressure loads of a yawed
// section depend on the normal component alone, so alpha, Mach, the dynamic pressure and the L-B time
// scales (speed_m_s = V_n) use V_n. The radial component adds no lift; its only effect kept here is the
// radial drag of the viscous force, which acts along the total velocity of the air and so has a
// radial part D u_x / V_n with D = q_n c c_d (Johnson, Helicopter Theory, 1980, the blade-element
// forces of the forward-flight chapter: F_r = D u_R / U, U the normal speed; cited from memory for the
// form). c_d is L-B's total section drag: in attached flow mostly friction, which does act along the
// total velocity; in stall it is mostly pressure drag, which acts normal to the surface and has no
// spanwise part, so there the radial term is overstated (kept for simplicity, as in Johnson's form).
// Option YawedFlowDrag::None drops it (pure independence principle). Not modelled: the yawed-flow
// delay of dynamic stall and any cd(sweep) correction (both in the literature, neither in the paper).
//
// Section force per unit span in b, from L-B's normal (cn, chord-normal, + along z_b) and chord
// (cc, + towards the leading edge, + along y_b) coefficients, valid at every alpha including reversed
// flow (it is cl along (sin a, cos a) plus cd along the air's direction (-cos a, sin a) in (y_b, z_b)):
//   f_aero^b = ( [D u_x / V_n],  q_n c cc,  q_n c cn )
// Moment per unit span about the elastic axis, nose-up (+x_b) positive:
//   m_aero^b = ( q_n c^2 cm, 0, 0 ) + r_qc x f_aero^b,  r_qc = (0, y_qc, 0), y_qc the quarter chord's
// distance ahead of the elastic axis (option moment_about_elastic_axis; off: the moment about c/4).
//
// D'Alembert (eqs 77-78, per unit span, in b; the [T_i^b]^-1 to O is the caller's, or rotate_b_to_A):
//   df^b = f_aero^b - m' a_p^b
//   dm^b = m_aero^b - I_p' (theta_ddot, 0, 0) - m' (r_off x a_p^b),  r_off = (0, Y_offset, 0)
// m' = rho A (kg/m), I_p' = rho I_p (kg m^2/m), a_p^b the absolute acceleration of the elastic-axis point
// (eq 73), theta_ddot the torsional acceleration about x_b, Y_offset the c.g. ahead of the elastic axis.
#pragma once

#include "rotorsim/aero/lb_batch.hpp"
#include "rotorsim/rotor/element_arrays.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <vector>

namespace rotorsim::rotor {

enum class YawedFlowDrag {
  None,                // independence principle only: no radial force
  AlongTotalVelocity,  // the viscous drag acts along the total air velocity: radial part D u_x / V_n
};

struct SectionLoadOptions {
  YawedFlowDrag yawed_drag = YawedFlowDrag::AlongTotalVelocity;
  bool moment_about_elastic_axis = true;  // false: m_aero is the quarter-chord moment alone
};

// One radial station of a blade (the same for every blade).
struct SectionProperties {
  double chord_m;
  double quarter_chord_ahead_of_ea_m;     // y_b of the quarter chord from the elastic axis
  double mass_per_length_kg_m;            // rho A
  double polar_inertia_per_length_kg_m;   // rho I_p, kg m^2 per metre of span
  double cg_ahead_of_ea_m;                // Y_offset of eq 78
};

// The constant data of the stage, per element (replicated over the blades, blade-major).
class SectionModel {
 public:
  // Throws InputError on a non-positive chord, negative mass or inertia, a non-finite value, no blades.
  SectionModel(std::size_t n_blades, const std::vector<SectionProperties>& stations, SectionLoadOptions options = {});

  std::size_t n_blades() const noexcept { return n_blades_; }
  std::size_t n_elements() const noexcept { return n_elements_; }
  std::size_t size() const noexcept { return n_blades_ * n_elements_; }
  const SectionLoadOptions& options() const noexcept { return options_; }

  const std::vector<double>& chord_m() const noexcept { return chord_m_; }
  const std::vector<double>& quarter_chord_ahead_of_ea_m() const noexcept { return y_qc_m_; }
  const std::vector<double>& mass_per_length_kg_m() const noexcept { return mass_kg_m_; }
  const std::vector<double>& polar_inertia_per_length_kg_m() const noexcept { return inertia_kg_m_; }
  const std::vector<double>& cg_ahead_of_ea_m() const noexcept { return y_cg_m_; }

 private:
  std::size_t n_blades_ = 0, n_elements_ = 0;
  SectionLoadOptions options_;
  std::vector<double> chord_m_, y_qc_m_, mass_kg_m_, inertia_kg_m_, y_cg_m_;
};

// Flow at every section (caller-owned arrays, n values each).
struct SectionFlowInput {
  ElementVectorsIn u_air_b_m_s;    // velocity of the air relative to the section, in b
  const double* pitch_rate_rad_s;  // nose-up rotation rate of the chord about x_b (L-B's q terms)
  double density_kg_m3;
  double speed_of_sound_m_s;
};

// Motion of every section for the inertial loads (caller-owned arrays, n values each).
struct SectionInertiaInput {
  ElementVectorsIn a_p_b_m_s2;      // absolute acceleration of the elastic-axis point, in b (eq 73)
  const double* theta_ddot_rad_s2;  // torsional acceleration about x_b (eq 78)
};

// Scratch and results of the stage, allocated once for n elements.
struct SectionWorkspace {
  explicit SectionWorkspace(std::size_t n);
  std::size_t size() const noexcept { return alpha_rad.size(); }

  // section_flow
  std::vector<double> alpha_rad, mach, speed_normal_m_s, dynamic_pressure_Pa;
  // the L-B coefficients of the last step
  std::vector<double> cn, cc, cm, cl, cd, cn_circulatory, cn_impulsive;
  // section_aero_loads: aerodynamic force (N/m) and moment about the elastic axis (N m/m), in b
  ElementVectorStore f_aero_b, m_aero_b;
  // dalembert_loads: aerodynamic minus inertial, per unit span, in b
  ElementVectorStore df_b, dm_b;
};

// The yaw (sweep) angle of the flow at a section: u_x the radial component of the air velocity relative
// to it (u_air_b_m_s.x), v_normal its V_n (ws.speed_normal_m_s). In (-pi/2, pi/2]; pi/2 for purely
// radial flow. For diagnostics and yawed-flow extensions (e.g. a delayed dynamic stall).
inline double flow_sweep_rad(double u_x_m_s, double v_normal_m_s) noexcept { return std::atan2(u_x_m_s, v_normal_m_s); }

// alpha, Mach, V_n and q_n of every section into ws.
void section_flow(const SectionModel& model, const SectionFlowInput& in, SectionWorkspace& ws) noexcept;

// section_flow, then ONE lb.step(dt_s) of all n elements (lb.size() == model.size()), then f_aero^b and
// m_aero^b. The L-B state advanced is lb's.
void section_aero_loads(const SectionModel& model, const SectionFlowInput& in, double dt_s, aero::LbBatch& lb,
                        SectionWorkspace& ws) noexcept;

// df^b, dm^b (eqs 77-78 per unit span, in b) from ws.f_aero_b, ws.m_aero_b and the section motion.
void dalembert_loads(const SectionModel& model, const SectionInertiaInput& in, SectionWorkspace& ws) noexcept;

// v_A = R_b_from_A^T v_b for n elements (R_b_from_A: eq 74 without its A_i factor, one per element;
// = R_b_from_O R_A_from_O^T). The modal forcing and the root loads take loads resolved in A_i.
void rotate_b_to_A(std::size_t n, const Eigen::Matrix3d* R_b_from_A, ElementVectorsIn v_b,
                   ElementVectorsOut v_A) noexcept;

}  // namespace rotorsim::rotor
