// Issue 14's rotor validation items on the assembled elastic rotor (label validation; each test prints what it
// compared, the error and the tolerance):
//  1. eq 79 vs eq 80: the root flap and lag moments from the modal curvatures against the integrated loads,
//     Bo105 elastic, hover and mu = 0.3.
#include "rotor_test_support.hpp"

#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/blade_moments.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim::rotor {
namespace {

using math::deg_to_rad;

struct MomentComparison {
  double amplitude[2] = {0.0, 0.0};       // max |M| over the revolution and the blades: flap, lag (integrated, complete)
  double range[2] = {0.0, 0.0};           // peak-to-peak of blade 0
  double err_complete[2] = {0.0, 0.0};    // max |curvature - (loads + modal terms)|
  double err_step_loads[2] = {0.0, 0.0};  // max |curvature - loads as the step has them| (eq 80 of the hub loads)
  double err_mid[2] = {0.0, 0.0}, amp_mid[2] = {0.0, 0.0};  // the same at mid-span (complete form)
  double err_torsion = 0.0, amp_torsion = 0.0;
};

// Runs `settle_s`, then compares over one revolution, every frame, every blade.
MomentComparison compare_root_moments(const RotorOptions& o, const RotorInputs& in, double settle_s) {
  const RotorModel rotor(o);
  RotorState st = make_rotor_state(rotor);
  RotorWorkspace ws(rotor);
  const double mid = 0.5 * (o.root_offset_m + o.radius_m);
  const BladeMomentModel bm(rotor, {o.root_offset_m, mid});
  BladeMomentWorkspace bw(bm);
  BladeMoments out(bm);
  ModalState before = st.modal;
  for (int n = 0; n < static_cast<int>(std::lround(settle_s / o.dt_s)); ++n) rotor_step(rotor, in, o.dt_s, st, ws);
  MomentComparison c;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int n = 0; n < test::frames_per_revolution(o); ++n) {
    before = st.modal;
    rotor_step(rotor, in, o.dt_s, st, ws);
    blade_moments_from_curvature(bm, before, out);
    blade_moments_from_loads(bm, ws, before, bw, out);
    for (int i = 0; i < o.n_blades; ++i) {
      const std::size_t root = static_cast<std::size_t>(2 * i), half = root + 1;
      const Eigen::Vector3d a = out.curvature_A[root], b = out.integrated_A(i, 0), step = out.loads_A[root];
      const double ca[2] = {flap_bending_N_m(a), lag_bending_N_m(a)}, cb[2] = {flap_bending_N_m(b), lag_bending_N_m(b)};
      const double cs[2] = {flap_bending_N_m(step), lag_bending_N_m(step)};
      const Eigen::Vector3d am = out.curvature_A[half], bmid = out.integrated_A(i, 1);
      const double ma[2] = {flap_bending_N_m(am), lag_bending_N_m(am)}, mb[2] = {flap_bending_N_m(bmid), lag_bending_N_m(bmid)};
      for (int d = 0; d < 2; ++d) {
        c.amplitude[d] = std::max(c.amplitude[d], std::abs(cb[d]));
        c.err_complete[d] = std::max(c.err_complete[d], std::abs(ca[d] - cb[d]));
        c.err_step_loads[d] = std::max(c.err_step_loads[d], std::abs(ca[d] - cs[d]));
        c.amp_mid[d] = std::max(c.amp_mid[d], std::abs(mb[d]));
        c.err_mid[d] = std::max(c.err_mid[d], std::abs(ma[d] - mb[d]));
        if (i == 0) lo[d] = std::min(lo[d], cb[d]), hi[d] = std::max(hi[d], cb[d]);
      }
      c.amp_torsion = std::max(c.amp_torsion, std::abs(torsion_N_m(b)));
      c.err_torsion = std::max(c.err_torsion, std::abs(torsion_N_m(a) - torsion_N_m(b)));
    }
  }
  for (int d = 0; d < 2; ++d) c.range[d] = hi[d] - lo[d];
  return c;
}

// 1. eq 79 (curvature) vs eq 80 (integrated loads) at the blade root, Bo105 elastic (6 modes per DOF, full L-B,
// Peters-He 33 states), after 3 s (21 revolutions) of settling, over the next revolution at every frame and
// blade. The integrated form is complete: the step's element loads (aero + D'Alembert of the rigid and
// kinematic accelerations) plus the modal terms the step keeps outside them (blade_moments.hpp: the elastic
// acceleration's D'Alembert load and the elastic twist's propeller moment). "Load amplitude" = the largest
// |M| over the revolution and the blades (in hover the moments are steady, so a peak-to-peak range cannot scale
// a tolerance; the range is printed too). Tolerance: the 1 % of that amplitude. Also printed, not
// asserted: the error of the step's loads alone (what the hub loads integrate, eq 80 in rotor_step), the same
// comparison at mid-span, and torsion (the uncoupled torsion modes do not see the arm moments of the bent
// blade that the force form holds).
TEST(RotorValidationEq79Eq80, RootFlapAndLagMomentsFromCurvatureMatchTheIntegratedLoadsInHoverAndAtMu03) {
  struct Case {
    const char* name;
    double mu, alpha_s_deg, theta0_deg, theta1c_deg, theta1s_deg;
  };
  for (const Case k : {Case{"hover", 0.0, 0.0, 8.0, 0.0, 0.0}, Case{"mu = 0.3", 0.3, -5.0, 8.0, 1.5, -5.0}}) {
    const RotorOptions o = test::bo105_elastic_options();
    RotorInputs in;
    in.theta0_rad = deg_to_rad(k.theta0_deg);
    in.theta1c_rad = deg_to_rad(k.theta1c_deg);
    in.theta1s_rad = deg_to_rad(k.theta1s_deg);
    in.wind_body_m_s = test::tunnel_wind_body_m_s(o, k.mu, deg_to_rad(k.alpha_s_deg));
    const MomentComparison c = compare_root_moments(o, in, 3.0);
    const char* dof[] = {"flap", "lag"};
    for (int d = 0; d < 2; ++d) {
      std::printf("eq 79 vs eq 80, Bo105 elastic, %s (alpha_s %.1f deg, theta0 %.1f, 1c %.1f, 1s %.1f deg): root %s "
                  "moment amplitude %.1f N m (range %.1f); |curvature - integrated| max %.1f N m = %.2f %% (tol 1 %%); "
                  "step's loads alone (hub eq 80): %.1f N m = %.2f %%; mid-span %.2f %% of %.1f N m\n",
                  k.name, k.alpha_s_deg, k.theta0_deg, k.theta1c_deg, k.theta1s_deg, dof[d], c.amplitude[d], c.range[d],
                  c.err_complete[d], 100.0 * c.err_complete[d] / c.amplitude[d], c.err_step_loads[d],
                  100.0 * c.err_step_loads[d] / c.amplitude[d], 100.0 * c.err_mid[d] / c.amp_mid[d], c.amp_mid[d]);
      EXPECT_LT(c.err_complete[d], 1e-2 * c.amplitude[d]) << k.name << " " << dof[d];
    }
    std::printf("  torsion at the root (reported): amplitude %.1f N m, |GJ theta' - integrated| max %.1f N m\n",
                c.amp_torsion, c.err_torsion);
  }
}

}  // namespace
}  // namespace rotorsim::rotor
