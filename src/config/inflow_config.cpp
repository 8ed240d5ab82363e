// Parser of the `inflow:` section (Peters–He truncation, wake distortion and curvature parameters).
#include "rotorsim/config/inflow_config.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/math/units.hpp"

#include <memory>
#include <string>

namespace rotorsim::config {

InflowConfig parse_inflow(const ConfigNode& n) {
  n.expect_keys({"states", "max_harmonic", "max_power", "wake_distortion", "curvature_gain", "time_constants",
                 "curvature_denominator_min", "skew_refresh_tolerance", "mass_flow_floor"});
  InflowConfig c;
  const bool preset = n.has("states"), explicit_mp = n.has("max_harmonic") || n.has("max_power");
  if (preset == explicit_mp)
    n.fail("either `states` (15, 33, 47, 62 or 96) or both `max_harmonic` and `max_power`",
           preset ? "both" : "neither");
  if (preset) {
    const int s = n.integer("states", 15, 96);
    switch (s) {  // the presets of rotorsim::inflow::kStatePresets
      case 15: c.max_harmonic = 4; c.max_power = 4; break;
      case 33: c.max_harmonic = 4; c.max_power = 8; break;
      case 47: c.max_harmonic = 6; c.max_power = 9; break;
      case 62: c.max_harmonic = 8; c.max_power = 10; break;
      case 96: c.max_harmonic = 8; c.max_power = 14; break;
      default: n.fail_at("states", "one of the presets 15, 33, 47, 62, 96", std::to_string(s));
    }
  } else {
    c.max_harmonic = n.integer("max_harmonic", 0, 12);
    c.max_power = n.integer("max_power", 0, 20);
    if (c.max_power < c.max_harmonic)
      n.fail_at("max_power", "max_power >= max_harmonic (" + std::to_string(c.max_harmonic) + ")",
                std::to_string(c.max_power));
  }
  c.wake_distortion = n.choice("wake_distortion", {"on", "off"}) == "on";
  const ConfigNode k = n.child("curvature_gain");
  k.expect_keys({"constant", "schedule_airspeed_kt", "schedule_k_re"});
  if (k.has("constant") == (k.has("schedule_airspeed_kt") || k.has("schedule_k_re")))
    k.fail("either `constant` or both `schedule_airspeed_kt` and `schedule_k_re`");
  if (k.has("constant")) {
    c.curvature_gain_constant = k.number("constant", Range::non_negative());
  } else {
    const std::vector<double> kt = k.numbers("schedule_airspeed_kt", Range::non_negative(), 2);
    c.curvature_gain_values = k.numbers("schedule_k_re", Range::non_negative(), 2);
    if (c.curvature_gain_values.size() != kt.size())
      k.fail_at("schedule_k_re", "as many values as schedule_airspeed_kt (" + std::to_string(kt.size()) + ")",
                std::to_string(c.curvature_gain_values.size()));
    for (std::size_t i = 0; i < kt.size(); ++i) {
      if (i > 0 && !(kt[i] > kt[i - 1]))
        k.fail_at("schedule_airspeed_kt", "strictly increasing airspeeds", "element " + std::to_string(i));
      c.curvature_gain_airspeed_m_s.push_back(math::kt_to_m_s(kt[i]));
    }
  }
  const ConfigNode t = n.child("time_constants");
  t.expect_keys({"skew_coefficient", "spacing_coefficient", "curvature_coefficient"});
  c.tau_x_coefficient = t.number("skew_coefficient", Range::positive());
  c.tau_s_coefficient = t.number("spacing_coefficient", Range::positive());
  c.tau_r_coefficient = t.number("curvature_coefficient", Range::positive());
  c.curvature_denominator_min = n.number("curvature_denominator_min", Range::open_closed(0.0, 1.0));
  c.skew_refresh_tolerance = n.number("skew_refresh_tolerance", Range::closed(0.0, 0.1));
  c.mass_flow_floor = n.number("mass_flow_floor", Range::open_closed(0.0, 1e-2));
  return c;
}

}  // namespace rotorsim::config
