// Unit conversions at the engine's boundary. Inside the engine everything is SI and radians.
#pragma once

#include <numbers>

namespace rotorsim::math {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline constexpr double kMetresPerFoot = 0.3048;           // exact (international foot)
inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;  // exact (international knot)
inline constexpr double kMetresPerInch = 0.0254;           // exact

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }
constexpr double kt_to_m_s(double kt) { return kt * kMetresPerSecondPerKnot; }
constexpr double m_s_to_kt(double m_s) { return m_s / kMetresPerSecondPerKnot; }
constexpr double ft_to_m(double ft) { return ft * kMetresPerFoot; }
constexpr double m_to_ft(double m) { return m / kMetresPerFoot; }
constexpr double in_to_m(double in) { return in * kMetresPerInch; }
constexpr double rpm_to_rad_s(double rpm) { return rpm * kTwoPi / 60.0; }

// Pilot controls: % of travel (0..100) to a value linear between the two ends of travel, and back.
constexpr double percent_to_value(double percent, double at_0, double at_100) {
  return at_0 + (at_100 - at_0) * (percent / 100.0);
}
constexpr double value_to_percent(double value, double at_0, double at_100) {
  return 100.0 * (value - at_0) / (at_100 - at_0);
}

}  // namespace rotorsim::math
