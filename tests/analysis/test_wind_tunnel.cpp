// The wind-tunnel conventions (analysis/wind_tunnel.hpp, BRIEF_S3): the sign of the shaft angle, the advance
// ratio, and bad conditions. The expected numbers are written by hand from the convention, not from the code.
#include "input_error_of.hpp"

#include "rotorsim/analysis/wind_tunnel.hpp"
#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::analysis {
namespace {

// A rigid rotor (no modes), flat plate, quasi-steady, no induced inflow (prescribed 0): the blades see only
// the tunnel's air and their own rotation.
rotor::RotorOptions rigid_rotor() {
  rotor::RotorOptions o;
  o.radius_m = 4.9;
  o.root_cutout_m = 1.0;
  o.omega_rad_s = 44.4;
  o.mass_per_length_kg_m = 6.0;
  o.modes_per_dof = {0, 0, 0};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = {aero::LbMode::QuasiSteady, true};
  o.inflow = rotor::InflowChoice::PrescribedUniform;
  o.prescribed_inflow_ratio = 0.0;
  return o;
}

// alpha_s = -6 deg (shaft tilted forward), V = 40 m/s: the air moves aft (-x body) and DOWN (+z body), by hand
// 40 (-cos 6 deg, 0, -sin(-6 deg)) = (-39.781, 0, +4.181) m/s; mu = 39.781 / (44.4 x 4.9) = 0.18285;
// lambda_f = +4.181 / 217.56 = +0.019218 (down through the disc).
TEST(WindTunnel, NegativeShaftAngleSendsTheFreeStreamDownThroughTheDisc) {
  const rotor::RotorModel m(rigid_rotor());
  const WindTunnelCondition c{40.0, math::deg_to_rad(-6.0)};
  const rotor::RotorInputs in = wind_tunnel_inputs(c, {});
  std::printf("alpha_s -6 deg, V 40 m/s: wind in body axes (%.4f, %.4f, %.4f) m/s (hand: -39.7809, 0, +4.1811); mu %.5f "
              "(hand 0.18285), lambda_f %.6f (hand +0.019218); tol 1e-4 relative\n",
              in.wind_body_m_s.x(), in.wind_body_m_s.y(), in.wind_body_m_s.z(), advance_ratio(m, c),
              freestream_inflow_ratio(m, c));
  EXPECT_NEAR(in.wind_body_m_s.x(), -39.7809, 1e-4 * 40);
  EXPECT_EQ(in.wind_body_m_s.y(), 0.0);
  EXPECT_NEAR(in.wind_body_m_s.z(), 4.18114, 1e-4 * 40);
  EXPECT_NEAR(advance_ratio(m, c), 0.18285, 1e-4 * 0.18285);
  EXPECT_NEAR(freestream_inflow_ratio(m, c), 0.019218, 1e-4 * 0.019218);
  EXPECT_TRUE(in.body.uvw_body_m_s.isZero() && in.body.pqr_body_rad_s.isZero());  // the body at rest
  // condition_for_advance_ratio: V = mu Omega R / cos(alpha_s) = 0.3 x 217.56 / cos(7.7 deg) = 65.863 m/s.
  const WindTunnelCondition c3 = condition_for_advance_ratio(m, 0.3, math::deg_to_rad(-7.7));
  EXPECT_NEAR(c3.speed_m_s, 0.3 * 217.56 / std::cos(math::deg_to_rad(7.7)), 1e-9 * 65.9);
  EXPECT_NEAR(advance_ratio(m, c3), 0.3, 1e-12);
}

// The sign seen by the rotor itself (physics, not the formula again): flat pitch, no induced inflow. Air coming
// down through the disc (alpha_s < 0) meets the blades from above, a negative angle of attack: the thrust is
// negative; alpha_s > 0 blows up through the disc: positive thrust (the windmill-brake / autorotation side).
// Magnitude by the blade-element picture: dT = (rho/2) a c (Omega r)^2 (-lambda_f Omega R / (Omega r)) dr per blade
// in the mean over a revolution, a small-angle estimate shown for scale (not asserted: the advance ratio adds
// the mu^2 terms and the flow angle is not small at the root).
TEST(WindTunnel, RotorThrustHasTheSignOfTheFreeStreamThroughTheDisc) {
  const rotor::RotorModel m(rigid_rotor());
  for (const double alpha_deg : {-6.0, 6.0}) {
    rotor::RotorState st = rotor::make_rotor_state(m);
    rotor::RotorWorkspace ws(m);
    const WindTunnelCondition c{20.0, math::deg_to_rad(alpha_deg)};
    const rotor::RotorInputs in = wind_tunnel_inputs(c, {});
    double thrust = 0.0;
    const int frames = 71;
    for (int n = 0; n < frames; ++n) thrust += rotor::rotor_step(m, in, m.options().dt_s, st, ws).performance.thrust_N / frames;
    const double lambda_f = freestream_inflow_ratio(m, c), WR = 44.4 * 4.9;
    const double estimate = -4 * 0.5 * 1.225 * 2 * math::kPi * 0.27 * lambda_f * WR * 44.4 * 0.5 * (4.9 * 4.9 - 1.0);
    std::printf("alpha_s %+.0f deg: lambda_f %+.5f, mean thrust %+.1f N (small-angle estimate %+.1f N); sign must be "
                "that of -lambda_f\n", alpha_deg, lambda_f, thrust, estimate);
    EXPECT_LT(thrust * lambda_f, 0.0);
  }
}

TEST(WindTunnel, BadConditionsNameTheField) {
  const rotor::RotorModel m(rigid_rotor());
  const auto has = [](const std::string& msg, const char* what) { return msg.find(what) != std::string::npos; };
  EXPECT_TRUE(has(test::input_error_message([] { wind_tunnel_inputs({-1.0, 0.0}, {}); }), "speed_m_s"));
  EXPECT_TRUE(has(test::input_error_message([] { wind_tunnel_inputs({10.0, math::deg_to_rad(90.0)}, {}); }), "shaft_alpha_rad"));
  EXPECT_TRUE(has(test::input_error_message([] { wind_tunnel_inputs({std::nan(""), 0.0}, {}); }), "speed_m_s"));
  EXPECT_TRUE(has(test::input_error_message([] { wind_tunnel_inputs({10.0, 0.0}, {std::nan(""), 0.0, 0.0}); }), "theta0_rad"));
  EXPECT_TRUE(has(test::input_error_message([&] { condition_for_advance_ratio(m, -0.1, 0.0); }), "mu"));
  EXPECT_TRUE(has(test::input_error_message([&] { advance_ratio(m, {5.0, -2.0}); }), "shaft_alpha_rad"));
}

}  // namespace
}  // namespace rotorsim::analysis
