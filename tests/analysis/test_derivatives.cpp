// The derivative machinery of analysis/derivatives.hpp against closed forms, without the rotor:
//  a. a synthetic load function, linear in the 10 perturbed quantities plus quadratic terms (which central
//     differences cancel exactly), with PRESCRIBED normalised derivatives: derivatives_from_loads recovers them and
//     the control derivatives to 1e-6 (the criterion), the rigid-body part of A is the hand closed form
//     (X_q - w0 ...), and A_check (the accelerations' own differences through rigid_body_rates, a second method)
//     equals A;
//  b. rigid_body_jacobian and euler_kinematics_jacobian: entries by hand (X_q = -w0, Z_q = u0, X_Theta = -g cos
//     Theta0, ...) and every entry against central differences of rigid_body_rates (a plain second method);
//  c. the primed normalisation: a pure rolling moment L gives p_dot = L Izz / D and r_dot = L Ixz / D;
//  d. modes_of on a system built from prescribed eigenvalues and eigenvectors: the names, frequency, damping,
//     period and time to half / double amplitude against their closed forms;
//  e. threads: 1 and 4 give the same numbers bit for bit; bad options and a control pushed off its travel throw
//     InputError naming them; a diverging perturbation throws DivergenceError naming it.
#include "rotorsim/analysis/derivatives.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::analysis {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
constexpr double kG = 9.80665;

// Bo105-like mass and inertias (Padfield's Bo105 data: 2200 kg, 1433 / 4973 / 4099 / 660 kg m^2).
aircraft::RigidBodyModel body_model() {
  aircraft::MassProperties m;
  m.mass_kg = 2200.0;
  m.Ixx_kg_m2 = 1433.0;
  m.Iyy_kg_m2 = 4973.0;
  m.Izz_kg_m2 = 4099.0;
  m.Ixz_kg_m2 = 660.0;
  return aircraft::make_rigid_body_model(m, kG);
}

// A trim-like state with every kinematic term non-zero (a turning, climbing, banked body).
aircraft::RigidBodyState trim_state() {
  aircraft::RigidBodyState s;
  s.uvw_m_s = {41.0, 1.5, -2.0};
  s.pqr_rad_s = {0.01, 0.03, 0.05};
  s.euler_rad = {0.2, -0.1, 0.3};
  return s;
}

