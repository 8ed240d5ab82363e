// Blade flap and chord bending and torsion moments at any radial station (issue 14, "Hub loads": "from the
// modal curvatures and from integrating the loads outboard (compare)"), two ways:
//
//  (a) curvature form, paper eq 79 generalised from the root to a station s, with the structural damping's moment:
//        M^A(s) = ( GJ(s) theta'(s),  -EI_F(s) w_F''(s),  -EI_L(s) w_L''(s) )  +  M_damping^A(s)
//      The structural damping is internal to the blade: like the elastic moment, its moment is carried by the root to
//      the hub, and it resists the rate of bending (a flap rate up adds positive flap bending, as a deflection up
//      does). The modal equation holds it as C_k q_k' (C_k = 2 zeta_k w_k M_k); the load distribution that gives
//      exactly this diagonal modal damping is the mode's inertia distribution, (C_k / M_k) m phi_k q_k' (the modes
//      are orthogonal in m). M_damping^A(s) is the moment at s of that load, outboard of s, on the undeflected blade:
//      per mode, the mode's D'Alembert load per unit q'' (BladeMomentModel::damping_moment_per_qddot) times
//      q''_damping = -2 zeta_k w_k q_k', the part of q'' that eq 80's elastic-acceleration term holds. Without it eq
//      79 and eq 80 differed by the damping's moment, first order in the 1P flapping: 5.3 % of the root flap moment in
//      hover at 1 deg of cyclic, 6.7 % (flap) and 3.2 % (lag) at mu = 0.3 (docs/rotor.md "eq 79 vs eq 80"). Modes
//      that respond quasi-statically (ModalResponseModel::quasi_static) have no modelled q'' and add nothing.
//      w'' and theta' from the modal coordinates and the mode curvatures and slopes sampled ONCE at set-up at
//      the stations (blade::ModeSet::sample); EI_F, EI_L, GJ linear in the blade description's station tables
//      (as the modal analysis reads them, blade/shape_functions.hpp). Signs: hub_loads.hpp,
//      root_moment_from_stiffness_A (flap w_F along z_A, lag w_L along -y_A, torsion nose up about x_A).
//  (b) force-integration form, paper eq 80 generalised: the moment about the deflected station point r_s of
//      every load outboard of s,
//        M^A(s) = sum_{elements outboard of s} w_j ( (r_p - r_s) x df^A + dm^A ),
//      df, dm the element loads per unit span (eqs 77-78) resolved in A_i, r_p the element positions (eq 60),
//      r_s the station's point on the deflected elastic axis by the same eq 60 geometry (the rod from the root
//      at the equivalent flap and lag angles of eq 61). The element that straddles s contributes the part of
//      its width outboard of s (its load density is constant over its width, the midpoint rule), at the
//      centroid of that part (element positions interpolated linearly in r): so a load that is constant on
//      each element is integrated exactly at any station, and at s = eR the sum is eq 80 (root_loads.hpp).
//
// Frame and sign convention, which make (a) and (b) comparable: both are the moment that the blade OUTBOARD
// of s exerts on the part inboard of it (the moment the root passes to the hub at s = eR, as eq 79's
// cantilever in hub_loads.hpp), resolved in the blade-root frame A_i (x_A outward, y_A towards the leading
// edge, z_A up, with the collective). A_i, not the deflected section frame at s, because the modal model is
// linear in A_i's directions: the modes are uncoupled flap along z_A and lag along -y_A (blade/modal_analysis.
// hpp) and the generalised forces are the loads projected in A_i (modal_forcing.hpp), so the modal solution
// balances the A_i components; the deflected frame differs by the slopes (first order in the deflection),
// which the linear modal model does not resolve. The conventional internal bending moments follow as
// flap = -M_y (EI_F w_F'', > 0 when the outboard loads act upward), lag = -M_z (EI_L w_L'', > 0 for loads
// lagging the blade), torsion = M_x (GJ theta', > 0 nose up).
//
// What (b) must hold to balance the modal equation (the terms of that equation that the rotor step's
// workspace loads do not contain; given apart, `modal_terms_A`, so the workspace loads' own sum is visible):
//  - the D'Alembert load of the elastic acceleration, which the step leaves out of the kinematics (its part
//    along each mode is the modal mass's M q'', rotor_model.hpp stage 2): -m w_F'' (z_A), +m w_L'' (y_A,
//    lag is along -y_A), -I_theta theta'' (x_A), per unit span, with q'' = Q/M - 2 zeta w q' - w^2 q at t_n
//    (elastic_rates.hpp modal_acceleration, Q the step's generalised forces);
//  - the propeller moment of the elastic twist, -Omega^2 (I_theta - 2 I_zeta) theta_el about x_A, which the
//    modal analysis puts into the torsion frequencies (blade/modal_analysis.hpp) and eq 78's D'Alembert moment
//    does not hold (rotor_model.hpp stage 5).
// The loads of the step hold the centrifugal tension and the lag's in-plane softening through the exact
// kinematics (the softening is taken out of Q_lag because the frequencies hold it too: it counts once), so
// (b)'s arms (r_p - r_s) x df carry the tension stiffening that the modal analysis has as T(r) w'^2.
//
// Timing: everything refers to the instant t_n of a rotor_step: the workspace after the step (loads,
// positions, Q) and the modal state BEFORE it (rotor_step advances the state to t_n+1; copy
// RotorState::modal before the call). Evaluation allocates nothing.
#pragma once

