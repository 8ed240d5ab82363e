// Finite-difference stencils in time for the elastic blade motion (paper §6.0.2, eqs 75–76 as
// corrected in DESIGN.md) and plain backward differences. Samples are passed newest first.
#pragma once

namespace rotorsim::math {

// Paper eq 75 (corrected): dw/dt at t from w(t+dt), w(t), w(t-dt), w(t-2dt), w(t-3dt):
//   (3 w+1 + 2 w0 - 4 w-1 - 2 w-2 + w-3) / (8 dt).
// It is 1/4 BDF2(t+dt) + 1/2 BDF2(t) + 1/4 BDF2(t-dt): coefficients sum to 0, first moment 8,
// second moment 0, so second-order accurate at t.
constexpr double ddt_eq75(double w_p1, double w_0, double w_m1, double w_m2, double w_m3, double dt) {
  return (3.0 * w_p1 + 2.0 * w_0 - 4.0 * w_m1 - 2.0 * w_m2 + w_m3) / (8.0 * dt);
}

// Paper eq 76 (corrected): d2w/dt2 at t from first derivatives at the half steps
// wd(t+dt/2), wd(t-dt/2), wd(t-3dt/2), wd(t-5dt/2):  (3 wd+1/2 - wd-1/2 - 3 wd-3/2 + wd-5/2) / (4 dt).
// Moments 0, 4, 0: second-order accurate at t.
constexpr double d2dt2_eq76(double wd_p05, double wd_m05, double wd_m15, double wd_m25, double dt) {
  return (3.0 * wd_p05 - wd_m05 - 3.0 * wd_m15 + wd_m25) / (4.0 * dt);
}

// Half-step first derivative used to feed eq 76: (w(t+dt) - w(t)) / dt is wd(t+dt/2) to second order.
constexpr double ddt_midpoint(double w_p1, double w_0, double dt) { return (w_p1 - w_0) / dt; }

// Plain backward differences at the newest sample w0.
constexpr double ddt_backward1(double w_0, double w_m1, double dt) { return (w_0 - w_m1) / dt; }
constexpr double ddt_backward2(double w_0, double w_m1, double w_m2, double dt) {
  return (3.0 * w_0 - 4.0 * w_m1 + w_m2) / (2.0 * dt);
}
constexpr double d2dt2_backward1(double w_0, double w_m1, double w_m2, double dt) {
  return (w_0 - 2.0 * w_m1 + w_m2) / (dt * dt);
}
constexpr double d2dt2_backward2(double w_0, double w_m1, double w_m2, double w_m3, double dt) {
  return (2.0 * w_0 - 5.0 * w_m1 + 4.0 * w_m2 - w_m3) / (dt * dt);
}

}  // namespace rotorsim::math