// Prescribed normalised derivatives (rows X/m, Y/m, Z/m, L', M/Iyy, N'; Table 1-like magnitudes) and control
// derivatives; the loads that produce them: forces m D, M = Iyy D, (L, N) from the primed rows by solving
// [f4 f3; k4 k3] (L, N) = (L', N').
struct Synthetic {
  Matrix6d D;
  Matrix64d Bc;
  Eigen::Matrix<double, 6, 10> K;  // load derivatives (N, N m per unit)
  aircraft::BodyForces trim_loads;
  aircraft::RigidBodyModel body = body_model();
  aircraft::RigidBodyState s0 = trim_state();
  aircraft::PilotControls c0{40.0, 55.0, 45.0, 35.0};
  Synthetic() {
    D << -0.03, 0.001, 0.02, -0.1, 0.7, -0.02,  //
        0.004, -0.11, -0.006, -0.5, 0.06, -1.3,   //
        -0.01, -0.013, -0.9, 1.3, 1.2, 0.35,      //
        -0.08, -0.26, 0.14, -6.0, 4.3, 0.12,      //
        0.0023, 0.006, 0.13, -0.94, -4.3, 0.11,   //
        -0.035, 0.04, -0.024, -0.77, 1.2, -0.94;
    Bc << 0.002, -0.037, -0.008, 0.0,  //
        -0.008, -0.01, 0.022, 0.029,   //
        -0.37, -0.088, 0.004, 0.0,     //
        0.008, -0.057, 0.079, 0.036,   //
        0.085, 0.078, 0.011, -0.0002,  //
        0.044, -0.048, 0.059, -0.088;
    Eigen::Matrix<double, 6, 10> Dn;
    Dn << D, Bc;
    Eigen::Matrix2d P;
    P << body.f4, body.f3, body.k4, body.k3;
    const Eigen::Matrix2d Pinv = P.inverse();
    for (int k = 0; k < 10; ++k) {
      K.col(k).head<3>() = body.mass.mass_kg * Dn.col(k).head<3>();
      const Eigen::Vector2d LN = Pinv * Eigen::Vector2d(Dn(3, k), Dn(5, k));
      K(3, k) = LN(0);
      K(4, k) = body.mass.Iyy_kg_m2 * Dn(4, k);
      K(5, k) = LN(1);
    }
    trim_loads.force_N = {-500.0, 300.0, -21000.0};
    trim_loads.moment_N_m = {120.0, -340.0, 80.0};
  }
  // Loads at a perturbed input: trim + K dx + a quadratic term in every quantity (cancelled by central differences).
  PerturbationResult operator()(int, const aircraft::RigidBodyState& b, const aircraft::PilotControls& c) const {
    Eigen::Matrix<double, 10, 1> dx;
    dx << b.uvw_m_s - s0.uvw_m_s, b.pqr_rad_s - s0.pqr_rad_s, c.collective_pct - c0.collective_pct,
        c.longitudinal_pct - c0.longitudinal_pct, c.lateral_pct - c0.lateral_pct, c.pedal_pct - c0.pedal_pct;
    Vector6d f;
    f << trim_loads.force_N, trim_loads.moment_N_m;
    f += K * dx;
    for (int k = 0; k < 10; ++k) f += (37.0 + 11.0 * k) * dx(k) * dx(k) * Vector6d::Constant(1.0 + 0.1 * k);
    PerturbationResult r;
    r.loads.force_N = f.head<3>();
    r.loads.moment_N_m = f.tail<3>();
    const aircraft::RigidBodyRates rates = aircraft::rigid_body_rates(body, b, r.loads);
    r.rates << rates.uvw_dot_m_s2, rates.pqr_dot_rad_s2;
    r.frames = 100;
    return r;
  }
};

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(Derivatives, SyntheticLinearModelRecoveredTo1e6) {
  const Synthetic syn;
  const LoadFunction f = [&](int w, const aircraft::RigidBodyState& b, const aircraft::PilotControls& c) {
    return syn(w, b, c);
  };
  const FlightDerivatives d = derivatives_from_loads(syn.body, syn.s0, syn.c0, {}, f);
  const double e_stab = max_abs(d.stability - syn.D), e_ctl = max_abs(d.control - syn.Bc);
  std::printf("synthetic model: max |stability - prescribed| = %.3e, max |control - prescribed| = %.3e (tolerance 1e-6: "
              "central differences of a linear + quadratic function are exact to round-off)\n", e_stab, e_ctl);
  EXPECT_LT(e_stab, 1e-6);
  EXPECT_LT(e_ctl, 1e-6);
  // The unprimed rows: (1/Ixx) dL, (1/Izz) dN of the prescribed loads.
  EXPECT_LT(max_abs(d.unprimed_stability.row(0) - syn.K.row(3).head<6>() / syn.body.mass.Ixx_kg_m2), 1e-6);
  EXPECT_LT(max_abs(d.unprimed_stability.row(1) - syn.K.row(5).head<6>() / syn.body.mass.Izz_kg_m2), 1e-6);
  // The rigid-body part of A by hand at (u, v, w) = (41, 1.5, -2), (p, q, r) = (0.01, 0.03, 0.05):
  // eq 39 u_dot = -(w q - v r) + ...: d/dv = r = 0.05, d/dw = -q = -0.03, d/dq = -w = 2, d/dr = v = 1.5.
  const Matrix6d rb = d.A - syn.D;
  EXPECT_NEAR(rb(0, 1), 0.05, 1e-6);
  EXPECT_NEAR(rb(0, 2), -0.03, 1e-6);
  EXPECT_NEAR(rb(0, 4), 2.0, 1e-6);
  EXPECT_NEAR(rb(0, 5), 1.5, 1e-6);
  // eq 41 w_dot = -(v p - u q) + ...: d/dq = u = 41, d/du = q, d/dp = -v.
  EXPECT_NEAR(rb(2, 4), 41.0, 1e-6);
  EXPECT_NEAR(rb(2, 3), -1.5, 1e-6);
  // eq 40 v_dot = -(u r - w p): d/dr = -u = -41, d/dp = w = -2.
  EXPECT_NEAR(rb(1, 5), -41.0, 1e-6);
  EXPECT_NEAR(rb(1, 3), -2.0, 1e-6);
  // Gravity: X_Theta = -g cos Theta0, Y_Phi = g cos Theta0 cos Phi0, Z_Theta = -g sin Theta0 cos Phi0.
  EXPECT_NEAR(d.A_attitude(0, 1), -kG * std::cos(-0.1), 1e-9);
  EXPECT_NEAR(d.A_attitude(1, 0), kG * std::cos(-0.1) * std::cos(0.2), 1e-9);
  EXPECT_NEAR(d.A_attitude(2, 1), -kG * std::sin(-0.1) * std::cos(0.2), 1e-9);
  // A_check: the accelerations differenced through rigid_body_rates; the kinematic terms are at most bilinear, so
  // central differences are exact for them too.
  const double e_check = max_abs(d.A_check - d.A);
  std::printf("A from the derivatives + the closed-form kinematics against A from the accelerations' own central "
              "differences: max difference %.3e (tolerance 1e-6)\n", e_check);
  EXPECT_LT(e_check, 1e-6);
  // A8's blocks and B8.
  EXPECT_TRUE((d.A8.topLeftCorner<6, 6>() == d.A));
  EXPECT_TRUE((d.B8.topRows<6>() == d.control));
  EXPECT_TRUE((d.B8.bottomRows<2>().array() == 0.0).all());
  EXPECT_EQ(d.A8(6, 3), 1.0);                     // Phi_dot = p + ...
  EXPECT_NEAR(d.A8(7, 4), std::cos(0.2), 1e-15);  // Theta_dot = q cos Phi - r sin Phi
  EXPECT_NEAR(d.A8(7, 5), -std::sin(0.2), 1e-15);
  EXPECT_EQ(d.frames, 2000);
  EXPECT_EQ(d.modes.size() >= 4, true);
}

