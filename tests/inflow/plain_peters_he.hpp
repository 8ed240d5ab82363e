// A deliberately plain second implementation of the Peters–He finite-state wake, for the tests only.
//
// Written again from the published definitions (peters_he_inflow.md §2 shape functions, §4.1 apparent mass,
// §4.2 mass-flow matrix, §4.3 skew, §4.4 generalised forces, §4.5 He's closed-form gains, §5 steady
// solution, §8 the J-GenHel curvature increments), in a different form from src/inflow:
//  - long double throughout, so its own round-off (~1e-19) is negligible next to the library's (~1e-16);
//  - one state vector holding, harmonic by harmonic, the cosine modes and then the sine modes (the library
//    keeps two separate blocks ordered differently);
//  - every matrix dense and filled entry by entry from its closed form (L is zero between cosine and sine
//    modes instead of being two blocks), the phi_j^r by the closed polynomial (the library uses a
//    Legendre recurrence), X by the half-angle form mu/(V_T + lambda) (the library: tan(atan2/2)),
//    lambda_m by bisection on its definition (the library: Newton on the momentum identity), solves by
//    Gaussian elimination, transients by the matrix exponential or the RK4 propagator polynomial.
// Nothing here calls src/inflow or rotorsim::math.
//
// Each computed quantity comes with a "magnitude": the same computation on absolute values (|L|, |tau|,
// |coefficients| of the shape polynomial, |cos| -> 1). For a computation of depth N in double,
// |fl(f) - f| <= gamma_N * magnitude with gamma_N = N u / (1 - N u), u = 2^-53 (Higham, Accuracy and
// Stability of Numerical Algorithms, 2nd ed., §3.1, Lemma 3.1 and eq. 3.5): the tests set their round-off
// tolerances from it.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace rotorsim::inflow::plain {

using Real = long double;
using Matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

inline constexpr Real kPi = 3.141592653589793238462643383279502884L;

// Round-off constant of a depth-n computation in IEEE double (Higham eq. 3.5).
double gamma_n(int n);

// One inflow mode: lambda contribution phi_j^r(rbar) cos(r psi) (sine = false) or sin(r psi) (sine = true).
struct Mode {
  int r;
  int j;
  bool sine;
};

// Power truncation (note §3): r = 0..M, j = r+1, r+3, ... with j - 1 <= P; per harmonic the cosine modes,
// then the sine modes (r >= 1).
std::vector<Mode> modes(int max_harmonic, int max_power);

Real double_factorial(int n);  // n!!, 0!! = (-1)!! = 1
Real h_coefficient(int n, int m);  // H_n^m = (n+m-1)!!(n-m-1)!! / [(n+m)!!(n-m)!!]   (note §2)
// phi_j^r(rbar) = sqrt((2j+1) H_j^r) sum_q rbar^q (-1)^((q-r)/2) (j+q)!! / [(q-r)!! (q+r)!! (j-q-1)!!] (§2)
Real shape(int r, int j, Real rbar);
Real shape_magnitude(int r, int j, Real rbar);  // the same sum with every term taken positive
Real apparent_mass(int r, int j);  // K_j^r = (2/pi) H_j^r   (§4.1)
Real gamma(int r, int j, int m, int n);  // Gamma_jn^rm, response (r, j), load (m, n)   (§4.5)

// Gain matrix L(X) over the modes (§4.5): L^c and L^s entries, zero between a cosine and a sine mode.
Matrix gain_matrix(const std::vector<Mode>& set, Real x);
Matrix mass_matrix(const std::vector<Mode>& set);  // diag K_j^r

// Mass-flow parameters and skew (§4.2, §4.3).
struct Flow {
  Real lambda_m = 0, v_t = 0, v = 0, x = 0;
};
Flow flow(Real mu, Real lambda_f, Real lambda_m);
// diag(V_T for the (0,1) mode, V for every other mode)   (§4.2)
Matrix mass_flow_matrix(const std::vector<Mode>& set, const Flow& f);

