// The blades as a rigid part of the airframe (aircraft/rotor_rigid_inertia.hpp): their mass properties against
// closed forms, and the share of the rotor's hub loads their rigid motion makes against the rotor's own D'Alembert
// loads (a second method: the element kinematics of eqs 58-73 summed by eq 80), before and after the aircraft
// takes it out.
#include "../support/bo105_aircraft.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/aircraft/rotor_rigid_inertia.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::aircraft {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Uniform coned blades: mass mu (R - r_cut) per blade, CG height mu sin(beta) integral of s ds / mass, exact for
// the element quadrature (the midpoint rule integrates a linear function exactly).
TEST(RotorRigidInertia, UniformBladesMatchTheirClosedForms) {
  rotor::RotorOptions o = test::bo105_rotor_options(-1, 0, {0, 0, 0});
  o.blade_description.reset();
  o.blade_modes.reset();
  o.spacing = rotor::ElementSpacing::EqualWidth;
  o.mass_per_length_kg_m = 7.5;
  o.precone_rad = 2.5 * kDeg;
  o.root_offset_m = 0.3;
  o.root_cutout_m = 0.2 * o.radius_m;
  o.hub.hub_position_body_m = {0.1, 0.0, -1.5};
  o.hub.shaft_tilt_forward_rad = 3.0 * kDeg;
  // The blade from the cut-out (elements only, 0 inertia points) and from its root (the inertia-only points inside the
  // cut-out too, rotor/root_inertia.hpp): both in eq 80, both in the rigid share.
  for (const int points : {0, 4}) {
    o.root_inertia_points = points;
    const rotor::RotorModel model(o);
    const RotorRigidInertia g = rotor_rigid_inertia(model);
    const double mu = o.mass_per_length_kg_m, s0 = points > 0 ? 0.0 : o.root_cutout_m - o.root_offset_m,
                 s1 = o.radius_m - o.root_offset_m;
    const double m_blade = mu * (s1 - s0), zc = std::sin(o.precone_rad) * 0.5 * (s1 * s1 - s0 * s0) / (s1 - s0);
    // The shaft tilted 3 deg forward: up the shaft is (sin 3, 0, -cos 3) in body axes.
    const Eigen::Vector3d cg = o.hub.hub_position_body_m + zc * Eigen::Vector3d(std::sin(3.0 * kDeg), 0.0, -std::cos(3.0 * kDeg));
    std::printf("  uniform blades from %.3f m (%d inertia points inside the cut-out): mass %.6f kg (closed form %.6f), CG "
                "(%.6f, %.6f, %.6f) m (closed form (%.6f, %.6f, %.6f)); tolerance 1e-12 (rounding)\n",
                o.root_offset_m + s0, points, g.mass_kg, o.n_blades * m_blade, g.cg_body_m.x(), g.cg_body_m.y(),
                g.cg_body_m.z(), cg.x(), cg.y(), cg.z());
    EXPECT_NEAR(g.mass_kg, o.n_blades * m_blade, 1e-12 * o.n_blades * m_blade);
    EXPECT_NEAR((g.cg_body_m - cg).norm(), 0.0, 1e-12);
  }
}

TEST(RotorRigidInertia, TheDalembertLoadOfABodyFixedMassInATurn) {
  // A point mass (J = 0) 1.5 m above the CG in a steady turn at yaw rate r with forward speed u: centripetal
  // acceleration u r to starboard, so the load is -m u r along y and its roll moment about the CG c x F.
  RotorRigidInertia g;
  g.mass_kg = 80.0;
  g.cg_body_m = {0.0, 0.0, -1.5};
  const BodyForces f = rigid_rotor_dalembert_load(g, {40.0, 0.0, 0.0}, Eigen::Vector3d::Zero(), {0.0, 0.0, 0.1},
                                                  Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.force_N.y(), -80.0 * 40.0 * 0.1, 1e-12);
  EXPECT_NEAR(f.moment_N_m.x(), -1.5 * 80.0 * 40.0 * 0.1, 1e-12);  // (c x F)_x = c_y F_z - c_z F_y = 1.5 F_y
  // An angular acceleration: the point's tangential acceleration domega/dt x c.
  const BodyForces h = rigid_rotor_dalembert_load(g, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                  Eigen::Vector3d::Zero(), {2.0, 0.0, 0.0});
  EXPECT_NEAR(h.force_N.y(), -80.0 * 2.0 * 1.5, 1e-12);  // (2, 0, 0) x (0, 0, -1.5) = (0, 3, 0)
}

