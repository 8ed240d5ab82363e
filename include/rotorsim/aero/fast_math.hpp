// Inline exp(-x) for a batch of the step's lag factors and sin(pi u) on [0, 1] for the moment arm:
// branch-free so the compiler can vectorise them, accurate to a few 1e-15 (the lags need far less).
// Local to the aero module (the math layer has no batch exponential).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace rotorsim::aero::detail {

// 2^(-j/32), j = 0..31, for exp_neg (set once at load time).
inline const std::array<double, 32> kExp2NegTable = [] {
  std::array<double, 32> t{};
  for (int j = 0; j < 32; ++j) t[static_cast<std::size_t>(j)] = std::exp2(-j / 32.0);
  return t;
}();

// e^{-x[i]} for x[i] >= 0 (x > 700 gives 0, well below any lag's resolution). x = (32 m + j) ln2/32 + r
// with |r| <= ln2/64, e^{-x} = 2^-m 2^(-j/32) e^{-r}, e^{-r} by its degree-6 Taylor polynomial
// (truncation 4e-18): the dependency chain is a third of a plain Taylor series on |r| <= ln2/2.
template <int N>
inline void exp_neg(const double (&x)[N], double (&out)[N]) noexcept {
  constexpr double k32Log2e = 46.166241308446828, kLn2Hi32 = 0.693147180369123816490 / 32.0,
                   kLn2Lo32 = 1.90821492927058770002e-10 / 32.0;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding and subtracting rounds to an integer
  for (int i = 0; i < N; ++i) {
    const double xc = x[i] < 700.0 ? x[i] : 700.0;
    const double kd = (xc * k32Log2e + kRound) - kRound;
    const double r = (xc - kd * kLn2Hi32) - kd * kLn2Lo32;  // in [-ln2/64, ln2/64]
    double p = 1.0 / 720.0;
    p = 1.0 / 120.0 - p * r;
    p = 1.0 / 24.0 - p * r;
    p = 1.0 / 6.0 - p * r;
    p = 0.5 - p * r;
    p = 1.0 - p * r;
    p = 1.0 - p * r;  // e^{-r}
    const std::int64_t k = static_cast<std::int64_t>(kd);
    const double scale = std::bit_cast<double>(static_cast<std::int64_t>((1023 - (k >> 5)) << 52));
    out[i] = x[i] < 700.0 ? p * scale * kExp2NegTable[static_cast<std::size_t>(k & 31)] : 0.0;
  }
}

// sin(pi u) for u in [0, 1]: folded onto [0, 1/2], odd Taylor series of sin to degree 19 in pi u
// (truncation < 3e-16 at pi/2), evaluated by Estrin's scheme in y = (pi u)^2: four levels of
// multiply-adds instead of a chain of ten (the step evaluates it on its critical path).
inline double sin_pi_unit(double u) noexcept {
  const double v = u < 0.5 ? u : 1.0 - u;
  const double x = 3.141592653589793 * v, y = x * x, y2 = y * y, y4 = y2 * y2, y8 = y4 * y4;
  const double p01 = 1.0 - y * (1.0 / 6.0), p23 = 1.0 / 120.0 - y * (1.0 / 5040.0);
  const double p45 = 1.0 / 362880.0 - y * (1.0 / 39916800.0), p67 = 1.0 / 6227020800.0 - y * (1.0 / 1307674368000.0);
  const double p89 = 1.0 / 355687428096000.0 - y * (1.0 / 121645100408832000.0);
  const double p03 = p01 + y2 * p23, p47 = p45 + y2 * p67;
  return x * ((p03 + y4 * p47) + y8 * p89);
}

}  // namespace rotorsim::aero::detail
