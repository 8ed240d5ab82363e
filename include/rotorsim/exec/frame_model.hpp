// The interface the executive flies: a model with a constant configuration, a state it owns, a fixed
// step and the outputs published over LCM. The trimmed aircraft implements it (src/flight), and the
// executive's demonstration models (demo_models.hpp) for its own tests.
#pragma once

#include "rotorsim/exec/controls.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rotorsim::exec {

inline constexpr int kMaxLoadStations = 8;

// Everything the state and blade-load messages carry, in SI units and radians. Body axes at the CG
// (x fwd, y stbd, z down); earth axes north-east-down. Fields a model does not have stay zero.
struct VehicleOutputs {
  std::array<double, 3> velocity_body_m_s{};
  std::array<double, 3> rates_body_rad_s{};
  std::array<double, 3> euler_rad{};  // roll, pitch, yaw (3-2-1)
  std::array<double, 3> position_earth_m{};
  double main_rotor_thrust_N = 0.0;
  double main_rotor_torque_N_m = 0.0;
  double main_rotor_power_W = 0.0;
  double tail_rotor_thrust_N = 0.0;
  double tail_rotor_torque_N_m = 0.0;
  double inflow_mean = 0.0;
  std::array<double, 4> flap_mbc_rad{};  // collective, cos, sin, differential
  std::array<double, 4> lag_mbc_rad{};
  std::array<double, 3> hub_force_body_N{};
  std::array<double, 3> hub_moment_body_N_m{};
  int n_load_stations = 0;
  std::array<double, kMaxLoadStations> station_r_m{};
  std::array<double, kMaxLoadStations> flap_bending_N_m{};
  std::array<double, kMaxLoadStations> lag_bending_N_m{};
  std::array<double, kMaxLoadStations> torsion_N_m{};
};

// One virtual call per 2 ms frame (not per element): the executive does not know the model type.
// Implementations keep the Model / State / Workspace split inside; step() allocates nothing and is a
// pure function of (state, controls, time): the same sequence of calls gives bit-identical states.
//
// The state is also readable and settable as one flat, copyable value (as MuJoCo copies mjData): every
// number step() and outputs() read that is not constant model data, in an order the model documents. So
// trim, derivatives and replay can save the aircraft, perturb it, step it and put it back without the
// executive: save, step n frames, restore, step the same n frames gives bit-identical states and outputs.
class FrameModel {
 public:
  virtual ~FrameModel() = default;
  virtual std::string_view name() const = 0;
  // Controls at which the model starts (trim for the aircraft); the executive latches them at frame 0.
  virtual ControlInputs initial_controls() const = 0;
  // Back to the initial state.
  virtual void reset() = 0;
  // Advances the state from t_s to t_s + dt_s with the controls held constant over the step. A model whose
  // state stops being finite throws DivergenceError (core/errors.hpp) before publishing it: the executive
  // then ends the run (RunEnd::Diverged) without calling outputs() again.
  virtual void step(const ControlInputs& u, double t_s, double dt_s) = 0;
  virtual void outputs(VehicleOutputs& y) const = 0;

  // Number of doubles in the state value.
  std::size_t state_size() const { return do_state_size(); }
  // Writes the state into x (x.size() == state_size(), else std::invalid_argument). Allocates nothing.
  void save_state(std::span<double> x) const;
  // Sets the state from x. Throws InputError (and changes nothing) when x has the wrong size or a
  // non-finite value, naming the index: a state can come from a file (a dump, a saved trim).
  void restore_state(std::span<const double> x);
  // The state as a value (allocates: for analyses and tests, not for the frame path).
  std::vector<double> state_snapshot() const;
  // What state value i is, e.g. "body.uvw_m_s[0]" (empty if the model does not say): for dumps and the
  // messages of restore_state. Allocates; never called on the frame path.
  virtual std::string state_label(std::size_t i) const;

 private:
  virtual std::size_t do_state_size() const = 0;
  virtual void do_save_state(std::span<double> x) const = 0;           // x.size() == state_size()
  virtual void do_restore_state(std::span<const double> x) = 0;        // checked, finite, right size
};

}  // namespace rotorsim::exec