// The Bo105 aircraft in hover, the body held at rest, a held in-plane acceleration a of the body: over a periodic
// revolution the blades' mass centre moves periodically, so by momentum the rotor's own inertial loads (eq 80,
// every element's -dm a_e) change in the mean by exactly -m a, m the blades' mass of rotor_rigid_inertia, and the
// aircraft's main-rotor loads, with the rigid share taken out, not at all. The air is made 10^4 times thinner so
// that the aerodynamic loads the blades' lag response brings drop out (at full density they are 3 % of m a: printed).
// With the correction's sign turned or left out the main-rotor loads would change by 2 m a or m a.
struct HeldAcceleration {
  Eigen::Vector3d raw, corrected, expected;
  double mass_kg;
};

HeldAcceleration held_acceleration(double density_factor, const Eigen::Vector3d& a) {
  AircraftOptions opt = test::bo105_aircraft_options();
  opt.main_rotor.density_kg_m3 *= density_factor;
  opt.subtract_blade_rigid_share = true;
  const AircraftModel m(opt);
  AircraftWorkspace ws(m);
  const PilotControls c{55.0, 50.0, 50.0, 50.0};
  analysis::MarchOptions mo;
  mo.min_revolutions = 8;
  mo.periodicity_tolerance_rad = 1e-6;
  analysis::AircraftMarchResult r[2];
  for (int i = 0; i < 2; ++i) {
    AircraftState s = make_aircraft_state(m, {});
    s.last_rates.uvw_dot_m_s2 = i == 0 ? Eigen::Vector3d::Zero() : a;
    r[i] = analysis::march_aircraft_to_periodic(m, c, mo, s, ws);
  }
  const Eigen::Matrix3d body_from_O = m.rotor->hub.R_O_from_body.transpose();
  HeldAcceleration h;
  h.raw = body_from_O * (r[1].rotor.averages.force_on_hub_O_N - r[0].rotor.averages.force_on_hub_O_N);
  h.corrected = r[1].main_rotor.force_N - r[0].main_rotor.force_N;
  h.mass_kg = m.rotor_rigid.mass_kg;
  h.expected = -h.mass_kg * a;
  std::printf("  density x %g, held acceleration (%.1f, %.1f, %.1f) m/s^2, blades %.2f kg: the rotor's loads change by "
              "(%.2f, %.2f, %.2f) N against -m a = (%.2f, %.2f, %.2f) N (error %.2e of |m a|); with the rigid share out "
              "(%.2f, %.2f, %.2f) N (%.2e of |m a|)\n",
              density_factor, a.x(), a.y(), a.z(), h.mass_kg, h.raw.x(), h.raw.y(), h.raw.z(), h.expected.x(),
              h.expected.y(), h.expected.z(), (h.raw - h.expected).norm() / h.expected.norm(), h.corrected.x(),
              h.corrected.y(), h.corrected.z(), h.corrected.norm() / h.expected.norm());
  return h;
}

TEST(RotorRigidInertia, AHeldAccelerationMovesTheRotorsLoadsByTheBladesMassOnly) {
  const Eigen::Vector3d a(0.6, -0.8, 0.0);
  const HeldAcceleration thin = held_acceleration(1e-4, a);
  // 0.01 of |m a|: momentum holds for the rotor's inertial sums up to its modal representation and the march's
  // periodicity (measured 3e-3, printed above).
  std::printf("  asserted (thin air): error < 0.01 of |m a| both ways\n");
  EXPECT_LT((thin.raw - thin.expected).norm() / thin.expected.norm(), 0.01);
  EXPECT_LT(thin.corrected.norm() / thin.expected.norm(), 0.01);
  held_acceleration(1.0, a);  // printed only: the aerodynamic response of the lagging blades
}

}  // namespace
}  // namespace rotorsim::aircraft
