// Prescribed controls: march the rotor to a 1P-periodic state and average its loads over whole
// revolutions (issue 14 item 2; docs/analysis.md).
//
// The march: one rotor_step per frame at model.options().dt_s from the given state (no restart: the caller's
// state is continued and left at the end of the march). Revolution k of the march ends at the azimuth
// psi_start + 2 pi k; there the multi-blade coordinates of flap and lag (eqs 48-50: collective, 1c, 1s and
// the differential, eight numbers) are sampled, so the sample azimuth is the same in every revolution
// although a revolution is in general not a whole number of frames (Bo105 at 2 ms: 70.76 frames): the
// sample is the cubic (4-point Lagrange) interpolation in time of the per-frame coordinates of the two
// frames before and the two after that azimuth (its error, O((Omega dt)^4) of the 4th derivative, is far
// below the tolerance). The periodicity error of revolution k is the largest change of the eight
// coordinates between the samples of revolutions k-1 and k (rad), the paper's 1P-periodicity criterion.
// The march stops after revolution k when k >= min_revolutions and the error < periodicity_tolerance_rad,
// or when k = max_revolutions (then periodic = false, the error is reported; no exception: the caller
// decides). Then the averaging window: exactly K = averaging_revolutions revolutions, K N frame intervals from the
// next frame on, integrated by the trapezoidal rule on the per-frame outputs (linear between frames, the last
// interval partial) and divided by K N. So the window is L + 2 frames (L = floor(K N); L + 1 when K N is whole),
// the first and the last two weighted partially (FrameObserver::frame_weight). Rounding the window to whole
// frames instead put up to half a frame of the N_b-per-rev ripple into the mean: +-4e-4 of C_T from march to
// march at mu = 0.3 (Bo105, 70.76 frames per revolution), 40 % of the trim's tolerance; the trapezoid's error
// is O((frame / ripple period)^2) of the ripple. Bounded: at most max_revolutions + 1 revolutions (the last
// interpolation needs two frames more) plus the window.
#pragma once

#include "rotorsim/analysis/wind_tunnel.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Core>

namespace rotorsim::analysis {

struct MarchOptions {
  int min_revolutions = 4;              // >= 2 (the first error is that of revolution 2)
  int max_revolutions = 80;             // >= min_revolutions
  double periodicity_tolerance_rad = 1e-4;  // > 0
  int averaging_revolutions = 2;        // >= 1
};

// Throws InputError naming the field and value.
void check_march_options(const MarchOptions& o);

// Means over the averaging window (see above).
struct RevolutionAverages {
  Eigen::Vector3d force_on_hub_O_N = Eigen::Vector3d::Zero();   // true O of the rotor (x aft, z up the shaft)
  Eigen::Vector3d moment_on_hub_O_N_m = Eigen::Vector3d::Zero();  // about the hub centre, in O
  double thrust_N = 0, torque_N_m = 0, power_W = 0;
  double thrust_coefficient = 0;  // C_T = T / (rho pi R^2 (Omega R)^2)
  // Hub moments / (rho pi R^2 (Omega R)^2 R) in the body's sense (for the tunnel rotor, whose O is the body's
  // aft/up mirror: x_O = -x_body, y_O = y_body): roll = -M_xO, about x forward, positive starboard side down;
  // pitch = M_yO, about y starboard, positive nose up.
  double roll_moment_coefficient = 0, pitch_moment_coefficient = 0;
  rotor::MultiBlade flap{}, lag{};  // mean multi-blade coordinates of the equivalent tip angles, rad
  double lambda_mean = 0;           // mean Peters-He lambda_m (or the prescribed ratio)
};

struct MarchResult {
  RevolutionAverages averages;
  int revolutions = 0;                // revolutions marched before the averaging window
  double periodicity_error_rad = 0;   // of the last revolution compared (see above)
  bool periodic = false;              // error < tolerance after at least min_revolutions
  long frames = 0;                    // rotor_step calls, the window included
  int averaging_frames = 0;           // frames in the averaging window (see above)
};

// Called on every frame of the averaging window, after its rotor_step (t_s from the start of the march; the
// state is the one after the step, the workspace and outputs those of the step, i.e. of the instant t_s).
// frame_weight is set by the march before each call: the frame's weight in the window's means (trapezoidal, the
// weights of a window sum to 1); an observer that averages what it sees uses it to match the march's means.
class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  double frame_weight = 0.0;
  virtual void frame(double t_s, const rotor::RotorState&, const rotor::RotorWorkspace&, const rotor::RotorOutputs&) = 0;
};

// Throws InputError for bad options or non-finite inputs, DivergenceError when the rotor's loads or
// coordinates stop being finite (the state is then the diverged one).
MarchResult march_to_periodic(const rotor::RotorModel& model, const rotor::RotorInputs& in, const MarchOptions& options,
                              rotor::RotorState& state, rotor::RotorWorkspace& ws, FrameObserver* observer = nullptr);

// Frames per revolution 2 pi / (Omega dt) of the model (not rounded).
double frames_per_revolution(const rotor::RotorModel& model);

}  // namespace rotorsim::analysis
