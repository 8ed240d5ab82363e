// The configured, trimmed aircraft for `rotorsim run` (configured_aircraft.hpp).
#include "rotorsim/flight/configured_aircraft.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

namespace rotorsim::flight {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class... Args>
void say(std::FILE* f, fmt::format_string<Args...> format, Args&&... args) {
  if (!f) return;
  fmt::print(f, format, std::forward<Args>(args)...);
  std::fflush(f);
}

}  // namespace

void check_speed_kt(double v) {
  if (!(std::isfinite(v) && v >= 0.0 && v <= kMaxRunSpeedKt))
    throw InputError(fmt::format("--speed-kt: expected a trim airspeed from 0 (hover) to {:g} kt, got {:g}",
                                 kMaxRunSpeedKt, v));
}

ConfiguredAircraft make_configured_aircraft(const config::AircraftConfig& config, const AircraftRunSettings& settings,
                                            std::FILE* messages) {
  check_speed_kt(settings.speed_kt);
  ConfiguredAircraft c;
  const auto t_build = std::chrono::steady_clock::now();
  config::AircraftBuild build = config::build_aircraft_options(config, settings.switches);
  // The rotor steps at the executive's frame (its modal transitions are built for this dt).
  build.options.main_rotor.dt_s = config.executive.frame_period_s;
  const rotor::RotorOptions& ro = build.options.main_rotor;
  c.fuselage_method = build.fuselage_method;
  c.fuselage_panels = build.fuselage_panels;
  c.inflow_states = build.inflow_states;
  c.n_elements = ro.n_elements;
  c.modes_per_dof = ro.modes_per_dof;
  c.wake_distortion = ro.peters_he.distortion.enabled;
  say(messages, "rotorsim run: building {} ({} Peters-He states, wake distortion {}, fuselage {}{}, {} blades x {} "
                "elements, modes {},{},{} (flap, lag, torsion), frame {:g} ms)\n",
      config.name, c.inflow_states, c.wake_distortion ? "on" : "off", c.fuselage_method,
      c.fuselage_panels ? fmt::format(" ({} panels)", c.fuselage_panels) : std::string(), ro.n_blades, ro.n_elements,
      ro.modes_per_dof[0], ro.modes_per_dof[1], ro.modes_per_dof[2], ro.dt_s * 1e3);
  auto model = std::make_unique<const aircraft::AircraftModel>(build.options);
  aircraft::AircraftState state = aircraft::make_aircraft_state(*model, {});
  aircraft::AircraftWorkspace ws(*model);
  c.build_s = seconds_since(t_build);

  const double speed_m_s = math::kt_to_m_s(settings.speed_kt);
  const double tip_speed_m_s = ro.omega_rad_s * ro.radius_m;
  say(messages, "rotorsim run: set up in {:.2f} s; trimming at {:g} kt (mu {:.3f}), level flight, still air, "
                "density {:.4f} kg/m^3 ...\n",
      c.build_s, settings.speed_kt, speed_m_s / tip_speed_m_s, ro.density_kg_m3);
  const auto t_trim = std::chrono::steady_clock::now();
  analysis::FlightCondition condition;
  condition.airspeed_m_s = speed_m_s;
  c.trim = analysis::trim_aircraft(*model, condition, {}, {}, state, ws);
  c.trim_s = seconds_since(t_trim);
  const analysis::AircraftTrimResult& t = c.trim;
  const double max_residual = t.residual.cwiseAbs().maxCoeff();
  say(messages,
      "rotorsim run: trimmed in {:.2f} s ({} iterations, {} marches, {} frames): collective {:.2f} % (theta0 {:.3f} deg), "
      "longitudinal {:.2f} % (theta1s {:.3f} deg), lateral {:.2f} % (theta1c {:.3f} deg), pedal {:.2f} % (tail {:.3f} deg), "
      "pitch {:.3f} deg, roll {:.3f} deg, main-rotor power {:.1f} kW, thrust {:.0f} N, max residual {:.1e}\n",
      c.trim_s, t.iterations, t.residual_evaluations, t.frames, t.point.controls.collective_pct,
      math::rad_to_deg(t.theta0_rad), t.point.controls.longitudinal_pct, math::rad_to_deg(t.theta1s_rad),
      t.point.controls.lateral_pct, math::rad_to_deg(t.theta1c_rad), t.point.controls.pedal_pct,
      math::rad_to_deg(t.tail_collective_rad), math::rad_to_deg(t.point.pitch_rad), math::rad_to_deg(t.point.roll_rad),
      t.march.rotor.averages.power_W * 1e-3, t.march.rotor.averages.thrust_N, max_residual);

  // The flight starts at the trim: time 0 (the trim's marches advanced the state's clock), at the origin.
  state.time_s = 0.0;
  std::vector<double> stations;
  for (double r : kLoadStationsROverR) stations.push_back(r * ro.radius_m);
  c.model = std::make_unique<AircraftFrameModel>(std::move(model), state, t.point.controls, std::move(stations),
                                                 config.name);
  const config::AircraftSwitches& s = settings.switches;
  c.fingerprint_key = fmt::format(
      "aircraft run: trim speed_kt {:.17g}; fuselage {} mesh '{}'; states {}; wake distortion {}; elements {}; "
      "modes {},{},{}; frame {:.17g} s",
      settings.speed_kt, c.fuselage_method, s.mesh_path, c.inflow_states, c.wake_distortion ? 1 : 0, c.n_elements,
      c.modes_per_dof[0], c.modes_per_dof[1], c.modes_per_dof[2], ro.dt_s);
  return c;
}

exec::ModelFactory aircraft_model_factory(const AircraftRunSettings& settings) {
  check_speed_kt(settings.speed_kt);
  return [settings](const config::AircraftConfig& config, std::FILE* messages) {
    ConfiguredAircraft c = make_configured_aircraft(config, settings, messages);
    return exec::ModelBuild{std::move(c.model), std::move(c.fingerprint_key)};
  };
}

}  // namespace rotorsim::flight
