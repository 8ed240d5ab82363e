// Blade moments at any station (rotor/blade_moments.hpp) against closed forms:
//  - the force-integration form (eq 80 generalised) on a straight, rigidly coned blade with loads written down
//    by hand: uniform force and moment densities (exact polynomial in s), the centrifugal load m Omega^2 r
//    (polynomial in s, midpoint-rule error bound), and at the root station eq 80 itself;
//  - the curvature form (eq 79 generalised) on a uniform cantilever (nearly non-rotating) in its static modal
//    solution q_k = Q_k / (M_k omega_k^2) under a tip load, a uniform load and a tip torque: EI w'' = P (R - s),
//    f (R - s)^2 / 2, GJ theta' = T;
//  - evaluation allocates nothing; a station outside the blade is an InputError naming it.
#include "../blade/blade_test_util.hpp"
#include "alloc_counter.hpp"
#include "rotor_test_support.hpp"

#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/rotor/blade_moments.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::rotor {
namespace {

RotorOptions rigid_options() {
  RotorOptions o;
  o.n_blades = 2;
  o.radius_m = 4.9;
  o.root_offset_m = 0.3;
  o.root_cutout_m = 0.98;
  o.n_elements = 20;
  o.mass_per_length_kg_m = 6.0;
  o.modes_per_dof = {0, 0, 0};
  o.inflow = InflowChoice::PrescribedUniform;
  return o;
}

// 1. Force form on a straight blade coned by beta: element j at (r_j - eR) u, u = (cos beta, 0, sin beta), the
// station point at (s - eR) u. With a = max(s, r_cut) the first loaded radius:
//  (i) uniform f, m per unit span:  M(s) = u x f [(R - s)^2 - (a - s)^2] / 2 + m (R - a)   (exact: a load constant
//      on each element is integrated exactly, also across the straddled element; tolerance 1e-12 of the scale);
//  (ii) centrifugal f = (m' Omega^2 r, 0, 0):  M_y(s) = sin(beta) m' Omega^2 [(R^3 - a^3)/3 - s (R^2 - a^2)/2]
//      (u x x = (0, sin beta, 0)); the element's load is its centre value (midpoint rule) so the sum differs
//      from the integral by at most sum_j w_j^3 g''/24 with g'' = 2 m' Omega^2 sin beta (exact for the quadratic
//      integrand of a whole element) plus, for the straddled part l, l^2/2 m' Omega^2 w_j sin beta: that is
//      the tolerance, computed and printed;
//  (iii) at s = eR the form is eq 80: blade_root_loads (root_loads.hpp) to 1e-12.
TEST(BladeMomentsForceForm, StraightConedBladeMatchesThePolynomialClosedFormsAtAnyStation) {
  const RotorModel rotor(rigid_options());
  const std::vector<double> stations{0.3, 0.6, 2.0, 3.3, 4.5, 4.9};
  const BladeMomentModel bm(rotor, stations);
  const double eR = 0.3, R = 4.9, r_cut = 0.98, beta = 0.05, W = 44.4, mass = 6.0;
  const Eigen::Vector3d u(std::cos(beta), 0.0, std::sin(beta));
  const std::size_t n = rotor.size();
  ElementVectorStore r(n), f_uniform(n), m_uniform(n), f_cf(n), zero(n);
  const Eigen::Vector3d f0(120.0, -35.0, 400.0), m0(-12.0, 5.0, 3.0);
  for (std::size_t p = 0; p < n; ++p) {
    const double rho = rotor.r_m[p % 20];
    const Eigen::Vector3d pos = (rho - eR) * u;
    r.x[p] = pos.x(), r.y[p] = pos.y(), r.z[p] = pos.z();
    f_uniform.x[p] = f0.x(), f_uniform.y[p] = f0.y(), f_uniform.z[p] = f0.z();
    m_uniform.x[p] = m0.x(), m_uniform.y[p] = m0.y(), m_uniform.z[p] = m0.z();
    f_cf.x[p] = mass * W * W * rho;
  }
  std::vector<Eigen::Vector3d> r_s;
  for (int i = 0; i < 2; ++i)
    for (const double s : stations) r_s.push_back((s - eR) * u);
  std::vector<Eigen::Vector3d> got_uniform(r_s.size()), got_cf(r_s.size());
  outboard_moments(bm, r.in(), f_uniform.in(), m_uniform.in(), r_s.data(), got_uniform.data());
  outboard_moments(bm, r.in(), f_cf.in(), zero.in(), r_s.data(), got_cf.data());
  const double scale = f0.norm() * (R - eR) * (R - eR) / 2.0;
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const double s = stations[k], a = std::max(s, r_cut);
    const Eigen::Vector3d expected = u.cross(f0) * ((R - s) * (R - s) - (a - s) * (a - s)) / 2.0 + m0 * (R - a);
    const double err = (got_uniform[k] - expected).norm();
    const double expected_cf = std::sin(beta) * mass * W * W * ((R * R * R - a * a * a) / 3.0 - s * (R * R - a * a) / 2.0);
    double bound = 0.0;
    for (int j = 0; j < 20; ++j) {
      const double w = rotor.width_m[static_cast<std::size_t>(j)], inner = rotor.r_m[static_cast<std::size_t>(j)] - w / 2;
      if (inner >= s) bound += w * w * w * mass * W * W * std::sin(beta) / 12.0;
      else if (inner + w > s) bound += 0.5 * (inner + w - s) * (inner + w - s) * mass * W * W * w * std::sin(beta);
    }
    bound += 1e-12 * std::abs(expected_cf);
    const double err_cf = std::abs(got_cf[k].y() - expected_cf);
    std::printf("force form, coned straight blade, station %.2f m: uniform loads |M - closed form| %.1e N m (tol %.1e); "
                "centrifugal M_y %.2f N m vs %.2f N m, error %.2e N m (midpoint bound %.2e); other components %.1e\n",
                s, err, 1e-12 * scale, got_cf[k].y(), expected_cf, err_cf, bound,
                std::hypot(got_cf[k].x(), got_cf[k].z()));
    EXPECT_LT(err, 1e-12 * scale);
    EXPECT_LE(err_cf, bound);
    EXPECT_LT(std::hypot(got_cf[k].x(), got_cf[k].z()), 1e-12 * std::abs(mass * W * W * R * R));
    // Blade 1 carries the same loads: the same moments.
    EXPECT_EQ(got_uniform[k], got_uniform[k + stations.size()]);
  }
  // (iii) eq 80 at the root.
  std::vector<BladeRootLoads> root(2);
  blade_root_loads(2, 20, rotor.width_m.data(), r.in(), f_uniform.in(), m_uniform.in(), root.data());
  const double err_root = (root[0].moment_Nm - got_uniform[0]).norm();
  std::printf("force form at s = eR against eq 80 (blade_root_loads): difference %.1e N m (tol %.1e)\n", err_root,
              1e-12 * scale);
  EXPECT_LT(err_root, 1e-12 * scale);
}

