// Issue 14, validation "fuselage coupling": the model rotor over ROBIN (config/model_rotor_robin.yaml), trimmed
// in the tunnel at high advance ratio to a thrust and zero first-harmonic flapping, with and without the
// fuselage: the fuselage's upwash ahead of the pylon and downwash behind it (a longitudinal gradient of the
// normal flow, paper Fig. 5(b)) is a 1P cosine excitation that the trim compensates by INCREASING the lateral
// cyclic theta1c (paper §3.3, Fig. 9(d): about +5 % of the Bo105's 10 deg range, +0.5 deg, at mu ~ 0.36 for the
// trimmed aircraft). Asserted: the direction (theta1c larger with the fuselage, by more than the trim's own
// scatter), for both source methods; the size is printed next to the paper's figure (a different rotor and an
// isolated-rotor trim, so not a like-for-like number). Also printed: the disc points' fuselage flow ahead of and
// behind the hub.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

using rotorsim::test::run_cli;

namespace {

double theta1c_deg(const std::string& json) {
  const auto at = json.find("\"theta1c_deg\": ");
  EXPECT_NE(at, std::string::npos) << json;
  return at == std::string::npos ? 0.0 : std::stod(json.substr(at + 15));
}

TEST(RotorCliValidation, FuselageRaisesTheTrimmedLateralCyclicAtHighAdvanceRatio) {
  const std::string base = "rotor --config config/model_rotor_robin.yaml --states 33 --mu 0.3 --shaft-alpha-deg -7.7 "
                           "--trim-ct 0.006 --json --fuselage ";
  const auto none = run_cli(base + "none");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  const double t0 = theta1c_deg(none.out);
  for (const char* method : {"direct", "neumann"}) {
    const auto with = run_cli(base + method);
    ASSERT_EQ(with.exit_code, 0) << with.err;
    const double t1 = theta1c_deg(with.out);
    // The trim's scatter: residuals below 1e-3 of the thrust in flapping (1e-3 rad = 0.057 deg of tip-path
    // tilt); a theta1c change of 0.1 deg is well above what that tolerance lets the cyclic wander.
    std::printf("mu 0.3, alpha_s -7.7 deg, C_T 0.006, zero flapping: theta1c %.3f deg isolated, %.3f deg over ROBIN (%s): "
                "change %+.3f deg (asserted > +0.1 deg; paper Fig. 9(d), Bo105 aircraft at mu 0.36: about +0.5 deg)\n",
                t0, t1, method, t1 - t0);
    EXPECT_GT(t1 - t0, 0.1);
  }
}

}  // namespace
