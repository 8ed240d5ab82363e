// Peters–He generalised dynamic wake with wake distortion: constant model, copyable state, preallocated
// workspace, and the per-frame functions (paper eqs 13–19; peters_he_inflow.md §4–§5).
#pragma once

#include "rotorsim/inflow/state_set.hpp"
#include "rotorsim/inflow/wake_distortion.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <cstdint>
#include <vector>

namespace rotorsim::inflow {

struct PetersHeOptions {
  int max_harmonic = 8;  // M
  int max_power = 10;    // P
  int n_blades = 4;
  double radius_m = 1.0;
  std::vector<double> element_rbar;        // blade-element centres r/R, strictly inside (0, 1]
  std::vector<double> element_width_rbar;  // their spans dr/R
  WakeDistortionParams distortion;
  double skew_refresh_tolerance = 1e-3;  // refactor L when X moved more than this since the last one
  double min_mass_flow = 1e-6;           // floor of V_T and V (AeroDyn floors V_T at 1e-6)
};

// What configuration and precomputation produce; constant during a flight.
struct PetersHeModel {
  StateSet set;
  int n_blades = 0;
  int n_elements = 0;
  double radius_m = 0.0;
  Eigen::VectorXd element_rbar, element_width_rbar;
  Eigen::MatrixXd phi_elements;        // n_elements x n_cos: phi of cosine state i at element k
  Eigen::MatrixXd phi_weighted_t;      // n_cos x n_elements: phi * width (load projection, eq. 14 RHS)
  Eigen::VectorXd inv_mass_c, inv_mass_s;  // 1/K_n^m
  Eigen::VectorXi harmonic_c, harmonic_s;  // r of each state
  Eigen::MatrixXd gamma_c, gamma_s;        // X-independent part of L^c, L^s
  // Spectral radius of M^-1 L^-1 (cos and sin blocks, max) on a grid X = 0, 0.05, ..., 1; sets the RK4
  // sub-step count so the explicit update stays stable for every X in [0, 1].
  Eigen::VectorXd stiffness_grid;
  int index_1c = 0;  // position of (1,2) in the cosine set (= n_mean)
  WakeDistortionParams distortion;
  double skew_refresh_tolerance = 1e-3;
  double min_mass_flow = 1e-6;
  int n_cos() const { return static_cast<int>(set.cosine.size()); }
  int n_sin() const { return static_cast<int>(set.sine.size()); }
};

// Throws rotorsim::InputError for an unsupported truncation or inconsistent element stations.
PetersHeModel make_peters_he_model(const PetersHeOptions& options);

// Options with `elements` stations at the Gauss–Legendre nodes on r/R in [0, 1] and their weights as
// widths: blade sums are then exact quadratures of the disc integrals for polynomial loadings.
PetersHeOptions gauss_station_options(int max_harmonic, int max_power, int n_blades, int elements,
                                      double radius_m);

// A flight's inflow state, a value type. States are kept in the shaft frame (psi from the shaft's
// reference azimuth); the wind-axis rotation of §4.3 is applied inside the step.
struct PetersHeState {
  Eigen::VectorXd alpha;  // cosine coefficients alpha_j^r
  Eigen::VectorXd beta;   // sine coefficients beta_j^r
  double lambda_m = 0.0;  // mean induced inflow (2/sqrt3)(L^-1 alpha)_1, positive down, over Omega R
  WakeDistortionState distortion;
  double skew_factored = 0.0;  // X at which L was last factored (part of the state: copies replay exactly)
  bool factored = false;
  // Reported, never silent: how often V_T/V hit the floor, X was clamped to 1, eqs 17–18 floored.
  std::uint64_t mass_flow_floor_count = 0;
  std::uint64_t skew_clamp_count = 0;
  std::uint64_t curvature_floor_count = 0;
};

PetersHeState make_state(const PetersHeModel& model);

// Flight condition seen by the rotor, non-dimensional with Omega R unless a unit is named.
struct InflowInputs {
  double omega_rad_s = 0.0;
  double density_kg_m3 = 1.225;
  double mu = 0.0;        // in-plane (edgewise) speed of the free stream relative to the disc
  double lambda_f = 0.0;  // free-stream flow normal to the disc, positive down through it
  double wind_azimuth_rad = 0.0;  // shaft azimuth of the downstream in-plane wind direction
  // Eqs 17–18 inputs over Omega, in the rotor's harmonic convention (psi = 0 downstream/tail,
  // psi increasing with rotation): pitch_rate_bar moves the psi = 0 side down (nose-up),
  // roll_rate_bar moves the psi = 90 deg side down; beta1c/1s rates are multiblade flap rates.
  double pitch_rate_bar = 0.0;
  double roll_rate_bar = 0.0;
  double beta1c_rate_bar = 0.0;
  double beta1s_rate_bar = 0.0;
};

// Scratch of a frame, allocated once for a model.
struct PetersHeWorkspace {
  explicit PetersHeWorkspace(const PetersHeModel& model);
  Eigen::MatrixXd lc, ls;
  // Explicit L^-1 blocks, formed at refresh (in-place Gauss–Jordan, src/inflow/dense_kernels.hpp): each
  // RK4 stage is then one matrix-vector product per block, faster than two triangular solves at these sizes.
  Eigen::MatrixXd inv_c, inv_s;
  Eigen::VectorXi pivot;   // row interchanges of the inverse (scratch, n_cos)
  Eigen::VectorXd column;  // multiplier column of the inverse (scratch, n_cos)
  Eigen::MatrixXd z_c;  // L^c^-1 [e_(0,1), e_(1,2)]
  Eigen::VectorXd z_s;  // L^s^-1 e_(1,2)
  Eigen::Matrix3d g;    // P^T L^-1 P
  double cached_skew = -1.0;
  bool cached = false;
  std::uint64_t refresh_count = 0;
  Eigen::VectorXd x_powers;
  Eigen::VectorXd tau_c, tau_s;  // generalised forces of the last forcing call, shaft frame
  Eigen::VectorXd a, b, a_stage, b_stage, ka[4], kb[4], ta, tb, ya, yb;  // wind-axis vectors
  Eigen::VectorXd coeff;           // n_cos
  Eigen::VectorXd cos_m, sin_m;    // cos(m x), sin(m x), m = 0..M
  // cos(m psi_q), sin(m psi_q) of each blade (M+1 x n_blades) at the azimuths in blade_azimuth_rad (NaN
  // until first use): shared by the forcing and the element inflow of a frame.
  Eigen::MatrixXd blade_cos, blade_sin;
  Eigen::VectorXd blade_azimuth_rad;
  // The lift's response to the inflow, taken implicitly (implicit_lift_coupling.hpp): set lift_slope (n_elements x
  // n_blades, -dL/dlambda in N/m per unit inflow ratio, >= 0), lift_azimuth_rad (n_blades: where the lift was
  // evaluated, the step's start) and implicit_lift = true before advance.
  bool implicit_lift = false;
  Eigen::MatrixXd lift_slope;
  Eigen::VectorXd lift_azimuth_rad;
  Eigen::VectorXd a0, b0, delta, rhs, row_p, row_s0, row_s1;  // the step's start, its increment, one element's rows
  Eigen::VectorXd trig_p, trig_0, trig_1;  // per state cos/sin(m psi) of a blade at the three azimuths (n_cos + n_sin)
  Eigen::VectorXd harm_c, harm_s;          // cos(m psi), sin(m psi), m = 0..M (scratch)
  Eigen::MatrixXd implicit_k;                   // I + (h/2) M^-1 G, n_cos + n_sin square
  Eigen::PartialPivLU<Eigen::MatrixXd> implicit_lu;
};

// Mass-flow parameters of §4.2 for a given lambda_m (floored at min_mass_flow and counted).
struct MassFlow {
  double v_t = 0.0;  // sqrt(mu^2 + lambda^2)
  double v = 0.0;    // [mu^2 + lambda (lambda + lambda_m)] / V_T
  double skew_x = 0.0;  // tan(chi/2), chi = atan2(mu, lambda), clamped to [0, 1]
  bool floored = false;
  bool clamped = false;
};
MassFlow mass_flow(const PetersHeModel& model, double mu, double lambda_f, double lambda_m);

// Generalised forces tau^c, tau^s (shaft frame) from blade-element lift per unit span in N/m,
// positive in the thrust direction (eq. 14–15 RHS; discrete form of peters_he_inflow.md §4.4).
// lift_N_m: n_elements x n_blades; azimuth_rad: n_blades. Writes ws.tau_c / ws.tau_s.
// Throws rotorsim::InputError when a load is not finite.
void generalized_forcing(const PetersHeModel& model, const Eigen::Ref<const Eigen::MatrixXd>& lift_N_m,
                         const Eigen::Ref<const Eigen::VectorXd>& azimuth_rad, double omega_rad_s,
                         double density_kg_m3, PetersHeWorkspace& ws);

struct StepReport {
  int substeps = 0;
  bool refreshed = false;
  double k_re = 0.0;
};

// Advances the inflow and wake-distortion states by dt_s with the forces in ws.tau_c / ws.tau_s
// (eqs 14–16 and 19). Allocation-free.
StepReport advance(const PetersHeModel& model, const InflowInputs& in, double dt_s, PetersHeState& state,
                   PetersHeWorkspace& ws);

// Forcing + advance in one call (one frame of the inflow stage).
StepReport step(const PetersHeModel& model, const InflowInputs& in,
                const Eigen::Ref<const Eigen::MatrixXd>& lift_N_m,
                const Eigen::Ref<const Eigen::VectorXd>& azimuth_rad, double dt_s, PetersHeState& state,
                PetersHeWorkspace& ws);

// Induced inflow lambda_i (over Omega R, positive down) at every element of every blade (eq. 13):
// out(k, q) at element k of blade q at shaft azimuth azimuth_rad(q). Allocation-free.
void inflow_at_elements(const PetersHeModel& model, const PetersHeState& state,
                        const Eigen::Ref<const Eigen::VectorXd>& azimuth_rad, Eigen::Ref<Eigen::MatrixXd> out,
                        PetersHeWorkspace& ws);

// Induced inflow at any point (rbar, psi) of the disc (eq. 13); evaluates phi on the fly.
double inflow_at(const PetersHeModel& model, const PetersHeState& state, double rbar, double psi_rad);

// Steady solution for the forces in ws.tau_c / ws.tau_s (§5): lambda_m from the momentum identity,
// distortion states at their quasi-steady targets, alpha = L (V^-1 tau/2). Returns Newton iterations.
int solve_steady(const PetersHeModel& model, const InflowInputs& in, PetersHeState& state, PetersHeWorkspace& ws);

// Refactors L(X) into the workspace (build + inverse + the curvature columns). Exposed for benchmarks.
void refresh_gain(const PetersHeModel& model, double skew_x, PetersHeWorkspace& ws);

// y = (L + K_Re C)^-1 a for the wind-axis cosine/sine vectors (the inverse in ws must be current).
void solve_gain(const PetersHeModel& model, const Eigen::Matrix3d& curvature, const Eigen::VectorXd& a,
                const Eigen::VectorXd& b, Eigen::VectorXd& ya, Eigen::VectorXd& yb, PetersHeWorkspace& ws);

}  // namespace rotorsim::inflow
