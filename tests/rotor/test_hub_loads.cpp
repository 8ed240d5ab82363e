// Hub loads and multi-blade coordinates (hub_loads.hpp) against hand-worked cases: the cantilever signs of
// eq 79, the transfer of eqs 81-82 for a tilted shaft and an offset hub, the torque/power sign for both
// rotation directions, and eqs 48-50 recovering known coordinates exactly.
#include "rotorsim/math/rotations.hpp"
#include "rotorsim/rotor/hub_loads.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace {

using namespace rotorsim::rotor;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

TEST(HubLoads, Eq79RootMomentHasTheCantileverSignsOfATipLoad) {
  // Cantilever of length L = 4 m, EI = 2e5 N m^2, GJ = 5e4 N m^2: an upward tip load F = 100 N gives
  // w_F''(root) = F L / EI; a lag-back tip load the same along -y_A; a nose-up tip torque T = 30 N m
  // gives theta' = T / GJ. The moments about the root passed to the hub are r x F and T by hand:
  // (L,0,0) x (0,0,F) = (0, -F L, 0); (L,0,0) x (0,-F,0) = (0, 0, -F L); (T, 0, 0).
  const double L = 4.0, EI = 2e5, GJ = 5e4, F = 100.0, T = 30.0;
  const Vector3d flap = root_moment_from_stiffness_A(GJ, 0.0, EI, F * L / EI, EI, 0.0);
  const Vector3d lag = root_moment_from_stiffness_A(GJ, 0.0, EI, 0.0, EI, F * L / EI);
  const Vector3d twist = root_moment_from_stiffness_A(GJ, T / GJ, EI, 0.0, EI, 0.0);
  const Vector3d rF = Vector3d(L, 0, 0).cross(Vector3d(0, 0, F));
  const Vector3d rL = Vector3d(L, 0, 0).cross(Vector3d(0, -F, 0));
  const double err = std::max({(flap - rF).norm(), (lag - rL).norm(), (twist - Vector3d(T, 0, 0)).norm()});
  std::printf("eq 79 vs r x F of tip loads: flap (%g, %g, %g), lag (%g, %g, %g), torsion %g N m; max error %.2e (tol 1e-12)\n",
              flap.x(), flap.y(), flap.z(), lag.x(), lag.y(), lag.z(), twist.x(), err);
  EXPECT_LT(err, 1e-12);
}

TEST(HubLoads, Eqs81And82TransferShaftLoadsToTheBodyAboutTheCg) {
  // Shaft tilted forward by g = 5 deg, no sideslip. By geometry (body x fwd, z down): the shaft's top leans
  // forward, so z_O (up the shaft) is (sin g, 0, -cos g) in body axes, and x_O (aft, in the tilted disc,
  // orthogonal to z_O) is (-cos g, 0, -sin g): aft and up, the disc's aft edge being raised. A thrust T
  // along z_O is T (sin g, 0, -cos g); a hub moment M about x_O is M (-cos g, 0, -sin g); with the hub
  // 1.5 m above and 0.2 m aft of the CG, p = (-0.2, 0, -1.5), the moment about the CG adds p x F.
  const double g = 5.0 * kPi / 180.0, T = 2.0e4, Mx = 800.0;
  const Eigen::Matrix3d R_O_from_body = rotorsim::math::R_O_from_body(0.0, g);
  const Vector3d p(-0.2, 0.0, -1.5);
  const BodyLoads b = rotor_loads_on_body(R_O_from_body, p, Vector3d(0, 0, T), Vector3d(Mx, 0, 0));
  const Vector3d F_hand(T * std::sin(g), 0.0, -T * std::cos(g));
  const Vector3d M_hand = Mx * Vector3d(-std::cos(g), 0.0, -std::sin(g)) + p.cross(F_hand);
  const double eF = (b.force_N - F_hand).norm(), eM = (b.moment_about_cg_N_m - M_hand).norm();
  std::printf("eqs 81-82: force (%.2f, %.2f, %.2f) N vs hand, error %.2e; moment (%.2f, %.2f, %.2f) N m, error %.2e "
              "(tol 1e-9 of 2e4)\n", b.force_N.x(), b.force_N.y(), b.force_N.z(), eF, b.moment_about_cg_N_m.x(),
              b.moment_about_cg_N_m.y(), b.moment_about_cg_N_m.z(), eM);
  EXPECT_LT(eF, 1e-9);
  EXPECT_LT(eM, 1e-9);
}

TEST(HubLoads, TorqueAndPowerArePositiveWhenTheBladesDragAgainstTheRotation) {
  // Anticlockwise rotor (rotation +z_O): blade drag gives the hub a moment -Q about z_O; clockwise rotor:
  // +Q. Both must report the positive shaft torque Q and power Q Omega.
  const double Q = 1500.0, omega = 44.4;
  const RotorPerformance ccw = rotor_performance(Vector3d(0, 0, 2e4), Vector3d(0, 0, -Q), omega, true);
  const RotorPerformance cw = rotor_performance(Vector3d(0, 0, 2e4), Vector3d(0, 0, +Q), omega, false);
  std::printf("torque %g / %g N m, power %g / %g W (anticlockwise / clockwise), thrust %g N\n", ccw.torque_N_m,
              cw.torque_N_m, ccw.power_W, cw.power_W, ccw.thrust_N);
  EXPECT_DOUBLE_EQ(ccw.torque_N_m, Q);
  EXPECT_DOUBLE_EQ(cw.torque_N_m, Q);
  EXPECT_DOUBLE_EQ(ccw.power_W, Q * omega);
  EXPECT_DOUBLE_EQ(ccw.thrust_N, 2e4);
}

TEST(HubLoads, Eqs48to50RecoverKnownMultiBladeCoordinates) {
  // x_i = x0 + x1c cos psi_i + x1s sin psi_i + xd (-1)^i at psi_i = psi + i pi/2: exact for 4 blades.
  const double x0 = 0.05, x1c = -0.012, x1s = 0.021, xd = 0.003;
  double worst = 0.0;
  for (double psi : {0.0, 0.3, 1.9, 4.4}) {
    std::array<double, 4> x{}, az{};
    for (int i = 0; i < 4; ++i) {
      az[i] = psi + i * kPi / 2.0;
      x[i] = x0 + x1c * std::cos(az[i]) + x1s * std::sin(az[i]) + xd * (i % 2 == 0 ? 1.0 : -1.0);
    }
    const MultiBlade m = multiblade(x, az);
    worst = std::max({worst, std::abs(m.collective - x0), std::abs(m.cos1 - x1c), std::abs(m.sin1 - x1s),
                      std::abs(m.differential - xd)});
  }
  // Three blades: no differential coordinate; the first harmonics are still exact.
  std::array<double, 3> x3{}, a3{};
  for (int i = 0; i < 3; ++i) {
    a3[i] = 0.7 + i * 2.0 * kPi / 3.0;
    x3[i] = x0 + x1c * std::cos(a3[i]) + x1s * std::sin(a3[i]);
  }
  const MultiBlade m3 = multiblade(x3, a3);
  worst = std::max({worst, std::abs(m3.collective - x0), std::abs(m3.cos1 - x1c), std::abs(m3.sin1 - x1s)});
  std::printf("eqs 48-50 (+ differential): largest error over 4 azimuths, 4 and 3 blades %.2e (tol 1e-15)\n", worst);
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(m3.differential, 0.0);
}

}  // namespace
