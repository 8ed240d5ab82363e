// The Bo105 aircraft of the aircraft and trim tests (tests/aircraft/test_aircraft_step.cpp,
// tests/analysis/test_aircraft_trim.cpp), written once: config/bo105.yaml's numbers ([H], [C], [E] as marked
// there) by hand, with the rotor of bo105_rotor.hpp at the 6-state inflow (M, P) = (2, 3) to keep the tests short.
// The rigging keeps the configuration's earlier estimated spans (22, 22, 14 deg; the file now has the paper's 19.6,
// 15.5, 10 deg): the tests' numbers are built on it, and none of them depends on which spans the aircraft flies.
#pragma once

#include "bo105_rotor.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"

namespace rotorsim::test {

inline aircraft::AircraftOptions bo105_aircraft_options() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  aircraft::AircraftOptions o;
  o.main_rotor = bo105_rotor_options(2, 3);
  o.main_rotor.hub.hub_position_body_m = {-0.0163, 0.0, -1.48};
  o.main_rotor.hub.shaft_tilt_forward_rad = 3.0 * kDeg;
  o.tail_rotor.radius_m = 0.95;
  o.tail_rotor.chord_m = 0.18;
  o.tail_rotor.gear_ratio = 233.1 / 44.4;
  o.tail_rotor.delta3_rad = 45.0 * kDeg;
  o.tail_rotor.hub_position_body_m = {-6.0163, -0.3175, -1.72};
  o.tail_rotor.thrust_axis_body = {0.0, 1.0, 0.0};
  o.horizontal_stabiliser = {0.803, 3.262, 4.0 * kDeg, {-4.5763, 0.0, -0.5}, {0.0, 0.0, 1.0}};
  o.vertical_fin = {0.805, 2.704, -4.65 * kDeg, {-5.4323, 0.0, -1.0}, {0.0, 1.0, 0.0}};
  o.fuselage.polynomials = {30.48, {-580.6, -454.0, 6.2, 4648.9}, {-6.9, -2399.0, -1.7, 12.7},
                            {-51.1, -1202.0, 1515.7, -604.2}, {-1191.8, 12752.0, 8201.3, -5796.7}, {0.0, -10028.0}};
  o.mass = {2200.0, 1433.0, 4973.0, 4099.0, 660.0};
  o.main_rigging = {{0.0, 22.0 * kDeg}, {11.0 * kDeg, -11.0 * kDeg}, {7.0 * kDeg, -7.0 * kDeg}};  // config's senses
  o.pedal = {-8.0 * kDeg, 22.0 * kDeg};
  return o;
}

}  // namespace rotorsim::test
