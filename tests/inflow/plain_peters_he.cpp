// Plain Peters–He reference (see plain_peters_he.hpp): every formula restated from peters_he_inflow.md.
#include "plain_peters_he.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rotorsim::inflow::plain {

double gamma_n(int n) {
  const double u = std::ldexp(1.0, -53);
  return n * u / (1.0 - n * u);
}

std::vector<Mode> modes(int max_harmonic, int max_power) {
  std::vector<Mode> out;
  for (int r = 0; r <= max_harmonic && r <= max_power; ++r) {
    for (int j = r + 1; j - 1 <= max_power; j += 2) out.push_back({r, j, false});
    if (r == 0) continue;
    for (int j = r + 1; j - 1 <= max_power; j += 2) out.push_back({r, j, true});
  }
  return out;
}

int find(const std::vector<Mode>& set, int r, int j, bool sine) {
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set[i].r == r && set[i].j == j && set[i].sine == sine) return static_cast<int>(i);
  return -1;
}

Real double_factorial(int n) {
  Real p = 1;
  while (n > 1) {
    p *= n;
    n -= 2;
  }
  return p;
}

Real h_coefficient(int n, int m) {
  return double_factorial(n + m - 1) * double_factorial(n - m - 1) / (double_factorial(n + m) * double_factorial(n - m));
}

namespace {

// Terms of the closed polynomial of §2 (without the normalisation), summed signed or in magnitude.
Real shape_sum(int r, int j, Real rbar, bool magnitude) {
  Real sum = 0;
  for (int q = r; q <= j - 1; q += 2) {
    const Real coefficient =
        double_factorial(j + q) / (double_factorial(q - r) * double_factorial(q + r) * double_factorial(j - q - 1));
    const Real sign = (((q - r) / 2) % 2 == 0 || magnitude) ? 1 : -1;
    sum += sign * coefficient * std::pow(std::abs(rbar), static_cast<Real>(q));
  }
  return std::sqrt((2 * j + 1) * h_coefficient(j, r)) * sum;
}

Real power(Real x, int k) {
  Real p = 1;
  for (int i = 0; i < k; ++i) p *= x;
  return p;
}

}  // namespace

Real shape(int r, int j, Real rbar) { return shape_sum(r, j, rbar, false); }
Real shape_magnitude(int r, int j, Real rbar) { return shape_sum(r, j, rbar, true); }

Real apparent_mass(int r, int j) { return (2 / kPi) * h_coefficient(j, r); }

Real gamma(int r, int j, int m, int n) {
  const Real root_h = std::sqrt(h_coefficient(n, m) * h_coefficient(j, r));
  if ((r + m) % 2 == 0) {
    // (-1)^((n+j-2r)/2) 2 sqrt((2n+1)(2j+1)) / [sqrt(H H) (n+j)(n+j+2)((n-j)^2 - 1)]
    const int e = (n + j - 2 * r) / 2;
    const Real sign = (e % 2 == 0) ? 1 : -1;
    return sign * 2 * std::sqrt(static_cast<Real>((2 * n + 1) * (2 * j + 1))) /
           (root_h * (n + j) * (n + j + 2) * ((n - j) * (n - j) - 1));
  }
  if (std::abs(j - n) != 1) return 0;
  // (pi/2) sgn(r - m) / [sqrt(H H) sqrt((2n+1)(2j+1))]
  return (kPi / 2) * (r > m ? 1 : -1) / (root_h * std::sqrt(static_cast<Real>((2 * n + 1) * (2 * j + 1))));
}

