// The rotor step's couplings (rotor/rotor_model.hpp): the fuselage-induced velocity from the panel module's
// rotor-plane operator at every element (issue 14: "with --fuselage the flow at each element differs from the
// isolated rotor by exactly the panel operator's output at that element's position"; the ROBIN pattern of
// upwash ahead of the pylon and downwash behind it), the operator-grid check at set-up, and the multi-blade
// flap rates that drive the wake distortion (eqs 17-18).
#include "bo105_rotor.hpp"
#include "alloc_counter.hpp"

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/panel/robin.hpp"
#include "rotorsim/panel/shapes.hpp"
#include "rotorsim/panel/source_body.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace rotorsim::rotor {
namespace {

using math::kPi;

// A Bo105-sized stiff rotor, flat plate, quasi-steady L-B, prescribed inflow.
RotorOptions stiff_rotor(double radius_m, double omega_rad_s, double chord_m) {
  RotorOptions o;
  o.n_blades = 4;
  o.radius_m = radius_m;
  o.root_offset_m = 0.05 * radius_m;
  o.root_cutout_m = 0.2 * radius_m;
  o.chord_m = chord_m;
  o.linear_twist_rad = math::deg_to_rad(-8.0);
  o.omega_rad_s = omega_rad_s;
  o.mass_per_length_kg_m = 6.0;
  o.modes_per_dof = {0, 0, 0};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = {aero::LbMode::QuasiSteady, true};
  o.inflow = InflowChoice::PrescribedUniform;
  o.prescribed_inflow_ratio = 0.03;
  return o;
}

panel::RotorDiscGrid grid_of(const RotorOptions& o, const std::vector<double>& stations_m) {
  panel::RotorDiscGrid g;
  g.radial_stations_m = stations_m;
  g.n_azimuth = 72;
  g.rotor_radius_m = o.radius_m;
  g.hub_position_m = o.hub.hub_position_body_m;
  g.shaft_tilt_forward_rad = o.hub.shaft_tilt_forward_rad;
  g.counterclockwise_from_above = o.hub.rotation == Rotation::CounterClockwiseFromAbove;
  g.n_skew = 10;
  return g;
}

// A 4:1 spheroid fuselage 1.5 m below the hub of a 4.9 m rotor, hub 3 deg forward.
std::shared_ptr<const panel::RotorPlaneOperator> spheroid_operator(const RotorOptions& o,
                                                                    const std::vector<double>& stations_m) {
  panel::SurfaceMesh mesh = panel::make_ellipsoid(16, 12, 5.0, 1.2, 1.2);
  panel::MeshReport report;
  const panel::SourceBody body(panel::build_panels(mesh, &report), panel::SourceMethod::Direct);
  return std::make_shared<const panel::RotorPlaneOperator>(body, grid_of(o, stations_m));
}

RotorOptions bo105_like() {
  RotorOptions o = stiff_rotor(4.9, 44.4, 0.27);
  o.hub.hub_position_body_m = {0.0, 0.0, -1.5};
  o.hub.shaft_tilt_forward_rad = math::deg_to_rad(3.0);
  return o;
}

// Identity: from one state, a step with the fuselage and a step without differ, at every element, by a
// rotation of exactly the operator's velocity at that element (radius r_j, blade azimuth psi_i), whose onset
// is the frame's (wind - body velocity, body rates, the wake's mean downwash and skew; for the prescribed
// inflow chi = atan2(mu, lambda_f + lambda)). The difference's norm is the operator velocity's norm (a rotation
// keeps lengths); the stored velocity equals the operator's lookup made here. Both grid paths: stations at
// the element centres (node lookup in radius) and a coarser grid (radial interpolation). Same arithmetic
// reordered: tolerance 1e-12 relative. Both rotation directions.
TEST(RotorFuselageCoupling, ElementFlowDiffersByExactlyThePanelOperatorOutput) {
  for (const Rotation rotation : {Rotation::CounterClockwiseFromAbove, Rotation::ClockwiseFromAbove}) {
    for (const bool on_element_centres : {true, false}) {
      RotorOptions o = bo105_like();
      o.hub.rotation = rotation;
      const RotorModel isolated(o);
      std::vector<double> stations = isolated.r_m;
      if (!on_element_centres) stations = {1.2, 2.0, 2.8, 3.6, 4.4, 4.9};
      o.fuselage = spheroid_operator(o, stations);
      const RotorModel coupled(o);
      RotorState s_iso = make_rotor_state(isolated), s_cpl = make_rotor_state(coupled);
      RotorWorkspace w_iso(isolated), w_cpl(coupled);
      const RotorInputs in = rotorsim::test::moving_body_inputs(9.0, -2.0, {-25.0, 2.0, 1.5}, {3.0, -1.0, 0.5}, {0.1, -0.05, 0.08});
      for (int n = 0; n < 37; ++n) rotor_step(coupled, in, o.dt_s, s_cpl, w_cpl);  // a state with psi != 0
      s_iso = s_cpl;  // no fuselage state: the same rotor state serves both models
      rotor_step(isolated, in, o.dt_s, s_iso, w_iso);
      RotorState s_before = s_cpl;
      rotor_step(coupled, in, o.dt_s, s_cpl, w_cpl);

      panel::FuselageOnset onset;
      onset.v_air_body = in.wind_body_m_s - in.body.uvw_body_m_s;
      onset.omega_body = in.body.pqr_body_rad_s;
      const double WR = o.omega_rad_s * o.radius_m;
      onset.w_wake_m_s = o.prescribed_inflow_ratio * WR;
      // mu and lambda_f of the hub: the hub moves with the body (v + omega x r_hub); shaft axes from body axes.
      const Eigen::Vector3d v_hub_body = in.body.uvw_body_m_s + in.body.pqr_body_rad_s.cross(o.hub.hub_position_body_m);
      const Eigen::Vector3d air_body = in.wind_body_m_s - v_hub_body;
      const double g = o.hub.shaft_tilt_forward_rad;
      const Eigen::Vector3d up_shaft(std::sin(g), 0.0, -std::cos(g));  // body axes, z down
      const double normal = air_body.dot(up_shaft), in_plane = (air_body - normal * up_shaft).norm();
      onset.wake_skew_rad = std::atan2(in_plane / WR, -normal / WR + o.prescribed_inflow_ratio);
      coupled.options().fuselage->prepare(onset);

      double worst_lookup = 0.0, worst_norm = 0.0, worst_signed = 0.0, scale = 0.0;
      for (int i = 0; i < o.n_blades; ++i) {
        const double psi = std::fmod(s_before.psi_rad + 2.0 * kPi * i / o.n_blades, 2.0 * kPi);
        for (int j = 0; j < o.n_elements; ++j) {
          const std::size_t p = static_cast<std::size_t>(i * o.n_elements + j);
          const Eigen::Vector3d expected =
              coupled.options().fuselage->induced_velocity_at(onset, isolated.r_m[static_cast<std::size_t>(j)], psi);
          const Eigen::Vector3d stored(w_cpl.fuselage_induced_body_m_s.x[p], w_cpl.fuselage_induced_body_m_s.y[p],
                                       w_cpl.fuselage_induced_body_m_s.z[p]);
          const Eigen::Vector3d du(w_cpl.u_air_b.x[p] - w_iso.u_air_b.x[p], w_cpl.u_air_b.y[p] - w_iso.u_air_b.y[p],
                                   w_cpl.u_air_b.z[p] - w_iso.u_air_b.z[p]);
          worst_lookup = std::max(worst_lookup, (stored - expected).norm());
          worst_norm = std::max(worst_norm, std::abs(du.norm() - expected.norm()));
          // Signed: du is the operator's velocity turned from body axes into the section frame b (the step's own
          // frames of this element: R_b_from_C of its kinematics, R_C_from_O of the blade, the hub's R_O_from_body).
          const Eigen::Vector3d turned = w_cpl.R_b_from_A[p] * (w_cpl.frames[static_cast<std::size_t>(i)].R_C_from_O *
                                                                (coupled.hub.R_O_from_body * expected));
          worst_signed = std::max(worst_signed, (du - turned).norm());
          scale = std::max(scale, expected.norm());
        }
      }
      std::printf("fuselage identity (%s, %s grid): largest |stored - operator lookup| %.2e m/s, largest "
                  "| |du_element| - |v_operator| | %.2e m/s, |du - R_b_from_body v_operator| %.2e m/s, largest |v_operator| %.3f "
                  "m/s (tol 1e-12 relative)\n",
                  rotation == Rotation::ClockwiseFromAbove ? "clockwise" : "anticlockwise",
                  on_element_centres ? "element-centre" : "coarse", worst_lookup, worst_norm, worst_signed, scale);
      EXPECT_GT(scale, 0.05);  // the body is close enough to matter
      EXPECT_LT(worst_lookup, 1e-12 * scale);
      EXPECT_LT(worst_norm, 1e-12 * scale);
      EXPECT_LT(worst_signed, 1e-12 * scale);
      // Without the fuselage the stored velocity stays zero.
      EXPECT_EQ(w_iso.fuselage_induced_body_m_s.z[5], 0.0);
    }
  }
}

// The NASA Langley model rotor over ROBIN (R = 0.8606 m, 2113 rpm, chord 0.066 m; the hub at the ROBIN hub
// estimate of panel/robin.hpp), mu = 0.1, shaft vertical: averaged over two revolutions, the fuselage-induced
// flow normal to the disc over the inner disc is an upwash ahead of the pylon (psi = 180 deg: the flow rising
// over the pylon's front) and a downwash behind it (psi = 0: the flow following the body down behind the
// pylon), the pattern the paper reports over ROBIN (its Figs 3-6) and the Freeman-Mineck measurements show.
// Asserted: the signs, each at least 0.2 % of the free stream (round-off is 1e-14 of it: the floor only says the
// perturbation is real). Measured: about -5 % of V ahead and +0.8 % behind at r/R 0.25-0.6 (potential flow
// over ROBIN: the flow rises steeply over the nose and the pylon's front and falls gently behind the pylon).
TEST(RotorFuselageCoupling, ModelRotorOverRobinSeesUpwashAheadOfThePylonAndDownwashBehind) {
  const double R = 0.8606, omega = 2113.0 * 2.0 * kPi / 60.0;
  RotorOptions o = stiff_rotor(R, omega, 0.066);
  o.dt_s = 0.0005;  // 6.3 deg of azimuth at 2113 rpm
  o.mass_per_length_kg_m = 0.5;
  const RotorModel isolated(o);
  panel::SurfaceMesh robin = panel::robin_mesh_in_body_axes(panel::make_robin_mesh(600, R), R, Eigen::Vector3d::Zero());
  panel::MeshReport report;
  const panel::SourceBody body(panel::build_panels(robin, &report), panel::SourceMethod::Direct);
  o.fuselage = std::make_shared<const panel::RotorPlaneOperator>(body, grid_of(o, isolated.r_m));
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  const double V = 0.1 * omega * R;
  in.wind_body_m_s = {-V, 0.0, 0.0};
  // Mean normal flow (down through the disc, m/s: body +z with the shaft vertical) per element over the blades
  // passing within 20 deg of psi = 0 and psi = 180 deg.
  double front = 0.0, back = 0.0;
  int n_front = 0, n_back = 0;
  const int frames = static_cast<int>(std::lround(2.0 * 2.0 * kPi / omega / o.dt_s));
  for (int n = 0; n < frames; ++n) {
    const double psi0 = st.psi_rad;
    rotor_step(m, in, o.dt_s, st, ws);
    for (int i = 0; i < o.n_blades; ++i) {
      const double psi = std::remainder(psi0 + 2.0 * kPi * i / o.n_blades, 2.0 * kPi);
      for (int j = 0; j < o.n_elements; ++j) {
        const double x = m.r_m[static_cast<std::size_t>(j)] / R;
        const double w_down = ws.fuselage_induced_body_m_s.z[static_cast<std::size_t>(i * o.n_elements + j)];
        if (x < 0.25 || x > 0.6) continue;
        if (std::abs(psi) < math::deg_to_rad(20.0)) { back += w_down; ++n_back; }
        if (std::abs(std::abs(psi) - kPi) < math::deg_to_rad(20.0)) { front += w_down; ++n_front; }
      }
    }
  }
  front /= n_front;
  back /= n_back;
  std::printf("model rotor over ROBIN, mu 0.1, r/R 0.25-0.6: mean fuselage-induced flow down through the disc "
              "ahead of the pylon (psi 180 +- 20 deg) %.3f m/s (expected < -0.2 %% of V = %.3f), behind it (psi 0 +- 20 "
              "deg) %.3f m/s (expected > +0.2 %% of V)\n", front, -0.002 * V, back);
  EXPECT_LT(front, -0.002 * V);
  EXPECT_GT(back, 0.002 * V);
}

TEST(RotorFuselageCoupling, AnOperatorBuiltForAnotherRotorIsRefused) {
  RotorOptions o = bo105_like();
  RotorOptions other = o;
  other.hub.hub_position_body_m.z() = -1.0;
  o.fuselage = spheroid_operator(other, {1.5, 3.0, 4.5});
  try {
    const RotorModel m(o);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    std::printf("operator of another hub: \"%s\"\n", e.what());
    EXPECT_NE(std::string(e.what()).find("hub position"), std::string::npos);
  }
  other = o;
  other.hub.rotation = Rotation::ClockwiseFromAbove;
  o.fuselage = spheroid_operator(other, {1.5, 3.0, 4.5});
  EXPECT_THROW(RotorModel{o}, InputError);
}

// The multi-blade flap rates given to the wake distortion: d/dt beta1c and d/dt beta1s of the step's outputs
// against the central difference of its multi-blade coordinates over neighbouring frames (a second method), on
// the elastic Bo105-like blade (flap modes only) during the transient after a cyclic step; the difference's
// error is O(h^2 beta''') — tolerance 2 % of the largest rate. And the wake distortion sees them: with no body
// rate, the wake-curvature state kappa_c follows -beta1c' (eq 17: kappa_c ~ (q - beta1c') / (lambda_f + lambda_m)),
// so over the transient it has the opposite sign of the change of beta1c.
TEST(RotorFlapRates, MultibladeFlapRatesMatchTheDifferenceOfTheCoordinatesAndDriveTheWakeCurvature) {
  RotorOptions o = stiff_rotor(4.91, 44.4, 0.27);
  test::use_bo105_blade(o);
  o.modes_per_dof = {4, 0, 0};
  o.inflow = InflowChoice::PetersHe;
  o.peters_he.max_harmonic = 2;
  o.peters_he.max_power = 4;
  o.peters_he.distortion.enabled = true;  // config/bo105.yaml's estimates: K_Re 1.5 in hover, lags 32/(15 pi V)
  o.peters_he.distortion.curvature_gain_constant = 1.5;
  o.peters_he.distortion.tau_x_coefficient = o.peters_he.distortion.tau_s_coefficient =
      o.peters_he.distortion.tau_r_coefficient = 32.0 / (15.0 * kPi);
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  for (int n = 0; n < 500; ++n) rotor_step(m, in, o.dt_s, st, ws);  // settle the coning and the wake
  in.theta1c_rad = math::deg_to_rad(2.0);
  std::vector<RotorOutputs> out;
  std::vector<double> kappa_c;
  const double beta1c_start = rotor_step(m, in, o.dt_s, st, ws).flap.cos1;
  for (int n = 0; n < 60; ++n) {
    out.push_back(rotor_step(m, in, o.dt_s, st, ws));
    kappa_c.push_back(st.peters_he.distortion.kappa_c);
  }
  double worst = 0.0, largest = 0.0, kappa_sum = 0.0;
  for (std::size_t n = 1; n + 1 < out.size(); ++n) {
    const double d1c = (out[n + 1].flap.cos1 - out[n - 1].flap.cos1) / (2.0 * o.dt_s);
    const double d1s = (out[n + 1].flap.sin1 - out[n - 1].flap.sin1) / (2.0 * o.dt_s);
    worst = std::max({worst, std::abs(out[n].flap_1c_rate_rad_s - d1c), std::abs(out[n].flap_1s_rate_rad_s - d1s)});
    largest = std::max({largest, std::abs(d1c), std::abs(d1s)});
    kappa_sum += kappa_c[n];
  }
  const double dbeta1c = out.back().flap.cos1 - beta1c_start;
  std::printf("multi-blade flap rates after a 2 deg theta1c step: largest |rate - central difference| %.3e rad/s of "
              "%.3e rad/s (tol 2 %%); beta1c changed by %.3f deg, mean kappa_c over the transient %.3e (expected the "
              "opposite sign)\n", worst, largest, math::rad_to_deg(dbeta1c), kappa_sum / (out.size() - 2));
  EXPECT_GT(largest, 1e-3);
  EXPECT_LT(worst, 2e-2 * largest);
  EXPECT_GT(std::abs(dbeta1c), math::deg_to_rad(0.1));
  EXPECT_LT(kappa_sum * dbeta1c, 0.0);
}

}  // namespace
}  // namespace rotorsim::rotor
