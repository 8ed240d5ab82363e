// The aircraft's set-up and frame step (aircraft_model.hpp: the stages in order).
#include "rotorsim/aircraft/aircraft_model.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace rotorsim::aircraft {
namespace {

BodyForces from_rotor(const rotor::BodyLoads& l) { return {l.force_N, l.moment_about_cg_N_m}; }

BodyForces sum(std::initializer_list<const BodyForces*> parts) {
  BodyForces t;
  for (const BodyForces* p : parts) {
    t.force_N += p->force_N;
    t.moment_N_m += p->moment_N_m;
  }
  return t;
}

panel::RotorDiscGrid main_disc_of(const rotor::RotorOptions& r) {
  panel::RotorDiscGrid g;
  g.radial_stations_m = {r.radius_m};
  g.rotor_radius_m = r.radius_m;
  g.hub_position_m = r.hub.hub_position_body_m;
  g.shaft_tilt_forward_rad = r.hub.shaft_tilt_forward_rad;
  g.counterclockwise_from_above = r.hub.rotation == rotor::Rotation::CounterClockwiseFromAbove;
  return g;
}

}  // namespace

AircraftModel::AircraftModel(const AircraftOptions& o)
    : options_(o),
      rotor(std::make_unique<const rotor::RotorModel>(o.main_rotor)),
      tail_rotor(make_tail_rotor_model(o.tail_rotor)),
      horizontal_stabiliser(make_lifting_surface(o.horizontal_stabiliser)),
      vertical_fin(make_lifting_surface(o.vertical_fin)),
      fuselage(fuselage::make_fuselage_loads_model(o.fuselage)),
      body(make_rigid_body_model(o.mass, o.gravity_m_s2)),
      rotor_rigid(rotor_rigid_inertia(*rotor)),
      main_disc(main_disc_of(o.main_rotor)),
      fuselage_wake(make_fuselage_wake(o.fuselage_wake, main_disc)) {
  const auto range_ok = [](const rotor::ControlRange& c, const char* name) {
    if (!(std::isfinite(c.at_0_pct_rad) && std::isfinite(c.at_100_pct_rad) && c.at_0_pct_rad != c.at_100_pct_rad))
      throw InputError(std::string("aircraft: control range ") + name + " must be finite with different ends");
  };
  range_ok(o.main_rigging.collective, "collective");
  range_ok(o.main_rigging.longitudinal_cyclic, "longitudinal cyclic");
  range_ok(o.main_rigging.lateral_cyclic, "lateral cyclic");
  range_ok(o.pedal, "pedal");
}

AircraftState make_aircraft_state(const AircraftModel& m, const RigidBodyState& body) {
  AircraftState s{body, rotor::make_rotor_state(*m.rotor), TailRotorState{}, RigidBodyRates{}, 0.0};
  s.last_rates = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  return s;
}