TEST(Derivatives, RigidBodyJacobianByHandAndByDifferences) {
  const aircraft::RigidBodyModel b = body_model();
  const aircraft::RigidBodyState s = trim_state();
  aircraft::BodyForces loads;
  loads.force_N = {-500.0, 300.0, -21000.0};
  loads.moment_N_m = {120.0, -340.0, 80.0};
  const Eigen::Matrix<double, 6, 8> J = rigid_body_jacobian(b, s);
  const Eigen::Matrix<double, 3, 8> E = euler_kinematics_jacobian(s);
  // Central differences of rigid_body_rates, step 1e-5 in every state (truncation ~h^2 |third derivative|).
  const auto rates = [&](const aircraft::RigidBodyState& x) {
    const aircraft::RigidBodyRates r = aircraft::rigid_body_rates(b, x, loads);
    Eigen::Matrix<double, 9, 1> v;
    v << r.uvw_dot_m_s2, r.pqr_dot_rad_s2, r.euler_dot_rad_s;
    return v;
  };
  const double h = 1e-5;
  double worst = 0.0;
  for (int k = 0; k < 8; ++k) {
    aircraft::RigidBodyState plus = s, minus = s;
    double* p = k < 3 ? &plus.uvw_m_s(k) : k < 6 ? &plus.pqr_rad_s(k - 3) : &plus.euler_rad(k - 6);
    double* m = k < 3 ? &minus.uvw_m_s(k) : k < 6 ? &minus.pqr_rad_s(k - 3) : &minus.euler_rad(k - 6);
    *p += h;
    *m -= h;
    const Eigen::Matrix<double, 9, 1> col = (rates(plus) - rates(minus)) / (2.0 * h);
    worst = std::max(worst, (col.head<6>() - J.col(k)).cwiseAbs().maxCoeff());
    worst = std::max(worst, (col.tail<3>() - E.col(k)).cwiseAbs().maxCoeff());
  }
  std::printf("rigid-body and Euler Jacobians against central differences of rigid_body_rates: max difference %.3e "
              "(tolerance 1e-7: round-off 1e-16 * 40 / 1e-5 and truncation)\n", worst);
  EXPECT_LT(worst, 1e-7);
  // By hand: q_dot = ((Izz - Ixx) r p + Ixz (r^2 - p^2) + M) / Iyy: d/dp = ((Izz - Ixx) r - 2 Ixz p) / Iyy.
  EXPECT_NEAR(J(4, 3), ((4099.0 - 1433.0) * 0.05 - 2.0 * 660.0 * 0.01) / 4973.0, 1e-12);
  // Psi_dot = (q sin Phi + r cos Phi) / cos Theta: d/dr = cos Phi / cos Theta.
  EXPECT_NEAR(E(2, 5), std::cos(0.2) / std::cos(-0.1), 1e-12);
}

