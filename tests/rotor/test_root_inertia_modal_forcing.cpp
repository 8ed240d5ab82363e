// The blade inside the aerodynamic cut-out in the modal forcing (rotor/root_inertia.hpp), on the Bo105 elastic blade
// (config/blades/bo105.yaml [E]): the generalised force of each flap mode under a heave acceleration a of the hub,
// Q_k = -a cos(precone) integral_eR^R m phi_k dr (the mode's participation), against that integral by a 20000-point
// rule on the blade's own mass table and modes. Without the inertia-only points the step leaves out the segment
// inside the cut-out, where the higher modes have much of their mass-weighted shape.
#include "rotor_test_support.hpp"

#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::rotor {
namespace {

// Linear in a blade table, clamped at its ends (how the rotor reads the mass table).
double table_at(const std::vector<double>& r, const std::vector<double>& v, double x) {
  if (x <= r.front()) return v.front();
  for (std::size_t i = 1; i < r.size(); ++i)
    if (x <= r[i]) return v[i - 1] + (v[i] - v[i - 1]) * (x - r[i - 1]) / (r[i] - r[i - 1]);
  return v.back();
}

TEST(RootInertia, FlapModesParticipationInAHubHeaveIncludesTheSegment) {
  const double a_up = 10.0;  // m/s^2 up the shaft (body z is down)
  std::array<double, 6> worst_with{}, worst_without{};
  for (const int points : {4, 0}) {
    RotorOptions o = test::bo105_elastic_options();
    o.density_kg_m3 = 1e-9;
    o.inflow = InflowChoice::PrescribedUniform;
    o.prescribed_inflow_ratio = 0.0;
    o.root_inertia_points = points;
    const RotorModel m(o);
    auto Q_after_one_step = [&](double a_body_z) {
      RotorState st = make_rotor_state(m);
      RotorWorkspace ws(m);
      RotorInputs in;
      in.body.uvw_dot_body_m_s2 = Eigen::Vector3d(0.0, 0.0, a_body_z);
      rotor_step(m, in, o.dt_s, st, ws);
      return Eigen::MatrixXd(ws.Q);
    };
    const Eigen::MatrixXd dQ = Q_after_one_step(-a_up) - Q_after_one_step(0.0);
    const blade::BladeModes modes = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, 6);
    constexpr int N = 20000;
    std::vector<double> r(N);
    for (int i = 0; i < N; ++i) r[static_cast<std::size_t>(i)] = o.root_offset_m + (i + 0.5) * (o.radius_m - o.root_offset_m) / N;
    const blade::ShapeTable shapes = modes[blade::Dof::Flap].sample(r);
    const blade::BladeStations& t = o.blade_description->stations;
    for (int k = 0; k < 6; ++k) {
      double I = 0.0;
      for (int i = 0; i < N; ++i)
        I += table_at(t.r_m, t.mass_kg_per_m, r[static_cast<std::size_t>(i)]) * shapes.value(i, k) * (o.radius_m - o.root_offset_m) / N;
      const double expected = -a_up * std::cos(o.precone_rad) * I;
      const double rel = std::abs(dQ(k, 0) - expected) / std::abs(expected);
      (points > 0 ? worst_with : worst_without)[static_cast<std::size_t>(k)] = rel;
      std::printf("flap mode %d, %d inertia points: Q %.4f N, -a cos(precone) int m phi dr %.4f N, error %.2f %%%s\n", k + 1,
                  points, dQ(k, 0), expected, 100.0 * rel,
                  points > 0 ? (k < 3 ? " (tol 2 %)" : " (tol 5 %: 20 elements' midpoint rule on a mode of k half-waves)") : "");
    }
  }
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_LT(worst_with[k], k < 3 ? 0.02 : 0.05) << "mode " << k + 1;
    if (k >= 2) {  // the segment is what was missing
      EXPECT_GT(worst_without[k], 2.0 * worst_with[k]) << "mode " << k + 1;
    }
  }
}

}  // namespace
}  // namespace rotorsim::rotor