// 2. Curvature form on a uniform cantilever (span L = 4.5 m from eR = 0.4 m, EI_F 8e3, EI_L 3e5, GJ 6e3),
// Omega = 1e-5 rad/s so the centrifugal stiffening, of relative size m Omega^2 L^4 / EI = 3e-11, is below the
// round-off: its static response to a load
// is the modal sum q_k = Q_k / (M_k omega_k^2), Q_k the load projected on mode k (tip load: P phi_k(R); uniform
// load: f int phi_k dr by 32-point Gauss, exact for these polynomial modes; tip torque T phi_k(R)); the model
// then gives EI w'' and GJ theta' at the stations. Closed forms (the beam's statics):
//   flap tip load P up:     M_y = -EI_F w_F'' = -P (R - s)
//   lag tip load P lagging: M_z = -EI_L w_L'' = -P (R - s)
//   flap uniform f up:      M_y = -f (R - s)^2 / 2
//   tip torque T:           M_x = GJ theta' = T.
// With all 20 modes of the 20 assumed functions the static solution lies in their span (w'' is a polynomial
// of degree <= 2, the basis' integrated Legendre functions hold it), so only the eigen-solution's round-off
// remains: tolerance 1e-8 of the root moment. With the first 6 modes (the rotor's default) the truncation
// error is printed (a tip load converges as k^-2, a distributed load as k^-3: why the force form is the one to
// trust for concentrated loads).
TEST(BladeMomentsCurvatureForm, StaticCantileverUnderTipAndUniformLoadsAndATipTorque) {
  for (const int n_modes : {20, 6}) {
    RotorOptions o = rigid_options();
    o.blade_description = blade::test::uniform_blade(0.4, 4.5, 6.0, 8.0e3, 1e-5, 6.0e3, 0.03);
    o.blade_description->stations.lag_EI_N_m2 = {3.0e5, 3.0e5};
    o.radius_m = 4.9;
    o.root_offset_m = 0.4;
    o.omega_rad_s = 1e-5;
    o.modes_per_dof = {n_modes, n_modes, n_modes};
    const RotorModel rotor(o);
    const std::vector<double> stations{0.4, 1.5, 2.65, 4.0};
    const BladeMomentModel bm(rotor, stations);
    const blade::BladeModes modes = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, n_modes);
    const double R = 4.9, P = 1000.0, f = 250.0, T = 80.0;
    const math::GaussLegendreRule g = math::gauss_legendre(32, 0.4, R);
    for (int load = 0; load < 4; ++load) {
      ModalState st = make_modal_state(rotor.modal);
      const blade::Dof dof = load == 1 ? blade::Dof::Lag : load == 3 ? blade::Dof::Torsion : blade::Dof::Flap;
      const blade::ModeSet& set = modes[dof];
      const int first = rotor.modal.first[static_cast<std::size_t>(dof)];
      for (int k = 0; k < n_modes; ++k) {
        double Q = 0.0;
        if (load == 2)
          for (int q = 0; q < 32; ++q) Q += g.weights(q) * f * set.sample(k, g.nodes(q)).value;
        else
          Q = (load == 3 ? T : P) * set.sample(k, R).value;
        const blade::Mode& mode = set.mode(k);
        st.q(first + k, 0) = Q / (mode.generalised_mass * mode.frequency_rad_s * mode.frequency_rad_s);
      }
      BladeMoments out(bm);
      blade_moments_from_curvature(bm, st, out);
      const char* name[] = {"flap tip load", "lag tip load", "flap uniform load", "tip torque"};
      const double root_scale = load == 3 ? T : load == 2 ? f * 4.5 * 4.5 / 2 : P * 4.5;
      double worst = 0.0;
      for (std::size_t k = 0; k < stations.size(); ++k) {
        const double s = stations[k];
        const Eigen::Vector3d M = out.curvature_A[k];
        Eigen::Vector3d expected = Eigen::Vector3d::Zero();
        if (load == 0) expected.y() = -P * (R - s);
        if (load == 1) expected.z() = -P * (R - s);
        if (load == 2) expected.y() = -f * (R - s) * (R - s) / 2.0;
        if (load == 3) expected.x() = T;
        worst = std::max(worst, (M - expected).norm() / root_scale);
        if (k == 0)
          std::printf("curvature form, uniform cantilever, %d modes, %s: root moment (%.3f, %.3f, %.3f) N m, closed form "
                      "(%.3f, %.3f, %.3f)\n",
                      n_modes, name[load], M.x(), M.y(), M.z(), expected.x(), expected.y(), expected.z());
      }
      std::printf("  %s, %d modes: largest error over the stations %.2e of the root moment (%s)\n", name[load], n_modes,
                  worst, n_modes == 20 ? "tol 1e-8" : "modal truncation, reported");
      if (n_modes == 20) {
        EXPECT_LT(worst, 1e-8);
      }
      // Blade 1 has no load: no moment.
      EXPECT_EQ(out.curvature_A[stations.size()].norm(), 0.0);
    }
  }
}