TEST(Derivatives, PrimedNormalisationOfARollingMoment) {
  const aircraft::RigidBodyModel b = body_model();
  aircraft::BodyForces f;
  f.moment_N_m = {1000.0, 0.0, 0.0};
  const Vector6d n = normalised_loads(b, f);
  const double D = 1433.0 * 4099.0 - 660.0 * 660.0;
  // Eqs 23, 25 solved: p_dot = (Izz L + Ixz N) / D, r_dot = (Ixz L + Ixx N) / D.
  EXPECT_NEAR(n(3), 4099.0 * 1000.0 / D, 1e-12);
  EXPECT_NEAR(n(5), 660.0 * 1000.0 / D, 1e-12);
  EXPECT_EQ(n(4), 0.0);
}

// A8 = V diag-blocks V^-1 with prescribed eigenvalues and eigenvectors each along one or two states.
TEST(Derivatives, ModesNamedWithClosedFormFrequencyAndDamping) {
  const double V = 40.0;
  // Blocks in "comparable" coordinates (u/V, Theta), (v/V, r/|lambda|): real 2x2 [[s, w], [-w, s]] has s +- i w.
  Matrix8d A = Matrix8d::Zero();
  const auto pair = [&](int i, int j, double s, double w, double scale_i, double scale_j) {
    // x_i = scale_i y_1, x_j = scale_j y_2 with y_dot = [[s, w], [-w, s]] y.
    A(i, i) = s;
    A(j, j) = s;
    A(i, j) = w * scale_i / scale_j;
    A(j, i) = -w * scale_j / scale_i;
  };
  pair(0, 7, -0.05, 0.2, V, 1.0);                          // phugoid in u, Theta
  pair(1, 5, -0.3, 2.0, V, std::hypot(0.3, 2.0));          // Dutch roll in v, r
  A(2, 2) = -0.9;                                          // heave
  A(4, 4) = -3.0;                                          // pitch (q alone)
  A(3, 3) = -10.0;                                         // roll (p alone)
  A(6, 6) = 0.02;                                          // spiral, unstable (Phi alone)
  const std::vector<FlightMode> modes = modes_of(A, V);
  ASSERT_EQ(modes.size(), 6u);
  const auto find = [&](const std::string& name) -> const FlightMode& {
    for (const FlightMode& m : modes)
      if (m.name == name) return m;
    ADD_FAILURE() << "no mode named " << name;
    return modes.front();
  };
  for (const FlightMode& m : modes) std::printf("  %-22s %9.4f %+9.4fi  dominant %s\n", m.name.c_str(), m.eigenvalue.real(), m.eigenvalue.imag(), m.dominant.c_str());
  const FlightMode& ph = find("phugoid");
  EXPECT_NEAR(ph.eigenvalue.real(), -0.05, 1e-12);
  EXPECT_NEAR(ph.eigenvalue.imag(), 0.2, 1e-12);
  EXPECT_NEAR(ph.natural_frequency_rad_s, std::hypot(0.05, 0.2), 1e-12);
  EXPECT_NEAR(ph.damping_ratio, 0.05 / std::hypot(0.05, 0.2), 1e-12);
  EXPECT_NEAR(ph.period_s, 2.0 * M_PI / 0.2, 1e-9);
  EXPECT_NEAR(ph.time_to_half_s, std::log(2.0) / 0.05, 1e-9);
  EXPECT_EQ(ph.time_to_double_s, 0.0);
  const FlightMode& dr = find("Dutch roll");
  EXPECT_NEAR(dr.eigenvalue.imag(), 2.0, 1e-12);
  EXPECT_NEAR(dr.time_to_half_s, std::log(2.0) / 0.3, 1e-9);
  EXPECT_NEAR(find("heave subsidence").eigenvalue.real(), -0.9, 1e-12);
  EXPECT_NEAR(find("pitch subsidence").eigenvalue.real(), -3.0, 1e-12);
  EXPECT_NEAR(find("roll subsidence").eigenvalue.real(), -10.0, 1e-12);
  const FlightMode& sp = find("spiral");
  EXPECT_NEAR(sp.time_to_double_s, std::log(2.0) / 0.02, 1e-9);
  EXPECT_EQ(sp.time_to_half_s, 0.0);
  // Oscillatory first, each group by |lambda|.
  EXPECT_TRUE(modes[0].oscillatory && modes[1].oscillatory && !modes[2].oscillatory);
  EXPECT_LT(std::abs(modes[0].eigenvalue), std::abs(modes[1].eigenvalue));
}

