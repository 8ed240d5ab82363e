// The frame path of rotor_step (stages 2-4 written over the elements of a blade at once for speed) against
// the element-by-element formulation it replaced: element_kinematics per element and the per-element Eigen
// expressions of stage 4 (rotor_model.hpp), written out here. Not validation (element_kinematics has its
// hand cases and second method in the kinematics tests): what this holds is that the restructured step is
// the same arithmetic, BIT FOR BIT, for every per-element output the later stages and the caller read
// (the relative air velocity in b, the section's acceleration and pitch rates, R_b_from_A, the positions
// in A_i and O), with a non-zero fuselage-induced velocity, body rates and accelerations, cyclic pitch,
// elastic deflections and rates, both rotation directions and an odd element count.
#include "bo105_rotor.hpp"
#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

namespace rotorsim::rotor {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

RotorOptions options(Rotation rotation, int n_elements) {
  RotorOptions o;
  test::use_bo105_blade(o);
  o.n_elements = n_elements;
  o.modes_per_dof = {6, 6, 6};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = {aero::LbMode::Full, true};
  o.peters_he.max_harmonic = 4;  // 33 states
  o.peters_he.max_power = 8;
  o.hub.rotation = rotation;
  o.hub.shaft_tilt_forward_rad = 0.05;
  o.hub.hub_position_body_m = {-0.1, 0.02, -1.4};
  o.precone_rad = 0.04;
  return o;
}

TEST(RotorFramePath, StagesTwoToFourEqualTheElementByElementFormulationBitForBit) {
  int compared = 0, differ = 0;
  for (const Rotation rot : {Rotation::CounterClockwiseFromAbove, Rotation::ClockwiseFromAbove})
    for (const int ne : {20, 7}) {
      const RotorOptions o = options(rot, ne);
      const RotorModel m(o);
      RotorState st = make_rotor_state(m);
      RotorWorkspace ws(m);
      RotorInputs in;
      in.theta0_rad = math::deg_to_rad(8.0);
      in.theta1c_rad = math::deg_to_rad(1.5);
      in.theta1s_rad = math::deg_to_rad(-3.0);
      in.wind_body_m_s = {-40.0, 3.0, 2.0};
      in.body.pqr_body_rad_s = {0.2, -0.1, 0.05};
      in.body.pqr_dot_body_rad_s2 = {0.5, 0.3, -0.2};
      in.body.uvw_body_m_s = {1.0, -0.5, 0.3};
      in.body.uvw_dot_body_m_s2 = {0.4, 0.2, -1.0};
      std::mt19937_64 g(42);
      std::uniform_real_distribution<double> u(-3.0, 3.0);
      for (int n = 0; n < 150; ++n) {  // blades deflected and moving
        for (std::size_t p = 0; p < m.size(); ++p) {
          ws.fuselage_induced_body_m_s.x[p] = u(g);
          ws.fuselage_induced_body_m_s.y[p] = u(g);
          ws.fuselage_induced_body_m_s.z[p] = u(g);
        }
        const RotorState before = st;
        rotor_step(m, in, o.dt_s, st, ws);
        if (n % 30 != 29) continue;
        // The element-by-element formulation (rotor_step before the speed-up of issue 14).
        const double WR = o.omega_rad_s * o.radius_m;
        const Eigen::Vector3d wind_O = m.hub.R_O_from_body * in.wind_body_m_s;
        for (int i = 0; i < m.n_blades(); ++i) {
          const BladeFrame& f = ws.frames[static_cast<std::size_t>(i)];
          const Eigen::Vector3d lambda_dir_C = -WR * f.R_C_from_O.col(2);
          const Eigen::Vector3d wind_C = f.R_C_from_O * wind_O;
          const Eigen::Matrix3d R_C_from_body = f.R_C_from_O * m.hub.R_O_from_body;
          for (int j = 0; j < ne; ++j) {
            const std::size_t p = static_cast<std::size_t>(i * ne + j);
            ElementDeflection d;
            const blade::ShapeTable* t[3] = {&m.flap, &m.lag, &m.torsion};
            double* w[3] = {&d.w_flap_m, &d.w_lag_m, &d.theta_torsion_rad};
            double* wd[3] = {&d.w_flap_dot_m_s, &d.w_lag_dot_m_s, &d.theta_torsion_dot_rad_s};
            for (int dof = 0; dof < 3; ++dof)
              for (int k = 0; k < m.modal.count[dof]; ++k) {
                *w[dof] += t[dof]->value(j, k) * before.modal.q(m.modal.first[dof] + k, i);
                *wd[dof] += t[dof]->value(j, k) * before.modal.q_dot(m.modal.first[dof] + k, i);
              }
            ElementKinematics k;
            element_kinematics(f, m.stations[static_cast<std::size_t>(j)], d, k);
            const double lambda = ws.lambda_elements(j, i);
            const Eigen::Vector3d fus(ws.fuselage_induced_body_m_s.x[p], ws.fuselage_induced_body_m_s.y[p],
                                      ws.fuselage_induced_body_m_s.z[p]);
            const Eigen::Vector3d air_C = wind_C + R_C_from_body * fus + lambda * lambda_dir_C;
            const Eigen::Vector3d u_b = k.R_b_from_C * air_C - k.v_p_b_m_s;
            const Eigen::Matrix3d RbA = k.R_b_from_C;  // the loads' root frame is C_i (rotor_step.cpp stage 1)
            const Eigen::Vector3d r_A = k.r_p_C_m;
            const Eigen::Vector3d r_O = r_p_O_m(f, k);
            const double ref[] = {u_b.x(), u_b.y(), u_b.z(), k.a_p_b_m_s2.x(), k.a_p_b_m_s2.y(), k.a_p_b_m_s2.z(),
                                  k.omega_b_b_rad_s.x(), k.alpha_b_b_rad_s2.x(), r_A.x(), r_A.y(), r_A.z(),
                                  r_O.x(), r_O.y(), r_O.z()};
            const double got[] = {ws.u_air_b.x[p], ws.u_air_b.y[p], ws.u_air_b.z[p], ws.a_p_b.x[p], ws.a_p_b.y[p],
                                  ws.a_p_b.z[p], ws.pitch_rate_rad_s[p], ws.theta_ddot_rad_s2[p], ws.r_p_A.x[p],
                                  ws.r_p_A.y[p], ws.r_p_A.z[p], ws.r_p_O_m.x[p], ws.r_p_O_m.y[p], ws.r_p_O_m.z[p]};
            const char* names[] = {"u_x", "u_y", "u_z", "a_x", "a_y", "a_z", "pitch rate", "pitch accel",
                                   "r_A_x", "r_A_y", "r_A_z", "r_O_x", "r_O_y", "r_O_z"};
            for (int q = 0; q < 14; ++q) {
              ++compared;
              if (!same_bits(ref[q], got[q])) {
                ++differ;
                ADD_FAILURE() << names[q] << " blade " << i << " element " << j << ": step " << got[q] << ", reference "
                              << ref[q];
              }
            }
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) {
                ++compared;
                if (!same_bits(RbA(r, c), ws.R_b_from_A[p](r, c))) {
                  ++differ;
                  ADD_FAILURE() << "R_b_from_A(" << r << "," << c << ") blade " << i << " element " << j;
                }
              }
          }
        }
      }
    }
  std::printf("rotor frame path (stages 2-4) vs the element-by-element formulation: %d outputs compared, %d differ "
              "in any bit (tol: 0)\n",
              compared, differ);
  EXPECT_EQ(differ, 0);
}

}  // namespace
}  // namespace rotorsim::rotor