// 2a'. The structural damping's moment in the curvature form (blade_moments.hpp (a)): per mode, the moment at a station
// of the mode's inertia load per unit q'' outboard of it, against an independent 32-point Gauss-Legendre integral of
// the solved modes, int_s^R (r - s) m phi_k dr (flap, lag) and -int_s^R I_theta phi_k dr (torsion), on a uniform blade
// rooted at 0.4 m whose cut-out (0.98 m) holds inertia-only points; at the root against RotorModel::
// root_moment_per_qddot (rotor_setup's own sum). Tolerance 1 % of the integral of |m (r - eR) phi_k| (|I_theta phi_k|)
// for modes 1-3: the rotor's midpoint rule over 20 elements and 4 root points against the exact integral. And the
// sign: the damping is internal and resists the rate of bending, so a flap rate up adds to the bending moment as an
// upward deflection does (positive flap bending at the root: a faster bend needs a larger root moment).
TEST(BladeMomentsCurvatureForm, StructuralDampingMomentIsTheModesInertiaLoadOutboardOfTheStation) {
  RotorOptions o = rigid_options();
  o.blade_description = blade::test::uniform_blade(0.4, 4.5, 6.0, 8.0e3, 44.4, 6.0e3, 0.03);
  o.blade_description->stations.lag_EI_N_m2 = {3.0e5, 3.0e5};
  o.root_offset_m = 0.4;
  o.omega_rad_s = 44.4;
  o.modes_per_dof = {3, 3, 3};
  const RotorModel rotor(o);
  const std::vector<double> stations{0.4, 1.5, 2.65, 4.0, 4.9};
  const BladeMomentModel bm(rotor, stations);
  const blade::BladeModes modes = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, 3);
  const double R = 4.9, m = 6.0, I_theta = 0.03;
  double worst = 0.0, worst_root = 0.0;
  for (const blade::Dof dof : {blade::Dof::Flap, blade::Dof::Lag, blade::Dof::Torsion}) {
    const int d = static_cast<int>(dof);
    for (int k = 0; k < 3; ++k) {
      const int mode = rotor.modal.first[static_cast<std::size_t>(d)] + k;
      const auto integral = [&](double s, bool gross) {
        const math::GaussLegendreRule g = math::gauss_legendre(32, s, R);
        double v = 0.0;
        for (int q = 0; q < 32; ++q) {
          const double phi = modes[dof].sample(k, g.nodes(q)).value;
          const double f = dof == blade::Dof::Torsion ? -I_theta * phi : (g.nodes(q) - s) * m * phi;
          v += g.weights(q) * (gross ? std::abs(f) : f);
        }
        return v;
      };
      const auto exact = [&](double s) { return integral(s, false); };
      // The scale: the integral of |integrand| from the root (a higher mode's signed root value nearly cancels).
      const double root = integral(0.4, true);
      for (std::size_t j = 0; j < stations.size(); ++j) {
        const double got = bm.damping_moment_per_qddot(static_cast<Eigen::Index>(j), mode);
        worst = std::max(worst, std::abs(got - exact(stations[j])) / std::abs(root));
      }
      worst_root = std::max(worst_root, std::abs(bm.damping_moment_per_qddot(0, mode) - rotor.root_moment_per_qddot(mode)) /
                                            std::abs(root));
    }
  }
  std::printf("structural damping moment per unit q'', uniform blade, flap/lag/torsion modes 1-3 at 5 stations: largest "
              "error against the Gauss-Legendre integral %.2e of the integral of |m (r - eR) phi| (tol 1e-2); at the root against "
              "RotorModel::root_moment_per_qddot %.2e (tol 1e-9)\n", worst, worst_root);
  EXPECT_LT(worst, 1e-2);
  EXPECT_LT(worst_root, 1e-9);

  ModalState st = make_modal_state(rotor.modal);
  st.q_dot(rotor.modal.first[0], 0) = 0.5;  // flap mode 1 moving up, m/s at the tip
  BladeMoments out(bm);
  blade_moments_from_curvature(bm, st, out);
  const ModalParameters& p = rotor.modal.modes[static_cast<std::size_t>(rotor.modal.first[0])];
  const double expected = -2.0 * p.damping_ratio * p.omega_rad_s * 0.5 * bm.damping_moment_per_qddot(0, rotor.modal.first[0]);
  std::printf("flap mode 1 at 0.5 m/s: root flap bending from the damping %.3f N m (expected %.3f N m, > 0)\n",
              flap_bending_N_m(out.structural_damping_A[0]), flap_bending_N_m(Eigen::Vector3d(0, expected, 0)));
  EXPECT_GT(flap_bending_N_m(out.structural_damping_A[0]), 0.0);
  EXPECT_DOUBLE_EQ(out.structural_damping_A[0].y(), expected);
  EXPECT_EQ(out.curvature_A[0], out.structural_damping_A[0]);  // q = 0: no elastic moment
  EXPECT_EQ(out.structural_damping_A[stations.size()].norm(), 0.0);  // blade 1 at rest
}

