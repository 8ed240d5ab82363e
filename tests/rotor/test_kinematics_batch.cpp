// The blade-at-once kinematics of the frame path (blade_element_kinematics, element_kinematics.hpp) against
// the element-by-element reference element_kinematics, which the hand cases and the numerically
// differentiated second method of tests/rotor check: every output the frame path uses must be the SAME BITS
// (the batch is the reference's arithmetic rearranged over arrays, no operation reordered), for odd and even
// element counts (the vector loop's tail), random flight states, cyclic rates, sweep, large deflections and
// deflection rates, and zero deflection (signed zeros). Also: no allocation.
#include "alloc_counter.hpp"
#include "rotorsim/rotor/element_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace rotorsim::rotor {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Case {
  BladeFrame frame;
  std::vector<ElementStation> stations;
  std::vector<double> wF, wFd, wL, wLd, th, thd;
};

Case random_case(std::mt19937_64& g, int n, bool zero_deflection) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  HubGeometry hg;
  hg.hub_position_body_m = {0.3 * u(g), 0.1 * u(g), -1.5 + 0.2 * u(g)};
  hg.shaft_tilt_forward_rad = 0.05 * u(g);
  hg.rotation = u(g) > 0.0 ? Rotation::CounterClockwiseFromAbove : Rotation::ClockwiseFromAbove;
  BodyMotion b;
  b.uvw_body_m_s = {60.0 * u(g), 5.0 * u(g), 5.0 * u(g)};
  b.pqr_body_rad_s = {0.5 * u(g), 0.5 * u(g), 0.5 * u(g)};
  b.uvw_dot_body_m_s2 = {3.0 * u(g), 3.0 * u(g), 3.0 * u(g)};
  b.pqr_dot_body_rad_s2 = {u(g), u(g), u(g)};
  const BladeRootModel root = make_blade_root_model({0.2 + 0.1 * u(g), 0.04 * u(g), 0.02 * u(g)});
  BladeRootState s;
  s.psi_rad = 3.0 * (u(g) + 1.0);
  s.omega_rad_s = 44.4 + 2.0 * u(g);
  s.omega_dot_rad_s2 = u(g);
  s.theta0_rad = 0.15 + 0.1 * u(g);
  s.theta_c_rad = 0.1 * u(g);
  s.theta_c_dot_rad_s = 5.0 * u(g);
  s.theta_c_ddot_rad_s2 = 200.0 * u(g);
  Case c;
  c.frame = blade_frame(hub_motion(make_hub_model(hg), b), root, s);
  for (int j = 0; j < n; ++j) {
    const double r = 1.0 + 3.9 * (j + 0.5) / n;
    c.stations.push_back(make_element_station(r, root.root_offset_m, 0.1 * u(g), 0.14 * u(g)));
    const double span = c.stations.back().span_from_root_m;
    const double k = zero_deflection ? 0.0 : 1.0;
    c.wF.push_back(k * 0.3 * span * u(g));  // up to 17 deg equivalent flap
    c.wFd.push_back(k * 5.0 * u(g));
    c.wL.push_back(k * 0.2 * span * u(g));
    c.wLd.push_back(k * 3.0 * u(g));
    c.th.push_back(k * 0.1 * u(g));
    c.thd.push_back(k * 10.0 * u(g));
  }
  return c;
}

struct Out {
  std::vector<double> cols;
  BladeKinematicsArrays a;
  explicit Out(int n) : cols(static_cast<std::size_t>(20 * n), 0.0) {
    auto p = [&](int k) { return cols.data() + k * n; };
    a = {{p(0), p(1), p(2)}, {p(3), p(4), p(5)}, {p(6), p(7), p(8)}, p(9), p(10),
         {p(11), p(12), p(13), p(14), p(15), p(16), p(17), p(18), p(19)}};
  }
};

