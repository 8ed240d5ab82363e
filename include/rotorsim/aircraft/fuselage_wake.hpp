// The main-rotor wake on the fuselage (the download in hover; paper §3.2: "the estimated download due to
// impingement of the rotor wake on the fuselage reaches roughly 8 % of the rotorcraft weight"). The fuselage's own
// loads (fuselage/fuselage_loads.hpp) take the fuselage's velocity relative to the air; this adds the rotor's
// downwash to that air, so the polynomials and the large-angle tables see the washed incidence and dynamic
// pressure (in hover the flow comes from above, alpha_f = -90 deg, and the large-angle Z table gives the download).
//
// Model [E] (no Bo105 download data are public):
// - The fuselage is sampled at points with weights (their shares of its plan area; config `fuselage_wake:`).
// - A point inside the skewed wake column (panel::wake_edge_inset_m, the model of the empennage and of the panel
//   method's wake onset) sees the downwash k w along the shaft, w = lambda_m Omega R the rotor's mean induced
//   velocity. Across the column's edge the downwash is scaled by the smoothstep of the empennage (a shear layer of
//   half width edge_half_width_m).
// - k is the axial velocity of a uniformly loaded actuator disc's semi-infinite vortex cylinder at the point's depth
//   z below the disc (along the shaft), over its value at the disc: k(z) = 1 + z / sqrt(z^2 + R^2) (1 at the disc, 2
//   in the far wake). The on-axis value is used at every point and at every skew (the estimate).
// - The fuselage sees one air velocity, the weighted mean of its points' downwash (the polynomials are whole-body
//   loads about the CG and have no strip form). In hover with every point covered the mean is exact for a uniform k.
#pragma once

#include "rotorsim/aircraft/empennage.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotorsim::aircraft {

struct FuselageWakePoint {
  Eigen::Vector3d position_body_m = Eigen::Vector3d::Zero();  // from the CG, body axes
  double weight = 1.0;                                        // share of the plan area (normalised at set-up), > 0
};

struct FuselageWakeOptions {
  bool enabled = false;                  // off: the fuselage sees the free stream only
  std::vector<FuselageWakePoint> points;  // at least one when enabled
  double edge_half_width_m = 0.25;        // [E] as the empennage's (empennage.hpp)
};

struct FuselageWakeModel {
  FuselageWakeOptions options;
  std::vector<double> weight;       // normalised to a sum of 1
  std::vector<double> wake_factor;  // k(z) of each point (see the top)
  std::vector<panel::HubAxesPoint> hub_point;  // each point in the disc's hub axes (set up once)
  Eigen::Vector3d shaft_down_body = Eigen::Vector3d::UnitZ();
};
// InputError naming the option (a weight <= 0, a non-finite position, no points when enabled, a bad edge width).
FuselageWakeModel make_fuselage_wake(const FuselageWakeOptions& options, const panel::RotorDiscGrid& disc);

struct FuselageWakeAir {
  Eigen::Vector3d velocity_body_m_s = Eigen::Vector3d::Zero();  // the downwash added to the air at the fuselage
  double covered_fraction = 0.0;  // weighted share of the points inside the column (edge-smoothed), 0..1
};

// Allocates nothing. A null wake.disc or a model that is not enabled gives no downwash. wake.disc must be the disc the
// model was set up on (its points are held in that disc's hub axes); only its radius is read here.
FuselageWakeAir fuselage_wake_air(const FuselageWakeModel& m, const RotorWakeAtTail& wake);

// k(z) = 1 + z / sqrt(z^2 + R^2) for z >= 0 (1 above the disc: a point there is never covered).
double vortex_cylinder_axial_factor(double depth_below_disc_m, double radius_m);

}  // namespace rotorsim::aircraft
