// Inline exp(-x) for a batch of the step's lag factors, sin(pi u) on [0, 1] for the moment arm and
// sin, cos of alpha: branch-free so the compiler (and the batch kernel) can vectorise them, accurate to
// a few 1e-15 (the lags need far less; sin, cos to about an ulp).
// Local to the aero module (the math layer has no batch exponential).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace rotorsim::aero::detail {

// exp_neg, sin_pi_unit and sin_cos below are written once for T = double (lb_step) and for T = a GCC vector of
// doubles with I its 64-bit integer vector (LbBatch's lanes): the same operations in the same order, so
// every lane gives the scalar's bits. always_inline: the vector instances must be inlined into the
// batch kernel's AVX2 or SSE2 function, never called.
#define ROTORSIM_AERO_ALWAYS_INLINE inline __attribute__((always_inline))
// Their vector instances never cross a call (always_inline), so GCC's note on the ABI of returning
// 32-byte vectors without AVX does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// 2^(-j/256), j = 0..255, for exp_neg (set once at load time).
inline const std::array<double, 256> kExp2NegTable = [] {
  std::array<double, 256> t{};
  for (int j = 0; j < 256; ++j) t[static_cast<std::size_t>(j)] = std::exp2(-j / 256.0);
  return t;
}();

// e^{-x} for x in [0, 700], for T = double or a vector of doubles with I, U its signed and unsigned
// 64-bit integer vectors; callers clamp x to 700 (exp_neg: e^{-700} = 1e-304 stands for every larger x,
// far below any lag's resolution, and NaN). x = (256 m + j) ln2/256 + r,
// |r| <= ln2/512 (ln2/256 in two parts, kd ln2hi exact), e^{-x} = 2^-m 2^(-j/256) e^{-r}; e^{-r} by its
// degree-4 Taylor polynomial (truncation 4e-17) in Estrin's form (8 operations, 3 levels deep); 2^-m
// subtracted from the table value's exponent bits (exact: the product stays normal for x < 700).
template <class T, class I, class U>
ROTORSIM_AERO_ALWAYS_INLINE T exp_neg_clamped(T xc) noexcept {
  constexpr double k256Log2e = 369.32993046757462, kLn2Hi256 = 0.693147180369123816490 / 256.0,
                   kLn2Lo256 = 1.90821492927058770002e-10 / 256.0;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding and subtracting rounds to an integer
  const T shifted = xc * k256Log2e + kRound;  // the integer k = 256 m + j in the mantissa
  const T kd = shifted - kRound;
  const T r = (xc - kd * kLn2Hi256) - kd * kLn2Lo256;
  const T r2 = r * r;
  const T p = (1.0 - r) + r2 * ((0.5 - r * (1.0 / 6.0)) + r2 * (1.0 / 24.0));  // e^{-r}
  const I k = std::bit_cast<I>(shifted) - std::bit_cast<std::int64_t>(kRound);
  I table_bits;
  if constexpr (std::is_same_v<T, double>) {
    table_bits = std::bit_cast<std::int64_t>(kExp2NegTable[static_cast<std::size_t>(k & 255)]);
  } else {
    for (int l = 0; l < static_cast<int>(sizeof(T) / sizeof(double)); ++l)
      table_bits[l] = std::bit_cast<std::int64_t>(kExp2NegTable[static_cast<std::size_t>(k[l] & 255)]);
  }
  // k >= 0, so m = k >> 8 by a logical shift (AVX2 has no 64-bit arithmetic one).
  const I m = std::bit_cast<I>(std::bit_cast<U>(k) >> 8);
  return p * std::bit_cast<T>(table_bits - (m << 52));
}

// e^{-x[i]} for a batch of the step's lag factors, x[i] >= 0; x >= 700 (and NaN) give e^{-700}.
template <int N>
inline void exp_neg(const double (&x)[N], double (&out)[N]) noexcept {
  for (int i = 0; i < N; ++i) out[i] = exp_neg_clamped<double, std::int64_t, std::uint64_t>(x[i] < 700.0 ? x[i] : 700.0);
}

