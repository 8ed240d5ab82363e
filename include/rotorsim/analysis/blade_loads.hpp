// Blade moments at radial stations over a march's averaging window (issue 14's `rotorsim rotor --loads-out`,
// issue 16 item 3's `rotorsim loads`, paper §3.4): a FrameObserver for march_to_periodic that records, per
// frame of the window, blade 0's azimuth and the flap, lag and torsion moments of EVERY blade at the stations,
// from rotor/blade_moments.hpp's force-integration form (b) complete (the step's workspace loads plus the modal
// terms): the moment the blade outboard of the station exerts on the part inboard of it, in A_i, as the
// conventional internal moments flap = -M_y (> 0 when the loads act upward), lag = -M_z (> 0 for loads lagging
// the blade), torsion = M_x (nose up), N m.
//
// Timing (blade_moments.hpp): the moments of the instant t_n of a step need the modal state before that step,
// so the window's first frame only supplies that state; the samples are the window's frames from the second on.
// Blade 0's azimuth is unwrapped from the march's time, psi = Omega t (the step wraps its own).
//
// Also the closed form the vibratory hub loads rest on (Johnson, Helicopter Theory §10.3): for N_b identical
// blades in a periodic state, blade i's load is blade 0's delayed by 2 pi i / N_b, so the sum over the blades
// at one instant keeps only the harmonics k = m N_b of blade 0's series, N_b times:
//   sum_i x(psi + 2 pi i / N_b) = N_b sum_{m >= 1} [a_{mN_b} cos(m N_b psi) + b_{mN_b} sin(m N_b psi)] + N_b a0.
// The recorder gives the actual sum over the rotor's blades (blade_sum), so that the harmonic filter of blade 0
// (math::HarmonicFit::vibratory) can be checked against the other blades' own moments.
//
// Post-processing use: allocates while recording (not the real-time path).
#pragma once

#include "rotorsim/analysis/rotor_march.hpp"
#include "rotorsim/rotor/blade_moments.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace rotorsim::analysis {

enum class BladeMomentKind { Flap = 0, Lag = 1, Torsion = 2 };

class BladeLoadRecorder final : public FrameObserver {
 public:
  // stations_m from the rotor centre, in [eR, R] (else InputError from BladeMomentModel).
  BladeLoadRecorder(const rotor::RotorModel& model, std::vector<double> stations_m);
  ~BladeLoadRecorder() override;

  void frame(double t_s, const rotor::RotorState& st, const rotor::RotorWorkspace& ws, const rotor::RotorOutputs&) override;

  // Forgets the samples (and the previous modal state): the next march records afresh.
  void clear();

  int n_blades() const { return n_blades_; }
  int n_stations() const { return static_cast<int>(stations_m_.size()); }
  const std::vector<double>& stations_m() const { return stations_m_; }
  std::size_t n_samples() const { return psi_rad_.size(); }
  // Blade 0's azimuth of each sample, unwrapped (rad), in time order.
  const std::vector<double>& psi_rad() const { return psi_rad_; }
  // The moment of one blade at one station in sample j (N m).
  double moment(std::size_t j, int blade, int station, BladeMomentKind kind) const;
  // Blade `blade`'s series at a station over the samples.
  std::vector<double> series(int blade, int station, BladeMomentKind kind) const;
  // The sum over all blades at each sample (see the top of the file).
  std::vector<double> blade_sum(int station, BladeMomentKind kind) const;

 private:
  const rotor::RotorModel& model_;
  int n_blades_ = 0;
  std::vector<double> stations_m_;
  std::unique_ptr<rotor::BladeMomentModel> bm_;
  std::unique_ptr<rotor::BladeMomentWorkspace> bw_;
  std::unique_ptr<rotor::BladeMoments> out_;
  rotor::ModalState previous_;
  bool have_previous_ = false;
  std::vector<double> psi_rad_;
  std::vector<double> values_;  // sample-major: (sample, blade, station, kind)
};

}  // namespace rotorsim::analysis
