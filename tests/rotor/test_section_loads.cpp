// Validation of the element loads (rotor/section_loads.hpp): angle of attack and force directions by
// hand, thin-aerofoil lift, yawed and reversed flow, the moment about the elastic axis, and D'Alembert's
// inertial loads of a uniformly accelerated section (eqs 77-78).
#include "section_loads_test_support.hpp"

#include "rotorsim/math/rotations.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::rotor {
namespace {

using math::deg_to_rad;
using math::kPi;
using test::OneStep;

constexpr double kRho = 1.225;
// Relative error of the flat-plate table's linear interpolation of sin(alpha) on its 0.25 deg grid:
// at most h^2/8 = (0.25 deg)^2/8 = 2.4e-6 of the value (plus round-off): the tolerance of every lift
// compared below with the flat plate's closed form.
constexpr double kTableTol = 3e-6;

SectionProperties plain_section(double chord_m) { return {chord_m, 0.0, 0.0, 0.0, 0.0}; }

// The chord pitched theta nose-up from A (no flap, lag or sweep): b from A is Rx(theta) (eq 74 with
// only theta_m). Air relative to the section in A: from ahead at V (the blade moves towards +y_A) and
// moving vertically at w_air (w_air < 0: downwash through the disc). By hand: the air arrives inclined
// by phi = atan(-w_air / V) above the horizontal ... seen from the section, so alpha = theta - phi
// for downwash and theta + |phi| for upwash. Lift is normal to the air's direction, up:
// L (0, w_air, V) / W, W = sqrt(V^2 + w_air^2), L = q c cl, cl = 2 pi sin(alpha) / beta (flat plate).
TEST(RotorSectionFlow, FlowFromAheadBelowTheChordGivesPositiveAlphaAndALiftUpInA) {
  const aero::LbModel m = test::flat_plate_model(aero::LbMode::QuasiSteady);
  const double c = 0.27, V = 150.0, theta = deg_to_rad(8.0);
  const Eigen::Matrix3d R_b_from_A = math::Rx(theta);
  double worst_alpha = 0.0, worst_force = 0.0;
  for (const double w_air : {-10.0, 0.0, 12.0, -15.0}) {
    const Eigen::Vector3d u_A(0.0, -V, w_air);
    const double W = std::hypot(V, w_air);
    const double a_sound = W / 0.3;  // Mach 0.3 exactly on a table row
    OneStep s(m, plain_section(c), 1);
    s.run({R_b_from_A * u_A}, kRho, a_sound);
    const double alpha_hand = theta + std::atan2(w_air, V);
    const double e_alpha = std::abs(s.ws.alpha_rad[0] - alpha_hand);
    worst_alpha = std::max(worst_alpha, e_alpha);
    EXPECT_LT(e_alpha, 1e-14);
    EXPECT_NEAR(s.ws.mach[0], 0.3, 1e-15);
    EXPECT_NEAR(s.ws.speed_normal_m_s[0], W, 1e-12);

    const double beta = std::sqrt(1.0 - 0.09);
    const double L = 0.5 * kRho * W * W * c * 2.0 * kPi * std::sin(alpha_hand) / beta;
    const Eigen::Vector3d f_hand = L * Eigen::Vector3d(0.0, w_air, V) / W;  // cd = 0: lift only
    const Eigen::Vector3d f_b(s.ws.f_aero_b.x[0], s.ws.f_aero_b.y[0], s.ws.f_aero_b.z[0]);
    const Eigen::Vector3d f_A = R_b_from_A.transpose() * f_b;
    const double e_f = (f_A - f_hand).norm() / std::abs(L);
    worst_force = std::max(worst_force, e_f);
    std::printf("theta 8 deg, w_air %+5.1f m/s: alpha %.6f deg (hand %.6f), f_A = (%.3e, %.4f, %.4f) N/m, "
                "hand (%.3e, %.4f, %.4f), |err|/L = %.2e (tol %.0e)\n",
                w_air, math::rad_to_deg(s.ws.alpha_rad[0]), math::rad_to_deg(alpha_hand), f_A.x(), f_A.y(), f_A.z(),
                f_hand.x(), f_hand.y(), f_hand.z(), e_f, kTableTol);
    EXPECT_LT(e_f, kTableTol);
    EXPECT_GT(f_A.z(), 0.0) << "lift must point up in A for positive alpha";
    if (w_air < 0.0) {
      EXPECT_LT(f_A.y(), 0.0) << "downwash tilts the lift back (induced drag)";
    }
  }
  std::printf("worst alpha error %.1e rad (tol 1e-14), worst force error %.1e of L (tol %.0e)\n", worst_alpha,
              worst_force, kTableTol);
}

// Thin-aerofoil theory: L = 1/2 rho V^2 c 2 pi alpha per unit span (incompressible, small alpha). The
// quasi-steady flat plate holds 2 pi sin(alpha), which differs from 2 pi alpha by alpha^2/6 relative:
// the tolerance is alpha^2/6 (the small-angle limit, stated) plus the table tolerance. Each case is
// repeated with a radial component of 80 m/s: by the independence principle the lift is that of the
// normal speed V_n alone. M ~ 1e-7 (speed of sound 1e9 m/s): incompressible.
TEST(RotorSectionFlow, QuasiSteadyFlatPlateLiftMatchesThinAerofoilTheoryWithAndWithoutRadialFlow) {
  const aero::LbModel m = test::flat_plate_model(aero::LbMode::QuasiSteady);
  const double c = 0.4, Vn = 120.0;
  for (const double alpha_deg : {1.0, 3.0, -2.0, 0.5})
    for (const double u_radial : {0.0, 80.0, -80.0}) {
      const double a = deg_to_rad(alpha_deg);
      OneStep s(m, plain_section(c), 1, {YawedFlowDrag::AlongTotalVelocity, true});
      s.run({Eigen::Vector3d(u_radial, -Vn * std::cos(a), Vn * std::sin(a))}, kRho, 1e9);
      // Lift: the force along (sin a, cos a) in (y_b, z_b), normal to the air's direction.
      const double L = s.ws.f_aero_b.y[0] * std::sin(a) + s.ws.f_aero_b.z[0] * std::cos(a);
      const double L_thin = 0.5 * kRho * Vn * Vn * c * 2.0 * kPi * a;
      const double err = test::rel_err(L, L_thin), tol = a * a / 6.0 + kTableTol;
      std::printf("alpha %+4.1f deg, u_radial %+5.1f m/s: L = %.5f N/m, thin aerofoil %.5f, rel err %.2e (tol %.2e)\n",
                  alpha_deg, u_radial, L, L_thin, err, tol);
      EXPECT_LT(err, tol);
      EXPECT_NEAR(s.ws.alpha_rad[0], a, 1e-15);
      EXPECT_NEAR(flow_sweep_rad(s.ux[0], s.ws.speed_normal_m_s[0]), std::atan2(u_radial, Vn), 1e-15);
      EXPECT_EQ(s.ws.f_aero_b.x[0], 0.0) << "flat plate cd = 0: no radial drag";
    }
}

// Compressible yawed flow: normal Mach 0.3, radial Mach 0.3 (total 0.42). By the independence principle
// the section sees M_n = 0.3: L = q_n c 2 pi sin(alpha) / beta(0.3) (flat plate, Prandtl-Glauert).
TEST(RotorSectionFlow, YawedFlowUsesTheNormalMachAndDynamicPressure) {
  const aero::LbModel m = test::flat_plate_model(aero::LbMode::QuasiSteady);
  const double c = 0.3, a_sound = 340.0, Vn = 0.3 * a_sound, a = deg_to_rad(4.0);
  OneStep s(m, plain_section(c), 1);
  s.run({Eigen::Vector3d(0.3 * a_sound, -Vn * std::cos(a), Vn * std::sin(a))}, kRho, a_sound);
  const double L = s.ws.f_aero_b.y[0] * std::sin(a) + s.ws.f_aero_b.z[0] * std::cos(a);
  const double L_hand = 0.5 * kRho * Vn * Vn * c * 2.0 * kPi * std::sin(a) / std::sqrt(1.0 - 0.09);
  const double err = test::rel_err(L, L_hand);
  std::printf("normal Mach %.4f (want 0.3), sweep %.3f deg (want 45): L = %.4f N/m, hand %.4f, rel err %.2e (tol %.0e)\n",
              s.ws.mach[0], math::rad_to_deg(flow_sweep_rad(s.ux[0], s.ws.speed_normal_m_s[0])), L, L_hand, err, kTableTol);
  EXPECT_NEAR(s.ws.mach[0], 0.3, 1e-15);
  EXPECT_NEAR(flow_sweep_rad(s.ux[0], s.ws.speed_normal_m_s[0]), 0.25 * kPi, 1e-15);
  EXPECT_NEAR(s.ws.dynamic_pressure_Pa[0], 0.5 * kRho * Vn * Vn, 1e-9);
  EXPECT_LT(err, kTableTol);
}

// Pure radial flow: no normal speed, so no 2-D lift or drag, alpha = 0 (not pi), sweep 90 deg. Mostly
// radial flow past a NACA 0012 at zero incidence: no lift; the drag acts along the total air velocity
// (Johnson's F_r = D u_r / U), so (f_x, f_y) is parallel to (u_x, u_y) with f_y = -q_n c cd(0, M_n); with
// YawedFlowDrag::None the radial part is dropped and the chordwise drag is unchanged.
TEST(RotorSectionFlow, RadialFlowGivesNoTwoDimensionalLiftAndADragAlongTheTotalVelocity) {
  const aero::LbModel m = test::naca0012_model(aero::LbMode::QuasiSteady);
  const double c = 0.27, a_sound = 340.0;
  {
    OneStep s(m, plain_section(c), 2);
    s.run({Eigen::Vector3d(60.0, 0.0, 0.0), Eigen::Vector3d(-60.0, -0.0, 0.0)}, kRho, a_sound);
    for (int p = 0; p < 2; ++p) {
      std::printf("pure radial flow %+.0f m/s: alpha %.3g rad, V_n %.3g, sweep %.4f rad, f_b = (%g, %g, %g), m_x %g\n",
                  s.ux[p], s.ws.alpha_rad[p], s.ws.speed_normal_m_s[p], flow_sweep_rad(s.ux[p], s.ws.speed_normal_m_s[p]), s.ws.f_aero_b.x[p],
                  s.ws.f_aero_b.y[p], s.ws.f_aero_b.z[p], s.ws.m_aero_b.x[p]);
      EXPECT_EQ(s.ws.alpha_rad[p], 0.0);
      EXPECT_EQ(s.ws.speed_normal_m_s[p], 0.0);
      EXPECT_NEAR(std::abs(flow_sweep_rad(s.ux[p], s.ws.speed_normal_m_s[p])), 0.5 * kPi, 1e-15);
      EXPECT_EQ(s.ws.f_aero_b.x[p], 0.0);
      EXPECT_EQ(s.ws.f_aero_b.y[p], 0.0);
      EXPECT_EQ(s.ws.f_aero_b.z[p], 0.0);
      EXPECT_EQ(s.ws.m_aero_b.x[p], 0.0);
    }
  }
  const double Vn = 90.0, ur = 40.0, Mn = Vn / a_sound;
  const double cd = m.table().lookup(0.0, Mn).cd;
  const double q = 0.5 * kRho * Vn * Vn;
  for (const YawedFlowDrag opt : {YawedFlowDrag::AlongTotalVelocity, YawedFlowDrag::None}) {
    OneStep s(m, plain_section(c), 1, {opt, true});
    s.run({Eigen::Vector3d(ur, -Vn, 0.0)}, kRho, a_sound);
    const double fx = s.ws.f_aero_b.x[0], fy = s.ws.f_aero_b.y[0], fz = s.ws.f_aero_b.z[0];
    const double fx_hand = opt == YawedFlowDrag::None ? 0.0 : q * c * cd * ur / Vn;
    std::printf("%s: f_b = (%.5f, %.5f, %.2e) N/m; hand (%.5f, %.5f, 0); f_x/f_y = %.5f, u_x/u_y = %.5f\n",
                opt == YawedFlowDrag::None ? "independence only " : "drag along total V", fx, fy, fz, fx_hand,
                -q * c * cd, fx / fy, ur / -Vn);
    EXPECT_NEAR(fy, -q * c * cd, 1e-12 * q * c * cd);
    EXPECT_NEAR(fx, fx_hand, 1e-12 * q * c * cd);
    EXPECT_NEAR(fz, 0.0, 1e-12 * q * c);
  }
}

// Reversed flow (air from the trailing edge, u_y > 0): alpha = atan2(u_z, -u_y) is near +-180 deg. The
// force is checked against the table's cl, cd at that alpha resolved by hand (cl normal to the air's
// direction (sin a, cos a), cd along it (-cos a, sin a)): a second route to the (cc, cn) form. The NACA
// 0012 table's reversed-flow branch has cl < 0 just below 180 deg, so air from behind and below pushes
// the section up, and the drag points along the air, towards the leading edge (+y_b). Quasi-steady and
// full L-B (beyond the 45 deg cut-out the full model returns the static table).
TEST(RotorSectionFlow, ReversedFlowGivesAlphaNearPiAndDragTowardsTheLeadingEdge) {
  const double c = 0.27, a_sound = 340.0, V = 60.0;
  for (const aero::LbMode mode : {aero::LbMode::QuasiSteady, aero::LbMode::Full}) {
    const aero::LbModel m = test::naca0012_model(mode);
    for (const double inc_deg : {4.0, -4.0, 0.0, 16.0, -30.0}) {
      const double inc = deg_to_rad(inc_deg);  // incidence of the reversed flow on the lower surface
      OneStep s(m, plain_section(c), 1);
      s.run({Eigen::Vector3d(0.0, V * std::cos(inc), V * std::sin(inc))}, kRho, a_sound);
      const double a = s.ws.alpha_rad[0];
      const double a_hand = inc >= 0.0 ? kPi - inc : -kPi - inc;
      const aero::StaticCoefficients st = m.table().lookup(a_hand, V / a_sound);
      const double qc = 0.5 * kRho * V * V * c;
      const double fy_hand = qc * (st.cl * std::sin(a_hand) - st.cd * std::cos(a_hand));
      const double fz_hand = qc * (st.cl * std::cos(a_hand) + st.cd * std::sin(a_hand));
      const double fy = s.ws.f_aero_b.y[0], fz = s.ws.f_aero_b.z[0];
      const double e = std::hypot(fy - fy_hand, fz - fz_hand) / qc;
      // Round-off only. The angles are table nodes (2 deg apart there): full L-B beyond its cut-out
      // returns the static cn, cc interpolated between nodes, the hand route interpolates cl, cd; they
      // agree on the nodes and differ between them by O(h^2) (5e-4 of q c at 165 deg, measured).
      const double tol = 1e-12;
      std::printf("%s incidence %+5.1f deg: alpha %.4f deg (hand %.4f), cl %.4f cd %.4f, f_b = (%.4f, %.4f) "
                  "hand (%.4f, %.4f) N/m, err/qc %.1e (tol %.0e)\n",
                  mode == aero::LbMode::Full ? "full L-B   " : "quasi-steady", inc_deg, math::rad_to_deg(a),
                  math::rad_to_deg(a_hand), st.cl, st.cd, fy, fz, fy_hand, fz_hand, e, tol);
      EXPECT_NEAR(a, a_hand, 1e-14);
      EXPECT_LT(e, tol);
      // The drag (force along the air's direction (cos inc, sin inc)) is positive; at small incidence
      // it dominates the chord force, which then points towards the leading edge.
      EXPECT_GT(fy * std::cos(inc) + fz * std::sin(inc), 0.0) << "the drag points along the air";
      if (std::abs(inc_deg) <= 4.0) {
        EXPECT_GT(fy, 0.0) << "reversed flow: the chord force points towards the leading edge";
      }
      if (inc_deg > 0.0) {
        EXPECT_GT(fz, 0.0) << "air from behind and below lifts the section";
      }
      if (inc_deg < 0.0) {
        EXPECT_LT(fz, 0.0);
      }
    }
  }
}

// Reversed flow is passed through, not around: the air's direction swept slowly through the trailing
// edge (alpha from +170 deg through +-180 to -170 deg, wrapping at pi) in full L-B: the loads step by
// about the same amount at the wrap as anywhere else on the sweep (the table is periodic and L-B's lags
// see alpha reflected onto [-pi/2, pi/2], continuous through pi). Criterion: the largest step of the
// force over the three steps around the wrap is below 2x the median step of the sweep (a jump to the
// other branch would be a force change of order q c, ~100x the median step).
TEST(RotorSectionFlow, ReversedFlowThroughPlusMinus180DegIsContinuousInFullLeishmanBeddoes) {
  const aero::LbModel m = test::naca0012_model(aero::LbMode::Full);
  const double c = 0.27, a_sound = 340.0, V = 50.0, dt = 0.002;
  OneStep s(m, plain_section(c), 1);
  const double phi0 = deg_to_rad(10.0);  // air direction measured from +y_b: alpha = pi - phi
  s.run({Eigen::Vector3d(0.0, V * std::cos(phi0), V * std::sin(phi0))}, kRho, a_sound, dt);
  const int n = 400;
  std::vector<double> step(n, 0.0);
  std::vector<double> alpha(n, 0.0);
  double fy_prev = s.ws.f_aero_b.y[0], fz_prev = s.ws.f_aero_b.z[0];
  for (int k = 0; k < n; ++k) {
    const double phi = phi0 - deg_to_rad(20.0) * (k + 1) / n;  // 10 deg .. -10 deg
    const double uy = V * std::cos(phi), uz = V * std::sin(phi), q = 0.0;
    const double ux = 0.0;
    const SectionFlowInput in{{&ux, &uy, &uz}, &q, kRho, a_sound};
    section_aero_loads(s.model, in, dt, s.lb, s.ws);
    step[static_cast<std::size_t>(k)] = std::hypot(s.ws.f_aero_b.y[0] - fy_prev, s.ws.f_aero_b.z[0] - fz_prev);
    alpha[static_cast<std::size_t>(k)] = s.ws.alpha_rad[0];
    fy_prev = s.ws.f_aero_b.y[0];
    fz_prev = s.ws.f_aero_b.z[0];
  }
  int wrap = -1;
  for (int k = 1; k < n; ++k)
    if (alpha[static_cast<std::size_t>(k - 1)] > 0.0 && alpha[static_cast<std::size_t>(k)] < 0.0) wrap = k;
  ASSERT_GT(wrap, 1);
  std::vector<double> sorted = step;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double at_wrap = std::max({step[static_cast<std::size_t>(wrap - 1)], step[static_cast<std::size_t>(wrap)],
                                   step[static_cast<std::size_t>(wrap + 1)]});
  std::printf("air direction swept 20 deg through the trailing edge in %d steps: alpha %.3f -> %.3f deg at the wrap; "
              "largest force step there %.4f N/m, median step %.4f N/m, ratio %.2f (tol 2); q c = %.1f N/m\n",
              n, math::rad_to_deg(alpha[static_cast<std::size_t>(wrap - 1)]),
              math::rad_to_deg(alpha[static_cast<std::size_t>(wrap)]), at_wrap, median, at_wrap / median,
              0.5 * kRho * V * V * c);
  EXPECT_LT(at_wrap, 2.0 * median);
}

// Moment per unit span about the elastic axis: quarter-chord moment q c^2 cm plus the c/4 force's arm
// (quarter chord y_qc ahead of the elastic axis: lift there pitches the section nose up). Flat plate
// (cm = 0): m_x = y_qc L_n exactly the arm term; NACA 0012 at 12 deg (cm != 0 there) both terms; the
// option off leaves q c^2 cm.
TEST(RotorSectionFlow, PitchingMomentAboutTheElasticAxisAddsTheQuarterChordForceArm) {
  const double c = 0.3, a_sound = 340.0, V = 110.0, y_qc = 0.025;
  for (const bool naca : {false, true})
    for (const bool about_ea : {true, false}) {
      const aero::LbModel m = naca ? test::naca0012_model(aero::LbMode::QuasiSteady)
                                   : test::flat_plate_model(aero::LbMode::QuasiSteady);
      const double a = deg_to_rad(naca ? 12.0 : 5.0);
      OneStep s(m, {c, y_qc, 0.0, 0.0, 0.0}, 1, {YawedFlowDrag::AlongTotalVelocity, about_ea});
      s.run({Eigen::Vector3d(0.0, -V * std::cos(a), V * std::sin(a))}, kRho, a_sound);
      const aero::StaticCoefficients st = m.table().lookup(a, V / a_sound);
      const double q = 0.5 * kRho * V * V;
      const double fz_hand = q * c * (st.cl * std::cos(a) + st.cd * std::sin(a));  // normal force at c/4
      const double mx_hand = q * c * c * st.cm + (about_ea ? y_qc * fz_hand : 0.0);
      const double mx = s.ws.m_aero_b.x[0];
      std::printf("%s alpha %.0f deg, about %s: cm %.5f, m_x = %.6f N m/m, hand %.6f (arm term %.6f), err %.1e "
                  "(tol 1e-12 q c^2)\n",
                  naca ? "NACA 0012 " : "flat plate", math::rad_to_deg(a), about_ea ? "elastic axis" : "c/4         ",
                  st.cm, mx, mx_hand, about_ea ? y_qc * fz_hand : 0.0, std::abs(mx - mx_hand));
      EXPECT_NEAR(mx, mx_hand, 1e-12 * q * c * c);
      EXPECT_EQ(s.ws.m_aero_b.y[0], 0.0);
      if (!naca && about_ea) {
        EXPECT_GT(mx, 0.0) << "lift ahead of the elastic axis is nose-up";
      }
    }
}

// D'Alembert, eqs 77-78: a rigid section accelerated uniformly at a (in b) and in torsion at theta_dd,
// with no air load, carries df = -m' a and, its inertia force -m' a acting at the c.g. (0, Y, 0) from the
// elastic axis, dm = (0, Y, 0) x (-m' a) - I' (theta_dd, 0, 0) = (-m' Y a_z - I' theta_dd, 0, m' Y a_x).
// A known aerodynamic load is superposed unchanged.
TEST(RotorSectionInertia, UniformlyAcceleratedRigidSectionCarriesMinusMassTimesAcceleration) {
  const double m = 8.5, Ip = 0.012, Y = 0.015;
  SectionModel model(2, {{0.27, 0.0, m, Ip, Y}});
  SectionWorkspace ws(2);
  const double f_aero[2][3] = {{0.0, 0.0, 0.0}, {3.0, -40.0, 900.0}};
  const double m_aero[2][3] = {{0.0, 0.0, 0.0}, {-7.0, 0.5, 0.25}};
  for (int p = 0; p < 2; ++p) {
    ws.f_aero_b.x[p] = f_aero[p][0], ws.f_aero_b.y[p] = f_aero[p][1], ws.f_aero_b.z[p] = f_aero[p][2];
    ws.m_aero_b.x[p] = m_aero[p][0], ws.m_aero_b.y[p] = m_aero[p][1], ws.m_aero_b.z[p] = m_aero[p][2];
  }
  const double ax[2] = {-1900.0, 12.0}, ay[2] = {35.0, -4.0}, az[2] = {220.0, 60.0}, tdd[2] = {150.0, -30.0};
  dalembert_loads(model, {{ax, ay, az}, tdd}, ws);
  double worst = 0.0;
  for (int p = 0; p < 2; ++p) {
    const double df_hand[3] = {f_aero[p][0] - m * ax[p], f_aero[p][1] - m * ay[p], f_aero[p][2] - m * az[p]};
    const double dm_hand[3] = {m_aero[p][0] - m * Y * az[p] - Ip * tdd[p], m_aero[p][1], m_aero[p][2] + m * Y * ax[p]};
    const double df[3] = {ws.df_b.x[p], ws.df_b.y[p], ws.df_b.z[p]};
    const double dm[3] = {ws.dm_b.x[p], ws.dm_b.y[p], ws.dm_b.z[p]};
    for (int k = 0; k < 3; ++k) {
      worst = std::max({worst, std::abs(df[k] - df_hand[k]), std::abs(dm[k] - dm_hand[k])});
      EXPECT_NEAR(df[k], df_hand[k], 1e-10);
      EXPECT_NEAR(dm[k], dm_hand[k], 1e-10);
    }
    std::printf("section %d: df = (%.3f, %.3f, %.3f) N/m hand (%.3f, %.3f, %.3f); dm = (%.4f, %.4f, %.4f) N m/m hand "
                "(%.4f, %.4f, %.4f)\n",
                p, df[0], df[1], df[2], df_hand[0], df_hand[1], df_hand[2], dm[0], dm[1], dm[2], dm_hand[0],
                dm_hand[1], dm_hand[2]);
  }
  std::printf("worst |error| %.1e (tol 1e-10: round-off of products ~1e4)\n", worst);
}

}  // namespace
}  // namespace rotorsim::rotor