// 2b. The force form on the deflected elastic blade at an outboard station, against a plain sum written here from
// eq 80's definition: station s at the inner edge of element 10 (no straddled element), the station point on the
// deflected elastic axis from the input modes (blade::ModalAnalysis, sampled here at s) by eq 60's geometry in C_i,
// (L cos(beta) cos(zeta), -w_L, w_F) with sin(beta) = w_F / L, sin(zeta) = w_L / L, turned to A_i; then
// M = sum over j >= 10 of w_j ((r_p - r_s) x df + dm) from the workspace arrays. Bo105 elastic, mu 0.3 with cyclic
// (so C_i differs from A_i and the blade is deflected in flap and lag), after 0.3 s. Same arithmetic in another
// order: tolerance 1e-11 of sum w |r_p - r_s| |df|.
TEST(BladeMomentsForceForm, OutboardStationOnTheDeflectedBladeMatchesAPlainSum) {
  const RotorOptions o = test::bo105_elastic_options();
  const RotorModel rotor(o);
  RotorState st = make_rotor_state(rotor);
  RotorWorkspace ws(rotor);
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  in.theta1c_rad = math::deg_to_rad(2.0);
  in.theta1s_rad = math::deg_to_rad(-5.0);
  in.wind_body_m_s = test::tunnel_wind_body_m_s(o, 0.3, math::deg_to_rad(-5.0));
  const double s = rotor.r_m[10] - 0.5 * rotor.width_m[10];
  const BladeMomentModel bm(rotor, {s});
  BladeMomentWorkspace bw(bm);
  BladeMoments out(bm);
  ModalState before = st.modal;
  for (int n = 0; n < 150; ++n) {
    before = st.modal;
    rotor_step(rotor, in, o.dt_s, st, ws);
  }
  blade_moments_from_loads(bm, ws, before, bw, out);
  const blade::BladeModes modes = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, 6);
  double worst = 0.0, scale = 0.0, lag_deflection = 0.0;
  for (int i = 0; i < o.n_blades; ++i) {
    double wF = 0.0, wL = 0.0;
    for (int k = 0; k < 6; ++k) {
      wF += modes[blade::Dof::Flap].sample(k, s).value * before.q(rotor.modal.first[0] + k, i);
      wL += modes[blade::Dof::Lag].sample(k, s).value * before.q(rotor.modal.first[1] + k, i);
    }
    lag_deflection = std::max(lag_deflection, std::abs(wL));
    const double L = s - o.root_offset_m, sb = wF / L, sz = wL / L;
    const Eigen::Vector3d r_s_C(L * std::sqrt(1.0 - sb * sb) * std::sqrt(1.0 - sz * sz), -wL, wF);
    const Eigen::Matrix3d R_C_from_A = ws.frames[static_cast<std::size_t>(i)].R_C_from_O *
                                       ws.R_A_from_O[static_cast<std::size_t>(i)].transpose();
    const Eigen::Vector3d r_s = R_C_from_A.transpose() * r_s_C;
    Eigen::Vector3d M = Eigen::Vector3d::Zero();
    double g = 0.0;
    for (int j = 10; j < o.n_elements; ++j) {
      const std::size_t p = static_cast<std::size_t>(i * o.n_elements + j);
      const Eigen::Vector3d r(ws.r_p_A.x[p], ws.r_p_A.y[p], ws.r_p_A.z[p]);
      const Eigen::Vector3d f(ws.df_A.x[p], ws.df_A.y[p], ws.df_A.z[p]), mm(ws.dm_A.x[p], ws.dm_A.y[p], ws.dm_A.z[p]);
      const double w = rotor.width_m[static_cast<std::size_t>(j)];
      M += w * ((r - r_s).cross(f) + mm);
      g += w * (r - r_s).norm() * f.norm();
    }
    worst = std::max(worst, (out.loads_A[static_cast<std::size_t>(i)] - M).norm());
    scale = std::max(scale, g);
  }
  std::printf("force form at %.3f m on the deflected Bo105 blade (mu 0.3, cyclic; lag deflection there up to %.1f mm) "
              "against the plain sum: largest difference %.1e N m of a gross %.0f N m (tol 1e-11 relative)\n",
              s, 1e3 * lag_deflection, worst, scale);
  EXPECT_LT(worst, 1e-11 * scale);
  EXPECT_GT(lag_deflection, 1e-4);  // the case exercises the lag deflection of the station point
}