TEST(Derivatives, ThreadsGiveTheSameNumbersAndBadInputIsNamed) {
  const Synthetic syn;
  const LoadFunction f = [&](int w, const aircraft::RigidBodyState& b, const aircraft::PilotControls& c) {
    return syn(w, b, c);
  };
  DerivativeOptions four;
  four.threads = 4;
  const FlightDerivatives a = derivatives_from_loads(syn.body, syn.s0, syn.c0, {}, f);
  const FlightDerivatives b = derivatives_from_loads(syn.body, syn.s0, syn.c0, four, f);
  EXPECT_TRUE((a.A8 == b.A8));
  EXPECT_TRUE((a.B8 == b.B8));
  const auto throws = [&](DerivativeOptions o, aircraft::PilotControls c, const std::string& needle) {
    try {
      derivatives_from_loads(syn.body, syn.s0, c, o, f);
      ADD_FAILURE() << "no InputError for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  DerivativeOptions o;
  o.velocity_step_m_s = 0.0;
  throws(o, syn.c0, "velocity_step_m_s");
  o = {};
  o.rate_step_rad_s = NAN;
  throws(o, syn.c0, "rate_step_rad_s");
  o = {};
  o.threads = 0;
  throws(o, syn.c0, "threads");
  aircraft::PilotControls edge = syn.c0;
  edge.pedal_pct = 99.8;  // + 0.5 % leaves the travel
  throws({}, edge, "pedal perturbation");
  // A diverging perturbation: DivergenceError naming it.
  const LoadFunction diverging = [&](int w, const aircraft::RigidBodyState& body, const aircraft::PilotControls& c) {
    if (body.pqr_rad_s.x() < syn.s0.pqr_rad_s.x()) throw DivergenceError("not finite");
    return syn(w, body, c);
  };
  try {
    derivatives_from_loads(syn.body, syn.s0, syn.c0, {}, diverging);
    ADD_FAILURE() << "no DivergenceError";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("p- perturbation"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rotorsim::analysis