// Wake-curvature increment K_Re C (+ the X^2 terms of D) in wind axes (note §8, J-GenHel 3-state form,
// mapped to the Peters–He modes (0,1), (1,2)c, (1,2)s): zero elsewhere.
Matrix curvature_matrix(const std::vector<Mode>& set, Real k_re, Real kappa_c, Real kappa_s, Real x);

struct Rotor {
  int blades = 0;
  Real radius_m = 0, omega_rad_s = 0, density_kg_m3 = 0;
  std::vector<Real> rbar, width_rbar;
};
struct Forcing {
  Vector tau, magnitude;
  int depth = 0;  // operations on the longest path of the library's sum (for gamma_n)
};
// tau of every mode in WIND axes (psi_w = psi - wind_azimuth) from the lift per unit span (N/m, thrust
// positive) at element k of blade q, lift(k, q), by the direct double sum of §4.4.
Forcing forcing(const std::vector<Mode>& set, const Rotor& rotor, const Eigen::MatrixXd& lift_N_m,
                const Eigen::VectorXd& azimuth_rad, Real wind_azimuth_rad);

Vector solve(Matrix a, Vector b);  // Gaussian elimination with partial pivoting
Matrix inverse(const Matrix& a);
Real norm_inf(const Matrix& a);

// Flight condition (over Omega R; rates over Omega in the shaft frame, as in InflowInputs).
struct Condition {
  Real mu = 0, lambda_f = 0, wind_azimuth_rad = 0;
  Real k_re = 0;  // 0: no curvature increment
  Real pitch_rate_bar = 0, roll_rate_bar = 0, beta1c_rate_bar = 0, beta1s_rate_bar = 0;
  Real curvature_denominator_min = 1e-3L;
};

struct Steady {
  Flow flow;
  Real kappa_c_wind = 0, kappa_s_wind = 0;
  Matrix gain;      // L(X) + K_Re C in wind axes
  Vector alpha;     // wind-axis modal coefficients
  Vector magnitude;  // |L + K_Re C| |V^-1| |tau|/2
};
// The steady modal coefficients for a given lambda_m: X, V from lambda_m, kappa from eqs 17-18, then
// alpha = (L + K_Re C) V^-1 tau / 2 (§5).
Steady steady_for_lambda_m(const std::vector<Mode>& set, const Forcing& f, const Condition& c, Real lambda_m);
// Steady solution: lambda_m is the root of (2/sqrt3) [(L + K_Re C)^-1 alpha(lambda_m)]_(0,1) = lambda_m
// (its definition, §4.2), found by bisection on the whole chain.
Steady steady(const std::vector<Mode>& set, const Forcing& f, const Condition& c);

// lambda(rbar, psi) = sum phi_j^r(rbar) alpha cos(r psi_w) or sin(r psi_w), psi_w = psi - wind azimuth
// (paper eq. 13), and its magnitude from the alpha magnitudes.
Real inflow(const std::vector<Mode>& set, const Vector& alpha, Real rbar, Real psi_w);
Real inflow_magnitude(const std::vector<Mode>& set, const Vector& alpha_magnitude, Real rbar);

// Transients of M a' + V (L + K_Re C)^-1 a = tau/2 with V, X, kappa frozen: a' = A a + b.
Matrix system_matrix(const std::vector<Mode>& set, const Matrix& gain, const Flow& f);  // A = -M^-1 V L^-1
Matrix expm(const Matrix& a);  // scaling and squaring of the Taylor series
// RK4 applied to a' = A a + b over a step h is a_{k+1} - a_ss = P(hA) (a_k - a_ss) with
// P(Z) = I + Z + Z^2/2 + Z^3/6 + Z^4/24 (the method's stability polynomial).
Matrix rk4_propagator(const Matrix& a, Real h);

// Index of (r, j, sine) in `set`, -1 if absent.
int find(const std::vector<Mode>& set, int r, int j, bool sine);

}  // namespace rotorsim::inflow::plain
