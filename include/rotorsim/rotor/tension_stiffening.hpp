// The tension of the element loads' radial components, as it stiffens the flap and lag modes (the geometric
// stiffness of the deflected blade under the loads it carries).
//
// The modes hold the stiffening of the nominal centrifugal tension T0(r) = Omega^2 * integral_r^R m s ds of the
// undeflected blade (blade/modal_analysis.hpp: K(Omega) = K0 + Omega^2 K2). The step's loads (eqs 77-78) hold the
// actual radial loads: the centrifugal force at the deflected, foreshortened positions, the Coriolis force of the
// elastic velocities (a lag rate, and a flap rate along the pitched flap direction, move the blade in the plane of
// rotation, and 2 Omega x v is radial), the aerodynamic radial force. Eq 80 sums these with the deflected arms; the
// modal equations, which project only the transverse loads on the transverse mode shapes, did not see them. Their
// difference dT(r) = T(r) - T0(r) does virtual work through the foreshortening u(r) = 1/2 integral (w'^2 + v'^2):
//   Q_k -= integral_eR^R dT(r) w'(r) phi_k'(r) dr     (flap modes; lag likewise with v),
// the potential 1/2 integral T w'^2 of the tension differentiated by q_k, less the T0 part the modes already hold.
// This is the elastic form of the rigid flap-lag equations' Coriolis coupling through the coning (the 2 beta0
// zeta' term of the flap equation: the radial Coriolis force of the lag rate on the coned blade).
//
// Discretisation: the midpoint rule of the elements and of the root inertia points (rotor/root_inertia.hpp), with
// T at a point = the radial loads outboard of it plus half its own, and T0 by the same sums of m Omega^2 r.
#pragma once

#include "rotorsim/blade/blade_modes.hpp"
#include "rotorsim/rotor/modal_response.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotorsim::rotor {

// One set of points along a blade, root to tip, the same on every blade.
struct TensionPoints {
  int n = 0;                           // points per blade
  const double* width_m = nullptr;     // quadrature width, m
  const double* nominal_load_N = nullptr;   // m Omega^2 r w of each point (the same on every blade), N
  const double* radial_load_N_m = nullptr;  // the step's radial load per unit span (x of C_i), blade-major, N/m
  const blade::ShapeTable* flap = nullptr;  // the retained modes sampled at the points
  const blade::ShapeTable* lag = nullptr;
};

// Adds -integral dT w' phi_k' (flap) and -integral dT v' phi_k' (lag) to Q (n_modes x n_blades) for every blade.
// `outer` are the elements (the tension starts at the tip), `inner` the points inboard of them (may be empty).
// The slopes are those of `modal` at t_n. `scratch` holds at least 2 (outer.n + inner.n) doubles. Allocation-free.
void add_tension_generalised_forces(const TensionPoints& outer, const TensionPoints& inner,
                                    const ModalResponseModel& modal, const ModalState& modal_state, int n_blades,
                                    double* scratch, Eigen::Ref<Eigen::MatrixXd> Q);
// The nominal radial loads of points of mass per length m (kg/m) at r (m) with widths w (m): m Omega^2 r w, N.
std::vector<double> nominal_radial_loads(const std::vector<double>& mass_kg_m, const std::vector<double>& r_m,
                                         const std::vector<double>& width_m, double omega_rad_s);

}  // namespace rotorsim::rotor