#include "rotorsim/blade/blade_description.hpp"
#include "rotorsim/blade/blade_modes.hpp"
#include "rotorsim/rotor/element_arrays.hpp"
#include "rotorsim/rotor/modal_response.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotorsim::rotor {

// Constant data (set-up; allocates, throws InputError for a station outside [eR, R], modes that are not the
// rotor's, or a curvature form asked for without a blade description).
class BladeMomentModel {
 public:
  // The modes and stiffness of the rotor's options: blade_description (solved again exactly as rotor_setup
  // does; checked against the rotor's sampled shapes) or blade_modes plus `stiffness`; rigid blades (no
  // modes): only the force form, the curvature form is zero.
  BladeMomentModel(const RotorModel& rotor, std::vector<double> stations_m,
                   const blade::BladeDescription* stiffness = nullptr);

  int n_blades = 0, n_elements = 0, n_stations = 0;
  double omega_rad_s = 0.0, root_offset_m = 0.0;
  std::vector<double> stations_m;  // from the rotor centre, in [eR, R]
  // Curvature form: the rotor's retained modes at the stations, and the stiffness there.
  blade::ShapeTable flap, lag, torsion;        // (station, mode), first modes_per_dof columns
  std::vector<double> EI_flap_N_m2, EI_lag_N_m2, GJ_N_m2;
  ModalResponseModel modal;                    // copy of the rotor's (mode order, q'' from the modal equation)
  // Force form over one set of load points of a blade (the rotor's elements, or its inertia-only points inboard of
  // the cut-out, root_inertia.hpp): per station the first point wholly outboard, and the straddled point (-1:
  // none) with the width of it outboard of s and the centroid of that part, interpolated between points a and b.
  // Per point: mass, polar inertia, propeller inertia I_theta - 2 I_zeta (kg/m, kg m), and the rotor's shapes
  // there, for the modal terms.
  struct LoadPoints {
    int n = 0;
    std::vector<int> first_outboard, straddled, centroid_a, centroid_b;
    std::vector<double> straddled_width_m, centroid_t;
    std::vector<double> width_m;
    std::vector<double> mass_kg_m, polar_kg_m, propeller_kg_m;
    blade::ShapeTable flap, lag, torsion;
  };
  LoadPoints elements, root_points;  // eq 80 from eR: both (the root points empty when the rotor has none)
  // (a)'s damping term: per station and mode, the moment at the station of the mode's D'Alembert load per unit q''
  // (flap -m phi_F along z_A, lag +m phi_L along y_A, torsion -I_theta phi_T about x_A) outboard of it, on the
  // undeflected blade (elements and root points), in the component of the mode's DOF (flap y, lag z, torsion x):
  // N m s^2 per m (flap, lag) or per rad (torsion). At the root it is RotorModel::root_moment_per_qddot.
  Eigen::MatrixXd damping_moment_per_qddot;  // n_stations x n_modes
};

