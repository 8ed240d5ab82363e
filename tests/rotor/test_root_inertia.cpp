// The blade inboard of the aerodynamic cut-out as inertia-only points (rotor/root_inertia.hpp; paper eq 80 integrates
// the loads over [eR, R]). Closed forms on rigid, coned blades in near-vacuum (density 1e-9 kg/m^3: the aerodynamic
// loads vanish, only D'Alembert's remain), the difference between the rotor with the points and without them:
//  - the centrifugal force and the root moment of the coned segment [eR, cut-out]: a point at L along the rod,
//    radius eR + L cos(beta), carries m' Omega^2 (eR + L cos beta) outward (horizontal), i.e. along the rod
//    (x_C) cos(beta) of it and -sin(beta) of it along z_C; its arm (L, 0, 0) gives M_y = L sin(beta) of it.
//      F_x = m' Omega^2 cos b (eR Lc + cos b Lc^2 / 2),   F_z = -tan(b) F_x,
//      M_y = m' Omega^2 sin b (eR Lc^2 / 2 + cos b Lc^3 / 3),   Lc = cut-out - eR.
//    The midpoint rule of n points is exact for the force's linear integrand and low by exactly m' Omega^2 sin b
//    cos b Lc w^2 / 12 (w = Lc / n) for the moment's quadratic term: the moment is asserted to that, within 1e-9.
//  - the hub force of a body acceleration a (no rotation): the segments' -N_b m_seg a in O, exactly.
// The points' modal forcing on the Bo105 blade: tests/rotor/test_root_inertia_modal_forcing.cpp (validation).
#include "rotor_test_support.hpp"

#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::rotor {
namespace {

RotorOptions coned_vacuum_rotor(int points) {
  RotorOptions o;
  o.n_blades = 4;
  o.radius_m = 4.91;
  o.root_offset_m = 0.3;
  o.root_cutout_m = 1.2;
  o.precone_rad = 0.0436;  // 2.5 deg
  o.omega_rad_s = 44.4;
  o.modes_per_dof = {0, 0, 0};  // rigid blades
  o.mass_per_length_kg_m = 6.0;
  o.polar_inertia_per_length_kg_m = 0.05;
  o.inflow = InflowChoice::PrescribedUniform;
  o.prescribed_inflow_ratio = 0.0;
  o.density_kg_m3 = 1e-9;
  o.root_inertia_points = points;
  return o;
}

// One step from the initial state; the workspace keeps the root loads (eq 80, C_i) and the frames.
struct Stepped {
  explicit Stepped(const RotorOptions& o, const Eigen::Vector3d& uvw_dot_body = Eigen::Vector3d::Zero())
      : model(o), state(make_rotor_state(model)), ws(model) {
    RotorInputs in;
    in.body.uvw_dot_body_m_s2 = uvw_dot_body;
    rotor_step(model, in, o.dt_s, state, ws);
  }
  Eigen::Vector3d hub_force_O(int blade) const {  // blade's root force in computational O
    return ws.R_A_from_O[static_cast<std::size_t>(blade)].transpose() * ws.root_A[static_cast<std::size_t>(blade)].force_N;
  }
  RotorModel model;
  RotorState state;
  RotorWorkspace ws;
};

TEST(RootInertia, CentrifugalForceAndMomentOfTheConedSegmentAgainstClosedForms) {
  for (const int n : {4, 50}) {
    const RotorOptions with = coned_vacuum_rotor(n), without = coned_vacuum_rotor(0);
    const Stepped a(with), b(without);
    ASSERT_EQ(a.model.root_inertia.size(), n);
    const Eigen::Vector3d dF = a.ws.root_A[0].force_N - b.ws.root_A[0].force_N;
    const Eigen::Vector3d dM = a.ws.root_A[0].moment_Nm - b.ws.root_A[0].moment_Nm;
    const double beta = with.precone_rad, eR = with.root_offset_m, Lc = with.root_cutout_m - eR, w = Lc / n;
    const double k = with.mass_per_length_kg_m * with.omega_rad_s * with.omega_rad_s;
    const double Fx = k * std::cos(beta) * (eR * Lc + std::cos(beta) * Lc * Lc / 2.0);
    const double Fz = -std::tan(beta) * Fx;
    const double My = k * std::sin(beta) * (eR * Lc * Lc / 2.0 + std::cos(beta) * Lc * Lc * Lc / 3.0);
    // The midpoint rule's error on the quadratic term, exactly (the integrand is a quadratic in L).
    const double midpoint_low = k * std::sin(beta) * std::cos(beta) * Lc * w * w / 12.0;
    std::printf("root segment [%.2f, %.2f] m, %d points: F_x %.4f N (closed form %.4f), F_z %.4f N (%.4f), M_y %.5f N m "
                "(%.5f; error %.3e, the midpoint rule's own -%.3e; tol 1e-9 of M_y); F_y %.2e, M_x %.2e, M_z %.2e\n",
                eR, eR + Lc, n, dF.x(), Fx, dF.z(), Fz, dM.y(), My, dM.y() - My, midpoint_low, dF.y(), dM.x(), dM.z());
    EXPECT_NEAR(dF.x(), Fx, 1e-9 * Fx);
    EXPECT_NEAR(dF.z(), Fz, 1e-9 * Fx);
    EXPECT_NEAR(dM.y(), My - midpoint_low, 1e-9 * std::abs(My));
    EXPECT_NEAR(dF.y(), 0.0, 1e-9 * Fx);
    EXPECT_NEAR(dM.x(), 0.0, 1e-9 * std::abs(My));
    EXPECT_NEAR(dM.z(), 0.0, 1e-9 * std::abs(My));
  }
}

TEST(RootInertia, BodyAccelerationLoadsTheHubWithTheSegmentsMass) {
  const Eigen::Vector3d a_body(1.5, -0.7, 2.0);  // m/s^2, body axes
  const RotorOptions with = coned_vacuum_rotor(4), without = coned_vacuum_rotor(0);
  const Stepped a(with, a_body), a0(with), b(without, a_body), b0(without);
  Eigen::Vector3d dF = Eigen::Vector3d::Zero();
  for (int i = 0; i < with.n_blades; ++i) dF += (a.hub_force_O(i) - a0.hub_force_O(i)) - (b.hub_force_O(i) - b0.hub_force_O(i));
  const double m_seg = with.mass_per_length_kg_m * (with.root_cutout_m - with.root_offset_m);
  const Eigen::Vector3d expected = -with.n_blades * m_seg * (a.model.hub.R_O_from_body * a_body);
  std::printf("hub force of a %.1f m/s^2 body acceleration from the 4 segments (%.2f kg each): (%.4f, %.4f, %.4f) N, "
              "-N_b m a: (%.4f, %.4f, %.4f) N; error %.2e N (tol 1e-9 of it)\n",
              a_body.norm(), m_seg, dF.x(), dF.y(), dF.z(), expected.x(), expected.y(), expected.z(), (dF - expected).norm());
  EXPECT_LE((dF - expected).norm(), 1e-9 * expected.norm());
}

}  // namespace
}  // namespace rotorsim::rotor