Matrix gain_matrix(const std::vector<Mode>& set, Real x) {
  const int n = static_cast<int>(set.size());
  Matrix l = Matrix::Zero(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const Mode& row = set[a];
      const Mode& col = set[b];
      if (row.sine != col.sine) continue;  // cosine and sine sets decouple (§4)
      const int r = row.r, m = col.r;
      const Real alternating = (std::min(r, m) % 2 == 0) ? 1 : -1;  // (-1)^min(r,m)
      Real factor;
      if (!row.sine && r == 0) factor = power(x, m);                                          // L^c, row r = 0
      else if (!row.sine) factor = power(x, std::abs(m - r)) + alternating * power(x, m + r);  // L^c, r >= 1
      else factor = power(x, std::abs(m - r)) - alternating * power(x, m + r);                 // L^s
      l(a, b) = factor * gamma(r, row.j, m, col.j);
    }
  return l;
}

Matrix mass_matrix(const std::vector<Mode>& set) {
  const int n = static_cast<int>(set.size());
  Matrix k = Matrix::Zero(n, n);
  for (int a = 0; a < n; ++a) k(a, a) = apparent_mass(set[a].r, set[a].j);
  return k;
}

Flow flow(Real mu, Real lambda_f, Real lambda_m) {
  Flow f;
  f.lambda_m = lambda_m;
  const Real lambda = lambda_f + lambda_m;
  f.v_t = std::sqrt(mu * mu + lambda * lambda);
  f.v = (mu * mu + lambda * (lambda + lambda_m)) / f.v_t;
  // tan(chi/2) with tan chi = mu/lambda: sin chi / (1 + cos chi) = (mu/V_T) / (1 + lambda/V_T).
  f.x = std::abs(mu) / (f.v_t + lambda);
  return f;
}

Matrix mass_flow_matrix(const std::vector<Mode>& set, const Flow& f) {
  const int n = static_cast<int>(set.size());
  Matrix v = Matrix::Zero(n, n);
  for (int a = 0; a < n; ++a) v(a, a) = (set[a].r == 0 && set[a].j == 1) ? f.v_t : f.v;
  return v;
}

Matrix curvature_matrix(const std::vector<Mode>& set, Real k_re, Real kappa_c, Real kappa_s, Real x) {
  const int n = static_cast<int>(set.size());
  Matrix d = Matrix::Zero(n, n);
  const int i0 = find(set, 0, 1, false), ic = find(set, 1, 2, false), is = find(set, 1, 2, true);
  if (i0 < 0 || ic < 0 || is < 0 || k_re == 0) return d;
  // J-GenHel (note §8), Pitt–Peters rows lambda_0, lambda_1c, lambda_1s; columns C_T, C_Mc, C_Ms:
  //   dL(T,1c) = K kappa_c / 2,  dL(T,1s) = K kappa_s / 2                    (hover, C)
  //   dL(1c,T) = K kappa_c (1/2 - 3/4 X^2),  dL(1s,T) = K kappa_s (1/2 + 3/4 X^2)   (C plus D's X^2 terms)
  // Peters–He modes: lambda_i = s_i alpha_i and tau_k = t_k C_k (§6, §4.4) with s = (sqrt3, sqrt7.5,
  // sqrt7.5), t = (sqrt3/2, sqrt7.5, sqrt7.5); alpha = L V^-1 tau/2 against lambda = L_PP V^-1 C gives
  // L_PH(i,k) = 2 L_PP(i,k) / (s_i t_k).
  const Real s0 = std::sqrt(3.0L), s1 = std::sqrt(7.5L);
  const Real t0 = std::sqrt(3.0L) / 2, t1 = std::sqrt(7.5L);
  d(i0, ic) = 2 * (k_re * kappa_c / 2) / (s0 * t1);
  d(i0, is) = 2 * (k_re * kappa_s / 2) / (s0 * t1);
  d(ic, i0) = 2 * (k_re * kappa_c * (0.5L - 0.75L * x * x)) / (s1 * t0);
  d(is, i0) = 2 * (k_re * kappa_s * (0.5L + 0.75L * x * x)) / (s1 * t0);
  return d;
}