AircraftOutputs aircraft_loads_frame(const AircraftModel& m, const PilotControls& controls,
                                     const Eigen::Vector3d& wind_earth_m_s, double dt_s, AircraftState& st,
                                     AircraftWorkspace& ws) {
  if (!(std::abs(dt_s - m.dt_s()) <= 1e-12 * m.dt_s()))
    throw InputError("aircraft_step: dt_s must equal the model's dt_s (the rotor's transitions are built for it)");
  if (!wind_earth_m_s.allFinite()) throw InputError("aircraft_step: wind must be finite");
  AircraftOutputs out;
  const RigidBodyState& b = st.body;
  const Eigen::Vector3d wind_body = body_from_earth(b.euler_rad) * wind_earth_m_s;

  // 1. Controls.
  const rotor::MainRotorAngles angles =
      rotor::main_rotor_angles(m.options_.main_rigging, {controls.collective_pct, controls.longitudinal_pct, controls.lateral_pct});
  if (!(std::isfinite(controls.pedal_pct) && controls.pedal_pct >= 0.0 && controls.pedal_pct <= 100.0))
    throw InputError("aircraft control pedal must be finite and in [0, 100] % of travel (got " +
                     std::to_string(controls.pedal_pct) + ")");
  out.theta0_rad = angles.theta0_rad;
  out.theta1s_rad = angles.theta1s_rad;
  out.theta1c_rad = angles.theta1c_rad;
  out.tail_collective_rad = m.options_.pedal.angle_rad(controls.pedal_pct);

  // 2. Main rotor.
  rotor::RotorInputs ri;
  ri.body = {b.uvw_m_s, st.last_rates.uvw_dot_m_s2, b.pqr_rad_s, st.last_rates.pqr_dot_rad_s2};
  ri.theta0_rad = angles.theta0_rad;
  ri.theta1c_rad = angles.theta1c_rad;
  ri.theta1s_rad = angles.theta1s_rad;
  ri.wind_body_m_s = wind_body;
  const double lambda_m_before = m.rotor->peters_he ? st.rotor.peters_he.lambda_m : m.rotor->options().prescribed_inflow_ratio;
  const double skew_before = m.rotor->peters_he ? 2.0 * std::atan(st.rotor.peters_he.distortion.skew_x) : 0.0;
  out.rotor = rotor::rotor_step(*m.rotor, ri, dt_s, st.rotor, ws.rotor);
  out.main_rotor = from_rotor(out.rotor.body);
  if (m.options_.subtract_blade_rigid_share) {  // the rigid blades' share, already in the rigid body's mass and inertia (rotor_rigid_inertia.hpp)
    const BodyForces rigid = rigid_rotor_dalembert_load(m.rotor_rigid, ri.body.uvw_body_m_s, ri.body.uvw_dot_body_m_s2,
                                                        ri.body.pqr_body_rad_s, ri.body.pqr_dot_body_rad_s2);
    out.main_rotor.force_N -= rigid.force_N;
    out.main_rotor.moment_N_m -= rigid.moment_N_m;
  }

  // 3. Tail rotor, empennage, fuselage (at t_n).
  const rotor::RotorOptions& ro = m.rotor->options();
  const double density = ro.density_kg_m3;
  TailRotorInputs ti;
  ti.collective_rad = out.tail_collective_rad;
  ti.main_rotor_omega_rad_s = ro.omega_rad_s;
  ti.density_kg_m3 = density;
  ti.air_velocity_at_hub_body_m_s = wind_body - (b.uvw_m_s + b.pqr_rad_s.cross(m.tail_rotor.options.hub_position_body_m));
  out.tail = tail_rotor_step(m.tail_rotor, ti, dt_s, st.tail_rotor);
  out.tail_rotor = out.tail.on_body;
  const RotorWakeAtTail wake{&m.main_disc, lambda_m_before * ro.omega_rad_s * ro.radius_m, skew_before};
  out.horizontal_stabiliser = lifting_surface_loads(m.horizontal_stabiliser, b, wind_body, wake, density).on_body;
  out.vertical_fin = lifting_surface_loads(m.vertical_fin, b, wind_body, wake, density).on_body;
  out.fuselage_wake = fuselage_wake_air(m.fuselage_wake, wake);
  const fuselage::FuselageLoads fl =
      fuselage::fuselage_loads(m.fuselage, b.uvw_m_s - (wind_body + out.fuselage_wake.velocity_body_m_s), density);
  out.fuselage = {fl.force_N, fl.moment_N_m};

  out.total = sum({&out.main_rotor, &out.tail_rotor, &out.horizontal_stabiliser, &out.vertical_fin, &out.fuselage});
  if (!(out.total.force_N.allFinite() && out.total.moment_N_m.allFinite()))
    throw DivergenceError("aircraft: non-finite loads at t = " + std::to_string(st.time_s) + " s");
  out.rates = rigid_body_rates(m.body, b, out.total);
  st.time_s += dt_s;
  return out;
}

AircraftOutputs aircraft_step(const AircraftModel& m, const PilotControls& controls, const Eigen::Vector3d& wind_earth_m_s,
                              double dt_s, AircraftState& st, AircraftWorkspace& ws) {
  // 2. The rotor's body accelerations at t_n, extrapolated (see the option); last_rates is reset below.
  const Eigen::Vector3d uvw_dot = st.last_rates.uvw_dot_m_s2, pqr_dot = st.last_rates.pqr_dot_rad_s2;
  if (m.options_.extrapolate_body_acceleration && st.has_rates_before) {
    st.last_rates.uvw_dot_m_s2 = 2.0 * uvw_dot - st.uvw_dot_before_m_s2;
    st.last_rates.pqr_dot_rad_s2 = 2.0 * pqr_dot - st.pqr_dot_before_rad_s2;
  }
  const AircraftOutputs out = aircraft_loads_frame(m, controls, wind_earth_m_s, dt_s, st, ws);  // body still at t_n
  st.uvw_dot_before_m_s2 = uvw_dot;
  st.pqr_dot_before_rad_s2 = pqr_dot;
  st.has_rates_before = true;
  // 4. Rigid body: the loads of t_n held over the RK4 step.
  rigid_body_rk4_step(m.body, out.total, dt_s, st.body);
  st.last_rates = out.rates;
  return out;
}

}  // namespace rotorsim::aircraft
