// Normalised associated Legendre functions and the Peters–He radial shape functions
// phi_j^r(rbar) = Pbar_j^r(nu)/nu, nu = sqrt(1 - rbar^2) (paper eq. 13; He's closed polynomial form).
// Header-only; nothing here allocates, so these may be called from a frame.
#pragma once

#include <cmath>

namespace rotorsim::math {

// n!! for n >= -1 (0!! = (-1)!! = 1). Exact in double for the n <= 60 this engine needs.
inline double double_factorial(int n) {
  double r = 1.0;
  for (int k = n; k > 1; k -= 2) r *= k;
  return r;
}

// Peters–He H_n^m = (n+m-1)!! (n-m-1)!! / [(n+m)!! (n-m)!!], n >= m >= 0.
inline double legendre_h(int n, int m) {
  return double_factorial(n + m - 1) * double_factorial(n - m - 1) /
         (double_factorial(n + m) * double_factorial(n - m));
}

// Associated Legendre function P_n^m(x), x in [-1, 1], WITHOUT the Condon–Shortley phase
// (same convention as std::assoc_legendre), by the stable upward recurrence in n.
inline double assoc_legendre_no_phase(int n, int m, double x) {
  if (m < 0 || n < m) return 0.0;
  const double s = std::sqrt(std::fmax(0.0, 1.0 - x * x));
  double pmm = 1.0;
  for (int k = 1; k <= m; ++k) pmm *= (2.0 * k - 1.0) * s;  // P_m^m = (2m-1)!! s^m
  if (n == m) return pmm;
  double pm1 = x * (2.0 * m + 1.0) * pmm;  // P_{m+1}^m
  for (int k = m + 2; k <= n; ++k) {
    const double pk = ((2.0 * k - 1.0) * x * pm1 - (k + m - 1.0) * pmm) / (k - m);
    pmm = pm1;
    pm1 = pk;
  }
  return pm1;
}

// rho_n^m with (rho_n^m)^2 = (n+m)! / [(n-m)! (2n+1)], so that the integral over nu in [0, 1] of
// Pbar_n^m(nu)^2 is 1 (P_n^m has parity (-1)^(n+m), hence half of the full-range norm).
inline double legendre_rho(int n, int m) {
  double ratio = 1.0;  // (n+m)!/(n-m)! as a product of n-m+1 .. n+m
  for (int k = n - m + 1; k <= n + m; ++k) ratio *= k;
  return std::sqrt(ratio / (2.0 * n + 1.0));
}

// Normalised Pbar_n^m(x) = P_n^m(x) / rho_n^m (no Condon–Shortley phase).
inline double normalized_assoc_legendre(int n, int m, double x) {
  return assoc_legendre_no_phase(n, m, x) / legendre_rho(n, m);
}

// Peters–He radial shape function phi_j^r(rbar) = Pbar_j^r(nu)/nu (paper eq. 13), j >= r+1, j + r odd.
// Evaluated by the upward recurrence in n with the factor 1/nu carried analytically: for n + r odd,
// P_n^r(nu) = nu * u_n, and u_n = [(2n-1) P_{n-1}^r - (n+r-1) u_{n-2}]/(n-r). This is stable and
// finite at rbar = 1 (nu = 0), unlike the closed polynomial whose alternating terms lose ~1e-9 at j = 21.
inline double radial_shape(int r, int j, double rbar) {
  const double nu = std::sqrt(std::fmax(0.0, 1.0 - rbar * rbar));
  double p_even = 1.0;  // P_r^r(nu) = (2r-1)!! rbar^r  (sqrt(1 - nu^2) = rbar)
  for (int k = 1; k <= r; ++k) p_even *= (2.0 * k - 1.0) * rbar;
  double u_odd = (2.0 * r + 1.0) * p_even;  // P_{r+1}^r / nu
  for (int n = r + 3; n <= j; n += 2) {
    // P_{n-1} (n-1+r even) from P_{n-2} = nu*u_{n-2} and P_{n-3}; then u_n.
    const double p_next_even = ((2.0 * n - 3.0) * nu * nu * u_odd - (n + r - 2.0) * p_even) / (n - 1.0 - r);
    const double u_next = ((2.0 * n - 1.0) * p_next_even - (n + r - 1.0) * u_odd) / (n - r);
    p_even = p_next_even;
    u_odd = u_next;
  }
  return u_odd / legendre_rho(j, r);
}

// The closed polynomial form of the same function (He's thesis; peters_he_inflow.md §2):
//   phi_j^r = sqrt((2j+1) H_j^r) * sum_{q=r,r+2,..,j-1} rbar^q (-1)^((q-r)/2) (j+q)!! / [(q-r)!! (q+r)!! (j-q-1)!!]
// Kept as an independent check of radial_shape (accurate to ~1e-12 for j <= 13).
inline double radial_shape_polynomial(int r, int j, double rbar) {
  double sum = 0.0;
  double power = std::pow(rbar, r);
  const double rbar2 = rbar * rbar;
  for (int q = r; q <= j - 1; q += 2) {
    const double sign = (((q - r) / 2) % 2 == 0) ? 1.0 : -1.0;
    sum += sign * power * double_factorial(j + q) /
           (double_factorial(q - r) * double_factorial(q + r) * double_factorial(j - q - 1));
    power *= rbar2;
  }
  return std::sqrt((2.0 * j + 1.0) * legendre_h(j, r)) * sum;
}

// The same function from its definition Pbar_j^r(nu)/nu (paper eq. 13); only for rbar < 1.
inline double radial_shape_from_legendre(int r, int j, double rbar) {
  const double nu = std::sqrt(1.0 - rbar * rbar);
  return normalized_assoc_legendre(j, r, nu) / nu;
}

}  // namespace rotorsim::math