// 3. Evaluation allocates nothing (Bo105 elastic rotor after 20 frames); bad stations name themselves.
TEST(BladeMomentsContract, EvaluationAllocatesNothingAndBadStationsAreInputErrors) {
  const RotorOptions o = test::bo105_elastic_options();
  const RotorModel rotor(o);
  RotorState st = make_rotor_state(rotor);
  RotorWorkspace ws(rotor);
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  const BladeMomentModel bm(rotor, {o.root_offset_m, 1.5, 3.0, 4.5});
  BladeMomentWorkspace bw(bm);
  BladeMoments out(bm);
  ModalState before = st.modal;
  for (int n = 0; n < 20; ++n) {
    before = st.modal;
    rotor_step(rotor, in, o.dt_s, st, ws);
  }
  std::size_t allocations = 0;
  {
    rotorsim::test::AllocationCounter c;
    blade_moments_from_curvature(bm, before, out);
    blade_moments_from_loads(bm, ws, before, bw, out);
    allocations = c.count();
  }
  std::printf("blade moments: %zu allocations in one evaluation of both forms (expected 0); root flap moment "
              "curvature %.1f N m, loads + modal terms %.1f N m\n",
              allocations, flap_bending_N_m(out.curvature_A[0]), flap_bending_N_m(out.integrated_A(0, 0)));
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(out.curvature_A[0].allFinite() && out.integrated_A(0, 0).allFinite());
  try {
    const BladeMomentModel bad(rotor, {1.0, 5.5});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    std::printf("station outside the blade: \"%s\"\n", e.what());
    EXPECT_NE(std::string(e.what()).find("station 1"), std::string::npos);
  }
  EXPECT_THROW(BladeMomentModel(rotor, {0.1}), InputError);
}

}  // namespace
}  // namespace rotorsim::rotor