TEST(BladeKinematicsBatch, EveryOutputIsTheElementReferenceBitForBit) {
  std::mt19937_64 g(20261217);
  int checked = 0, mismatched = 0;
  for (int n : {1, 2, 7, 20, 21}) {
    for (int trial = 0; trial < 40; ++trial) {
      const Case c = random_case(g, n, trial % 10 == 0);
      Out o(n);
      blade_element_kinematics(c.frame, c.stations.data(), n,
                               {c.wF.data(), c.wFd.data(), c.wL.data(), c.wLd.data(), c.th.data(), c.thd.data()}, o.a);
      for (int j = 0; j < n; ++j) {
        ElementDeflection d;
        d.w_flap_m = c.wF[j];
        d.w_flap_dot_m_s = c.wFd[j];
        d.w_lag_m = c.wL[j];
        d.w_lag_dot_m_s = c.wLd[j];
        d.theta_torsion_rad = c.th[j];
        d.theta_torsion_dot_rad_s = c.thd[j];
        ElementKinematics k;
        element_kinematics(c.frame, c.stations[j], d, k);
        const double ref[] = {k.v_p_b_m_s.x(), k.v_p_b_m_s.y(), k.v_p_b_m_s.z(), k.a_p_b_m_s2.x(), k.a_p_b_m_s2.y(),
                              k.a_p_b_m_s2.z(), k.r_p_C_m.x(), k.r_p_C_m.y(), k.r_p_C_m.z(), k.omega_b_b_rad_s.x(),
                              k.alpha_b_b_rad_s2.x()};
        const double got[] = {o.a.v_p_b_m_s.x[j], o.a.v_p_b_m_s.y[j], o.a.v_p_b_m_s.z[j], o.a.a_p_b_m_s2.x[j],
                              o.a.a_p_b_m_s2.y[j], o.a.a_p_b_m_s2.z[j], o.a.r_p_C_m.x[j], o.a.r_p_C_m.y[j],
                              o.a.r_p_C_m.z[j], o.a.pitch_rate_rad_s[j], o.a.pitch_accel_rad_s2[j]};
        const char* names[] = {"v_x", "v_y", "v_z", "a_x", "a_y", "a_z", "r_x", "r_y", "r_z", "omega_x", "alpha_x"};
        for (int q = 0; q < 11; ++q) {
          ++checked;
          if (!same_bits(ref[q], got[q])) {
            ++mismatched;
            ADD_FAILURE() << names[q] << " at n " << n << " trial " << trial << " element " << j << ": batch " << got[q]
                          << ", element_kinematics " << ref[q] << " (diff " << got[q] - ref[q] << ")";
          }
        }
        for (int r = 0; r < 3; ++r)
          for (int cc = 0; cc < 3; ++cc) {
            ++checked;
            if (!same_bits(k.R_b_from_C(r, cc), o.a.R_b_from_C[3 * r + cc][j])) {
              ++mismatched;
              ADD_FAILURE() << "R_b_from_C(" << r << "," << cc << ") at n " << n << " element " << j;
            }
          }
      }
    }
  }
  std::printf("blade-at-once kinematics vs element_kinematics: %d outputs compared, %d differ in any bit (tol: 0)\n",
              checked, mismatched);
  EXPECT_EQ(mismatched, 0);
}

TEST(BladeKinematicsBatch, AllocatesNothing) {
  std::mt19937_64 g(7);
  const int n = 20;
  const Case c = random_case(g, n, false);
  Out o(n);
  const BladeDeflectionArrays d{c.wF.data(), c.wFd.data(), c.wL.data(), c.wLd.data(), c.th.data(), c.thd.data()};
  const auto before = test::allocations_on_this_thread();
  for (int k = 0; k < 10; ++k) blade_element_kinematics(c.frame, c.stations.data(), n, d, o.a);
  EXPECT_EQ(test::allocations_on_this_thread(), before);
}

}  // namespace
}  // namespace rotorsim::rotor
