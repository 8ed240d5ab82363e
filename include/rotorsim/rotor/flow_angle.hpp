// The angle of attack of a section from its normal-to-span flow: atan2 written branch-free (selects
// only, one division) so that the load stage's loop over all elements vectorises; std::atan2 is a call
// per element with data-dependent branches (~25 ns, the largest cost of section_flow). Accuracy: fdlibm's
// atan kernel (s_atan.c, Sun Microsystems 1993: the reduction points 7/16, 11/16 and the degree-22
// odd polynomial aT[0..10] with atan(1/2), atan(1) in hi + lo parts), < 1 ulp on [0, pi/4]; the
// quadrant steps pi/2 - a and pi - a in hi + lo parts add at most an ulp of the result. Tested against
// std::atan2 over every octant and the axes (tests/rotor/test_flow_angle.cpp).
#pragma once

#include <cmath>

namespace rotorsim::rotor {

// atan2(y, x) for finite y, x with x != -0.0 (the caller adds +0.0); atan2(+-0, +0) = +-0.
inline double flow_atan2(double y, double x) noexcept {
  constexpr double kAtanHi0 = 4.63647609000806093515e-01;  // atan(1/2) hi
  constexpr double kAtanLo0 = 2.26987774529616870924e-17;  // atan(1/2) lo
  constexpr double kAtanHi1 = 7.85398163397448278999e-01;  // atan(1) = pi/4 hi
  constexpr double kAtanLo1 = 3.06161699786838301793e-17;  // atan(1) lo
  constexpr double kPio2Hi = 1.57079632679489655800e+00, kPio2Lo = 6.12323399573676603587e-17;
  constexpr double kPiHi = 3.14159265358979311600e+00, kPiLo = 1.22464679914735317720e-16;
  constexpr double aT0 = 3.33333333333329318027e-01, aT1 = -1.99999999998764832476e-01,
                   aT2 = 1.42857142725034663711e-01, aT3 = -1.11111104054623557880e-01,
                   aT4 = 9.09088713343650656196e-02, aT5 = -7.69187620504482999495e-02,
                   aT6 = 6.66107313738753120669e-02, aT7 = -5.83357013379057348645e-02,
                   aT8 = 4.97687799461593236017e-02, aT9 = -3.65315727442169155270e-02,
                   aT10 = 1.62858201153657823623e-02;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double mx = steep ? ay : ax, mn = steep ? ax : ay;  // t = mn / mx in [0, 1]
  // fdlibm's reduction of t without forming t: t < 7/16 as is; [7/16, 11/16): (2t - 1)/(2 + t) about
  // atan(1/2); [11/16, 1]: (t - 1)/(t + 1) about atan(1). Numerator and denominator scaled by mx.
  // mx = 0 (no flow) takes the small branch with den 1: r = 0, atan2(+-0, +0) = +-0.
  const bool small = 16.0 * mn < 7.0 * mx || !(mx > 0.0), mid = !small && 16.0 * mn < 11.0 * mx;
  const double num = small ? mn : mid ? 2.0 * mn - mx : mn - mx;
  const double den = small ? (mx > 0.0 ? mx : 1.0) : mid ? 2.0 * mx + mn : mn + mx;
  const double hi = small ? 0.0 : mid ? kAtanHi0 : kAtanHi1;
  const double lo = small ? 0.0 : mid ? kAtanLo0 : kAtanLo1;
  const double r = num / den;
  const double z = r * r, w = z * z;
  const double s1 = z * (aT0 + w * (aT2 + w * (aT4 + w * (aT6 + w * (aT8 + w * aT10)))));
  const double s2 = w * (aT1 + w * (aT3 + w * (aT5 + w * (aT7 + w * aT9))));
  const double a = hi - ((r * (s1 + s2) - lo) - r);  // atan(mn / mx) in [0, pi/4]; = r - r(s1 + s2) when small
  const double b = steep ? kPio2Hi - (a - kPio2Lo) : a;  // angle from the +x axis, first quadrant
  const double c = x < 0.0 ? kPiHi - (b - kPiLo) : b;
  return std::copysign(c, y);
}

}  // namespace rotorsim::rotor
