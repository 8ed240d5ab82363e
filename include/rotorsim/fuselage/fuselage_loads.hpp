// Fuselage aerodynamic loads (issue 15 item 4): the Helisim polynomials of Padfield's Appendix 4B (forces and
// moments at 30.48 m/s against fuselage incidence alpha_f and sideslip beta_f, scaled with the dynamic pressure;
// valid for |alpha_f|, |beta_f| < 20 deg [H]) blended into large-angle tables that reach +-90 deg (and reversed
// flow, +-180 deg), about the fuselage reference point (the CG here: the polynomials are given about it), body axes.
//
// Angles (Padfield 4B): alpha_f = atan2(w, u), beta_f = asin(v / V) with (u, v, w) the fuselage's velocity relative
// to the air, V its magnitude; q = rho V^2 / 2.
// Small angles: X = (q_xz / q_ref) P_X(alpha_f), Z and M likewise in alpha_f; Y = (q / q_ref) P_Y(beta_f), N likewise
// (P the polynomials). The incidence components take the dynamic pressure of the flow in the plane of symmetry,
// q_xz = rho (u^2 + w^2) / 2 [E]: equal to q in forward flight at small sideslip, and zero in pure sideways flight,
// where a drag along x from alpha_f = atan2(0, 0) would be meaningless.
// Large angles [E]: the shapes of Padfield's generalised Table 4B.4 (C_xf, C_zf, C_mf against alpha, C_nf against
// beta; bo105.yaml reference data, signs read from OCR'd text), F = q k C(angle). Their reference area and length
// are not in the available excerpt, so each component's k (m^2, or m^3 for a moment) is fixed by continuity with
// its polynomial at the blend start: k = P(20 deg) / (q_ref C(20 deg)) (and at -20 deg for the negative side; a
// negative k, a table that contradicts the polynomial's sign, is refused). Sideslip has no usable table (C_nf's
// OCR'd signs contradict the polynomial's unstable yawing moment): the side force follows the flat plate's cross
// flow, C = -sin(b)|sin(b)|, the yawing moment the slender body's Munk moment, C = -sin(2 b), both scaled the same
// way [E]. Rolling moment: none available, zero [E]. Blend: the polynomial up to 20 deg, a smoothstep to the
// table over 20-30 deg, the table beyond.
// The main-rotor wake on the fuselage (the download in hover) is not in this module: the aircraft adds the rotor's
// downwash to the air the fuselage moves through (aircraft/fuselage_wake.hpp), so these loads see the washed flow.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace rotorsim::fuselage {

struct FuselagePolynomials {
  double reference_speed_m_s = 30.48;
  std::vector<double> X_N_vs_alpha, Y_N_vs_beta, Z_N_vs_alpha, M_N_m_vs_alpha, N_N_m_vs_beta;  // c0 + c1 a + ...
};

struct FuselageLoadsOptions {
  FuselagePolynomials polynomials;
  double density_reference_kg_m3 = 1.225;  // the density the polynomials were made at (q_ref = rho_ref V_ref^2 / 2)
  double blend_start_rad = 20.0 * 3.14159265358979323846 / 180.0;  // the polynomials' range [H]
  double blend_end_rad = 30.0 * 3.14159265358979323846 / 180.0;    // [E]
};

struct FuselageLoadsModel;
FuselageLoadsModel make_fuselage_loads_model(const FuselageLoadsOptions& options);  // InputError naming the option

struct FuselageLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_N_m = Eigen::Vector3d::Zero();
  double alpha_rad = 0.0, beta_rad = 0.0, dynamic_pressure_Pa = 0.0;
};

// velocity_rel_air_body_m_s: the fuselage's velocity relative to the air, body axes. Allocates nothing.
FuselageLoads fuselage_loads(const FuselageLoadsModel& m, const Eigen::Vector3d& velocity_rel_air_body_m_s,
                             double density_kg_m3);

// A piecewise-linear table on a strictly increasing grid (held inside; clamped at its ends).
struct AngleTable {
  std::vector<double> angle_rad, value;
  double operator()(double a) const;
};

struct FuselageLoadsModel {
  FuselageLoadsOptions options;
  double q_ref_Pa = 0.0;
  AngleTable cx, cz, cm, cn;  // Table 4B.4 shapes (C_xf, C_zf, C_mf vs alpha; C_nf vs beta)
  // Continuity scales k (see the top), for the negative [0] and positive [1] side of each component.
  std::array<double, 2> kx{}, kz{}, km{}, ky{}, kn{};
};

}  // namespace rotorsim::fuselage
