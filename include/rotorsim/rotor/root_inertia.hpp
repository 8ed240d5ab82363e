// The blade between its root eR and the aerodynamic cut-out, as inertia-only points (paper eq 80: the root
// loads integrate the aerodynamic AND inertial loads over [eR, R]; eqs 77-78 with f_aero = m_aero = 0 there).
//
// Why: the modal analysis holds the whole blade from eR (its generalised masses and the centrifugal tension
// T(r) include the root fitting inboard of the cut-out), so the curvature form eq 79 carries that mass's loads;
// eq 80 summed over the aerodynamic elements alone leaves them out (docs/rotor.md, "eq 79 vs eq 80"): the
// centrifugal force of the root fitting at its coned and flapped height, its Coriolis and hub-motion
// inertia, and its weight in the hub loads' D'Alembert sum. The points are a midpoint quadrature of n equal
// widths over [eR, root_cutout_m] (RotorOptions::root_inertia_points); none when the cut-out is at the root.
// Their kinematics are the aerodynamic elements' (eqs 60-74, element_kinematics.hpp), their loads eq 77-78's
// D'Alembert part alone, projected on the modes (modal_forcing.hpp) and summed at the root (root_loads.hpp)
// with the elements' (rotor_step, stage 5). Set up once in RotorModel; constant after.
#pragma once

#include "rotorsim/blade/blade_modes.hpp"
#include "rotorsim/rotor/element_kinematics.hpp"
#include "rotorsim/rotor/modal_forcing.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/section_loads.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

namespace rotorsim::rotor {

struct RootInertiaPoints {
  std::vector<ElementStation> stations;  // per point (the same on every blade), from the root
  std::vector<double> r_m, width_m;      // centres from the shaft and quadrature widths, m
  // Mass, polar inertia and c.g. offset of the points (chord: the blade's, unused); empty: no points.
  std::optional<SectionModel> sections;
  blade::ShapeTable flap, lag, torsion;  // the rotor's retained modes sampled at r_m
  std::unique_ptr<ModalForcing> forcing;
  int size() const noexcept { return static_cast<int>(r_m.size()); }
};

// Midpoint quadrature of n equal widths over [root_offset_m, root_cutout_m]: centres and widths. Empty when
// n == 0 or the cut-out is at the root.
void root_inertia_quadrature(int n, double root_offset_m, double root_cutout_m, std::vector<double>& r_m,
                             std::vector<double>& width_m);

// Scratch of the points for all blades (blade-major, n_blades x size()), allocated once.
struct RootInertiaWorkspace {
  RootInertiaWorkspace(const RootInertiaPoints& points, int n_blades, int n_modes);
  Eigen::MatrixXd deflection;  // size() x 6: one blade's elastic deflections and rates (rotor_step stage 2)
  Eigen::MatrixXd kinematics;  // size() x 20: one blade's kinematics, by columns (stage 3)
  ElementVectorStore a_p_b, r_p_A, df_A, dm_A;  // r_p_A, df_A, dm_A resolved in C_i as the elements' (stage 1)
  std::vector<double> theta_ddot_rad_s2;
  std::vector<Eigen::Matrix3d> R_b_from_C;
  std::optional<SectionWorkspace> sections;
  Eigen::MatrixXd Q;                // n_modes x n_blades: the points' generalised forces
  std::vector<BladeRootLoads> root;  // per blade: the points' eq 80 sum about the root
};

// The points' D'Alembert loads (eqs 77-78 with no aerodynamic part) from ws.a_p_b, ws.theta_ddot_rad_s2, rotated
// to C_i by ws.R_b_from_C, into ws.df_A, ws.dm_A; their generalised forces ws.Q and their root loads ws.root
// (eq 80 over [eR, cut-out]). Allocation-free; nothing to do without points.
void root_inertia_loads(const RootInertiaPoints& points, RootInertiaWorkspace& ws) noexcept;

}  // namespace rotorsim::rotor