Forcing forcing(const std::vector<Mode>& set, const Rotor& rotor, const Eigen::MatrixXd& lift_N_m,
                const Eigen::VectorXd& azimuth_rad, Real wind_azimuth_rad) {
  const int n = static_cast<int>(set.size());
  const int elements = static_cast<int>(rotor.rbar.size());
  Forcing f;
  f.tau = Vector::Zero(n);
  f.magnitude = Vector::Zero(n);
  const Real r3 = rotor.radius_m * rotor.radius_m * rotor.radius_m;
  const Real normal = rotor.density_kg_m3 * rotor.omega_rad_s * rotor.omega_rad_s * r3;
  int max_j = 0, max_r = 0;
  for (int a = 0; a < n; ++a) {
    const Mode& md = set[a];
    max_j = std::max(max_j, md.j);
    max_r = std::max(max_r, md.r);
    // tau_n^0c = 1/(2 pi) sum, tau_n^mc, tau_n^ms = 1/pi sum   (§4.4)
    const Real prefactor = (md.r == 0 ? 1 / (2 * kPi) : 1 / kPi) / normal;
    Real sum = 0, sum_abs = 0;
    for (int q = 0; q < rotor.blades; ++q) {
      const Real psi_w = static_cast<Real>(azimuth_rad(q)) - wind_azimuth_rad;
      const Real trig = md.sine ? std::sin(md.r * psi_w) : std::cos(md.r * psi_w);
      for (int k = 0; k < elements; ++k) {
        const Real load = static_cast<Real>(lift_N_m(k, q));
        sum += load * rotor.width_rbar[k] * shape(md.r, md.j, rotor.rbar[k]) * trig;
        sum_abs += std::abs(load) * rotor.width_rbar[k] * shape_magnitude(md.r, md.j, rotor.rbar[k]);
      }
    }
    f.tau(a) = prefactor * sum;
    f.magnitude(a) = prefactor * sum_abs;
  }
  // The library's longest path: elements + blades additions, the phi recurrence (~3j operations), the
  // angle-addition harmonics (~2 operations per harmonic), the scaling (a few).
  f.depth = elements + rotor.blades + 3 * max_j + 2 * max_r + 10;
  return f;
}

Vector solve(Matrix a, Vector b) {
  const int n = static_cast<int>(a.rows());
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int i = c + 1; i < n; ++i)
      if (std::abs(a(i, c)) > std::abs(a(p, c))) p = i;
    if (a(p, c) == 0) throw std::runtime_error("plain solve: singular matrix");
    a.row(c).swap(a.row(p));
    std::swap(b(c), b(p));
    for (int i = c + 1; i < n; ++i) {
      const Real f = a(i, c) / a(c, c);
      if (f == 0) continue;
      for (int k = c; k < n; ++k) a(i, k) -= f * a(c, k);
      b(i) -= f * b(c);
    }
  }
  Vector x(n);
  for (int i = n - 1; i >= 0; --i) {
    Real s = b(i);
    for (int k = i + 1; k < n; ++k) s -= a(i, k) * x(k);
    x(i) = s / a(i, i);
  }
  return x;
}

Matrix inverse(const Matrix& a) {
  const int n = static_cast<int>(a.rows());
  Matrix inv(n, n);
  for (int c = 0; c < n; ++c) inv.col(c) = solve(a, Vector::Unit(n, c));
  return inv;
}

Real norm_inf(const Matrix& a) { return a.cwiseAbs().rowwise().sum().maxCoeff(); }

