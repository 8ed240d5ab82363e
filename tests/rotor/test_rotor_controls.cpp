// Pilot controls in % of travel onto the blade angles (rotor/rotor_controls.hpp): hand-computed values of the
// Bo105 rigging of config/bo105.yaml, the inverse, and the refusal of a percentage outside [0, 100].
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_controls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::rotor {
namespace {

MainRotorRigging bo105_rigging() {  // config/bo105.yaml `controls:` ([E] ranges)
  MainRotorRigging r;
  r.collective = {math::deg_to_rad(0.0), math::deg_to_rad(22.0)};
  r.longitudinal_cyclic = {math::deg_to_rad(11.0), math::deg_to_rad(-11.0)};  // forward stick (100 %): theta1s < 0
  r.lateral_cyclic = {math::deg_to_rad(7.0), math::deg_to_rad(-7.0)};        // right stick (100 %): theta1c < 0
  return r;
}

// By hand: collective 65 % of 0..22 deg = 14.3 deg; longitudinal 25 % of 11..-11 = 11 - 5.5 = 5.5 deg; lateral
// 60 % of 7..-7 = 7 - 8.4 = -1.4 deg. Round-off only: 1e-15 rad.
TEST(RotorControls, PercentOfTravelMapsLinearlyOntoTheBladeAngles) {
  const MainRotorAngles a = main_rotor_angles(bo105_rigging(), {65.0, 25.0, 60.0});
  std::printf("controls 65/25/60 %%: theta0 %.6f deg (14.3), theta1s %.6f deg (5.5), theta1c %.6f deg (-1.4)\n",
              math::rad_to_deg(a.theta0_rad), math::rad_to_deg(a.theta1s_rad), math::rad_to_deg(a.theta1c_rad));
  EXPECT_NEAR(a.theta0_rad, math::deg_to_rad(14.3), 1e-15);
  EXPECT_NEAR(a.theta1s_rad, math::deg_to_rad(5.5), 1e-15);
  EXPECT_NEAR(a.theta1c_rad, math::deg_to_rad(-1.4), 1e-15);
  EXPECT_NEAR(bo105_rigging().collective.percent(math::deg_to_rad(14.3)), 65.0, 1e-12);
  EXPECT_NEAR(bo105_rigging().lateral_cyclic.percent(math::deg_to_rad(-7.0)), 100.0, 1e-12);
}

TEST(RotorControls, APercentageOutsideTheTravelIsRefusedByName) {
  for (const MainRotorControlsPercent bad : {MainRotorControlsPercent{101.0, 50.0, 50.0},
                                             MainRotorControlsPercent{50.0, -0.5, 50.0},
                                             MainRotorControlsPercent{50.0, 50.0, std::nan("")}}) {
    try {
      main_rotor_angles(bo105_rigging(), bad);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      std::printf("refused: \"%s\"\n", e.what());
      EXPECT_NE(std::string(e.what()).find("main rotor control"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace rotorsim::rotor