// sin(pi u) for u in [0, 1]: folded onto [0, 1/2], odd Taylor series of sin to degree 19 in pi u
// (truncation < 3e-16 at pi/2), evaluated by Estrin's scheme in y = (pi u)^2: four levels of
// multiply-adds instead of a chain of ten (the step evaluates it on its critical path).
template <class T>
ROTORSIM_AERO_ALWAYS_INLINE T sin_pi_unit_any(T u) noexcept {
  const T v = u < 0.5 ? u : 1.0 - u;
  const T x = 3.141592653589793 * v, y = x * x, y2 = y * y, y4 = y2 * y2, y8 = y4 * y4;
  const T p01 = 1.0 - y * (1.0 / 6.0), p23 = 1.0 / 120.0 - y * (1.0 / 5040.0);
  const T p45 = 1.0 / 362880.0 - y * (1.0 / 39916800.0), p67 = 1.0 / 6227020800.0 - y * (1.0 / 1307674368000.0);
  const T p89 = 1.0 / 355687428096000.0 - y * (1.0 / 121645100408832000.0);
  const T p03 = p01 + y2 * p23, p47 = p45 + y2 * p67;
  return x * ((p03 + y4 * p47) + y8 * p89);
}
inline double sin_pi_unit(double u) noexcept { return sin_pi_unit_any(u); }

// sin x and cos x for |x| <= 4 pi (the step passes alpha wrapped to [-pi, pi)), branch-free so the
// batch kernel evaluates the same operations lane by lane. x = k pi/2 + r, |r| <= pi/4, with pi/2 in
// three parts of 33 bits (fdlibm's pio2_1, pio2_2, pio2_2t: k pio2_i is exact for small k, and x - k
// pio2_1 is exact by Sterbenz), then fdlibm's (musl's) kernels __sin / __cos on |r| <= pi/4, each
// < 1 ulp; the quadrant k mod 4 swaps and negates them. Without FMA (the default SSE2 build).
struct SinCosCoefficients {
  static constexpr double kTwoOverPi = 6.36619772367581382433e-01, kRound = 6755399441055744.0;
  static constexpr double kPio2_1 = 1.57079632673412561417e+00, kPio2_2 = 6.07710050630396597660e-11,
                          kPio2_2t = 2.02226624879595063154e-21;
  static constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                          S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                          S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  static constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                          C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                          C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
};

template <class T, class I>
ROTORSIM_AERO_ALWAYS_INLINE void sin_cos_any(T x, T& sin_x, T& cos_x) noexcept {
  using K = SinCosCoefficients;
  const T shifted = x * K::kTwoOverPi + K::kRound;  // nearest integer k in the mantissa
  const T kd = shifted - K::kRound;
  const I k = std::bit_cast<I>(shifted) - std::bit_cast<std::int64_t>(K::kRound);
  const T r = ((x - kd * K::kPio2_1) - kd * K::kPio2_2) - kd * K::kPio2_2t;
  const T z = r * r, w = z * z;
  // __sin(r, 0)
  const T rs = K::S2 + z * (K::S3 + z * K::S4) + z * w * (K::S5 + z * K::S6);
  const T s = r + z * r * (K::S1 + z * rs);
  // __cos(r, 0): 1 - z/2 with its rounding error carried into the correction
  const T rc = z * (K::C1 + z * (K::C2 + z * K::C3)) + w * w * (K::C4 + z * (K::C5 + z * K::C6));
  const T hz = 0.5 * z, wc = 1.0 - hz;
  const T c = wc + (((1.0 - wc) - hz) + z * rc);
  // quadrant: 1 -> (c, -s), 2 -> (-s, -c), 3 -> (-c, s)
  const auto odd = (k & 1) != 0, neg = (k & 2) != 0;
  const T s1 = odd ? c : s, c1 = odd ? -s : c;
  sin_x = neg ? -s1 : s1;
  cos_x = neg ? -c1 : c1;
}
inline void sin_cos(double x, double& sin_x, double& cos_x) noexcept {
  sin_cos_any<double, std::int64_t>(x, sin_x, cos_x);
}
#pragma GCC diagnostic pop

}  // namespace rotorsim::aero::detail