Steady steady_for_lambda_m(const std::vector<Mode>& set, const Forcing& f, const Condition& c, Real lambda_m) {
  Steady s;
  s.flow = flow(c.mu, c.lambda_f, lambda_m);
  Matrix gain = gain_matrix(set, s.flow.x);
  if (c.k_re != 0) {
    // Eqs 17-18 (shaft frame), then the curvature pair into wind axes like any first-harmonic pair.
    const Real denominator = std::max(c.lambda_f + lambda_m, c.curvature_denominator_min);
    const Real kc = (c.pitch_rate_bar - c.beta1c_rate_bar) / denominator;
    const Real ks = (c.roll_rate_bar - c.beta1s_rate_bar) / denominator;
    const Real cb = std::cos(c.wind_azimuth_rad), sb = std::sin(c.wind_azimuth_rad);
    s.kappa_c_wind = kc * cb + ks * sb;
    s.kappa_s_wind = -kc * sb + ks * cb;
    gain += curvature_matrix(set, c.k_re, s.kappa_c_wind, s.kappa_s_wind, s.flow.x);
  }
  const Matrix v = mass_flow_matrix(set, s.flow);
  const int n = static_cast<int>(set.size());
  Vector y(n), y_abs(n);
  for (int a = 0; a < n; ++a) {
    y(a) = f.tau(a) / (2 * v(a, a));
    y_abs(a) = f.magnitude(a) / (2 * std::abs(v(a, a)));
  }
  s.alpha = gain * y;
  s.magnitude = gain.cwiseAbs() * y_abs;
  s.gain = gain;
  return s;
}

Steady steady(const std::vector<Mode>& set, const Forcing& f, const Condition& c) {
  const int i0 = find(set, 0, 1, false);
  if (!(f.tau(i0) > 0)) throw std::runtime_error("plain steady: needs positive thrust");
  // F(lambda_m) = (2/sqrt3) [(L + K_Re C)^-1 alpha(lambda_m)]_(0,1) - lambda_m decreases through its root.
  auto residual = [&](Real lm) {
    const Steady s = steady_for_lambda_m(set, f, c, lm);
    return (2 / std::sqrt(3.0L)) * solve(s.gain, s.alpha)(i0) - lm;
  };
  Real lo = 1e-9L, hi = 1;
  if (!(residual(lo) > 0 && residual(hi) < 0)) throw std::runtime_error("plain steady: root not bracketed");
  for (int it = 0; it < 200; ++it) {
    const Real mid = (lo + hi) / 2;
    if (mid == lo || mid == hi) break;
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return steady_for_lambda_m(set, f, c, (lo + hi) / 2);
}

Real inflow(const std::vector<Mode>& set, const Vector& alpha, Real rbar, Real psi_w) {
  Real l = 0;
  for (std::size_t a = 0; a < set.size(); ++a) {
    const Mode& md = set[a];
    l += shape(md.r, md.j, rbar) * alpha(a) * (md.sine ? std::sin(md.r * psi_w) : std::cos(md.r * psi_w));
  }
  return l;
}

Real inflow_magnitude(const std::vector<Mode>& set, const Vector& alpha_magnitude, Real rbar) {
  Real l = 0;
  for (std::size_t a = 0; a < set.size(); ++a) l += shape_magnitude(set[a].r, set[a].j, rbar) * alpha_magnitude(a);
  return l;
}

Matrix system_matrix(const std::vector<Mode>& set, const Matrix& gain, const Flow& f) {
  return -(inverse(mass_matrix(set)) * mass_flow_matrix(set, f) * inverse(gain));
}

Matrix expm(const Matrix& a) {
  const int n = static_cast<int>(a.rows());
  int squarings = 0;
  Real scale = 1;
  while (norm_inf(a) * scale > 0.25L) {
    scale /= 2;
    ++squarings;
  }
  const Matrix z = a * scale;
  Matrix term = Matrix::Identity(n, n), sum = Matrix::Identity(n, n);
  for (int k = 1; k <= 30; ++k) {  // ||z|| <= 1/4: the tail after 30 terms is below 1e-40
    term = term * z / static_cast<Real>(k);
    sum += term;
  }
  for (int k = 0; k < squarings; ++k) sum = sum * sum;
  return sum;
}

Matrix rk4_propagator(const Matrix& a, Real h) {
  const int n = static_cast<int>(a.rows());
  const Matrix z = h * a;
  const Matrix z2 = z * z;
  return Matrix::Identity(n, n) + z + z2 / 2 + z2 * z / 6 + z2 * z2 / 24;
}

}  // namespace rotorsim::inflow::plain