// Scratch, allocated once.
struct BladeMomentWorkspace {
  explicit BladeMomentWorkspace(const BladeMomentModel& model);
  Eigen::MatrixXd q_ddot;      // n_modes x n_blades
  ElementVectorStore df_modal_A, dm_modal_A;  // the modal terms per unit span (see the top of the file)
  ElementVectorStore root_df_modal_A, root_dm_modal_A;  // the same at the inertia-only points
  std::vector<BladeRootLoads> root_points_root;         // the root points' modal terms at the root, per blade
  std::vector<Eigen::Vector3d> r_s_A;         // station points, n_blades x n_stations
};

// Moments the outboard blade exerts on the inboard part, in A_i (N m): index i * n_stations + s.
struct BladeMoments {
  explicit BladeMoments(const BladeMomentModel& model);
  std::vector<Eigen::Vector3d> curvature_A;    // (a), complete: the elastic moment plus structural_damping_A
  std::vector<Eigen::Vector3d> structural_damping_A;  // (a)'s damping term alone (the elastic moment is the difference)
  std::vector<Eigen::Vector3d> loads_A;        // (b) from the workspace loads as the step computed them
  std::vector<Eigen::Vector3d> modal_terms_A;  // (b)'s modal terms: elastic-acceleration D'Alembert + propeller
  // The modal terms' root force and moment per blade (eq 80 over the whole span, in A_i, about the root): what
  // the hub loads of rotor_step (eq 80 on the workspace loads) leave out; n_blades values.
  std::vector<BladeRootLoads> modal_terms_root;
  Eigen::Vector3d integrated_A(int blade, int station) const {  // (b) complete: loads + modal terms
    const auto p = static_cast<std::size_t>(blade * n_stations + station);
    return loads_A[p] + modal_terms_A[p];
  }
  int n_stations = 0;
};

// Conventional internal moments from a moment in A_i (see the top of the file).
inline double flap_bending_N_m(const Eigen::Vector3d& M_A) { return -M_A.y(); }
inline double lag_bending_N_m(const Eigen::Vector3d& M_A) { return -M_A.z(); }
inline double torsion_N_m(const Eigen::Vector3d& M_A) { return M_A.x(); }

// (a) at every station of every blade from the modal coordinates at t_n. Allocates nothing.
void blade_moments_from_curvature(const BladeMomentModel& model, const ModalState& modal_at_tn, BladeMoments& out);

// (b) at every station of every blade, from the rotor workspace after a step (ws.df_A, ws.dm_A, ws.r_p_A,
// ws.Q) and the modal state at the same instant (before the step). Allocates nothing.
void blade_moments_from_loads(const BladeMomentModel& model, const RotorWorkspace& ws, const ModalState& modal_at_tn,
                              BladeMomentWorkspace& bw, BladeMoments& out);

// The sum of (b) over explicit arrays of the elements (n_blades x n_elements, blade-major; r_s_A per blade and
// station): the kernel of blade_moments_from_loads (which adds the root points' part), exposed for closed-form
// tests. Allocates nothing.
void outboard_moments(const BladeMomentModel& model, ElementVectorsIn r_p_A_m, ElementVectorsIn df_A_N_m,
                      ElementVectorsIn dm_A_Nm_m, const Eigen::Vector3d* r_s_A_m, Eigen::Vector3d* out);

}  // namespace rotorsim::rotor
