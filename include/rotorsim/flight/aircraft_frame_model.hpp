// The aircraft as the executive's FrameModel (issue 15 items 6 and 9): a thin adapter around
// aircraft::aircraft_step. It owns the AircraftModel (constant), the AircraftState (the flight) and the
// AircraftWorkspace (scratch); step() is one aircraft_step with the executive's % controls as PilotControls,
// in still air. No allocation, no I/O in step() and outputs().
//
// Timing of the outputs: aircraft_step returns the loads of t_n and leaves the state at t_n + dt. outputs()
// gives the body state at t_n + dt (velocity, rates, attitude, position), the blade moments of the state's modal
// coordinates (also t_n + dt) and the loads of the last step (t_n: thrust, torque, power, tail rotor, mean inflow,
// flap and lag multi-blade coordinates, hub force and moment). Those loads are kept as part of the state value
// (the "published" block below), as the demonstration rigid body keeps its last controls: outputs() is then a
// function of the state alone, and a restored state publishes exactly what the saved one did.
//
// Blade loads: the curvature form of rotor/blade_moments.hpp (paper eq 79 at each station, EI w'' and GJ theta'
// from the modal coordinates; a few hundred flops) of blade 1 (index 0; the LCM message carries one blade) at the
// stations given (`rotorsim run`: r/R 0.144, 0.40, 0.45, 0.57, the paper's Figs 10-15 stations).
// The force-integration form needs the step's element loads and the modal state before the step; it is not
// a function of the state, so it is not used here.
//
// Divergence: step() throws DivergenceError (naming the quantity and the time) when aircraft_step does (non-finite
// loads) or when a state value that outputs() publishes or the next step reads first is not finite after the step:
// the rigid body and its rates, the modal coordinates and rates, the Peters-He states, the tail-rotor inflow and
// the published loads. The L-B element states are checked through the next frame's loads (aircraft_step).
//
// The state value (FrameModel::save_state / restore_state), in this order, doubles (flags 0 or 1, counters
// whole numbers):
//   time_s                                                    1
//   body: uvw_m_s, pqr_rad_s, euler_rad (Phi, Theta, Psi), position_ned_m               12
//   last_rates: uvw_dot, pqr_dot, euler_dot, position_dot (the rotor's body accelerations) 12
//   rotor.psi_rad                                             1
//   rotor.modal.q, then q_dot: n_modes x n_blades each, column-major (blade by blade)      2 nm nb
//   rotor.Q_previous (n_modes x n_blades, column-major), has_Q_previous (flag)           nm nb + 1
//   rotor.lb: per element (blade-major: blade 0's elements root to tip, then blade 1 ...) the 17 LbState fields
//     in their declaration order (aero/leishman_beddoes.hpp)                            17 nb ne
//   rotor.peters_he (absent with prescribed inflow): alpha (n_cos), beta (n_sin), lambda_m, distortion skew_x,
//     spacing_s, kappa_c, kappa_s, skew_factored, factored (flag), mass_flow_floor_count, skew_clamp_count,
//     curvature_floor_count (counters)                                                 n_cos + n_sin + 10
//   rotor.lambda_previous (with Peters-He: the wake's inflow ratio at every element last frame, n_elements x
//     n_blades column-major), has_lambda_previous (flag)                               ne nb + 1
//   rotor.lift_previous_N_m (with Peters-He: the elements' lift per span last frame, N/m, n_elements x n_blades
//     column-major, RotorOptions::inflow_forcing_extrapolated), has_lift_previous (flag)  ne nb + 1
//   tail_rotor.lambda0                                        1
//   published: main-rotor thrust N, torque N m, power W; tail-rotor thrust N, torque N m; mean inflow ratio;
//     flap MBC (collective, cos, sin, differential) rad; lag MBC rad; main-rotor force on the body N (body axes);
//     its moment about the hub centre N m (body axes)                                   20
//   rates_before: uvw_dot, pqr_dot of the frame before last_rates' (stage 2's extrapolation), has_rates_before
//     (flag)                                                                            7
// state_label(i) names each value. restore_state refuses (InputError, nothing changed) a wrong size, a non-finite
// value, a flag other than 0 or 1 or a counter that is not a whole number >= 0, naming the index and its label.
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/exec/frame_model.hpp"
#include "rotorsim/rotor/blade_moments.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::flight {

// The loads of the last frame that outputs() publishes (see the top).
struct PublishedLoads {
  double thrust_N = 0.0, torque_N_m = 0.0, power_W = 0.0;
  double tail_thrust_N = 0.0, tail_torque_N_m = 0.0;
  double lambda_mean = 0.0;
  std::array<double, 4> flap_mbc_rad{}, lag_mbc_rad{};
  std::array<double, 3> hub_force_body_N{}, hub_moment_body_N_m{};
  static constexpr std::size_t kSize = 20;
};

class AircraftFrameModel final : public exec::FrameModel {
 public:
  // `initial` is where reset() returns (the trim), `initial_controls` the controls it was trimmed with;
  // `load_stations_m` (at most exec::kMaxLoadStations, each in [root offset, R]) from the rotor centre.
  // Evaluates the loads of the initial state once (aircraft_loads_frame on a copy) for the frame-0 outputs.
  // InputError for bad stations or controls.
  AircraftFrameModel(std::unique_ptr<const aircraft::AircraftModel> model, const aircraft::AircraftState& initial,
                     const aircraft::PilotControls& initial_controls, std::vector<double> load_stations_m,
                     std::string name = "bo105");

  std::string_view name() const override { return name_; }
  exec::ControlInputs initial_controls() const override;
  void reset() override;
  void step(const exec::ControlInputs& u, double t_s, double dt_s) override;
  void outputs(exec::VehicleOutputs& y) const override;
  std::string state_label(std::size_t i) const override;

  const aircraft::AircraftModel& model() const { return *model_; }
  const aircraft::AircraftState& state() const { return state_; }
  const PublishedLoads& published() const { return published_; }

 private:
  std::size_t do_state_size() const override { return size_; }
  void do_save_state(std::span<double> x) const override;
  void do_restore_state(std::span<const double> x) override;
  void check_finite_after_step() const;

  std::unique_ptr<const aircraft::AircraftModel> model_;
  aircraft::AircraftState initial_, state_;
  aircraft::PilotControls initial_controls_;
  PublishedLoads initial_published_, published_;
  aircraft::AircraftWorkspace ws_;
  rotor::BladeMomentModel moments_model_;
  mutable rotor::BladeMoments moments_;  // scratch of outputs() (the frame thread's only)
  std::string name_;
  // Offsets of the state blocks (see the top).
  std::size_t off_modal_ = 0, off_Q_ = 0, off_lb_ = 0, off_ph_ = 0, off_lp_ = 0, off_lift_ = 0, off_tail_ = 0, off_pub_ = 0, off_before_ = 0, size_ = 0;
  std::size_t n_cos_ = 0, n_sin_ = 0;
  bool has_peters_he_ = false;
};

// The published loads of one frame's outputs (main-rotor moment moved from the CG to the hub centre).
PublishedLoads published_loads(const aircraft::AircraftModel& model, const aircraft::AircraftOutputs& out);

}  // namespace rotorsim::flight
