// Blade moments at stations over a march's averaging window (analysis/blade_loads.hpp).
#include "rotorsim/analysis/blade_loads.hpp"

#include "rotorsim/core/errors.hpp"

#include <utility>

namespace rotorsim::analysis {

BladeLoadRecorder::BladeLoadRecorder(const rotor::RotorModel& model, std::vector<double> stations_m)
    : model_(model), n_blades_(model.n_blades()), stations_m_(std::move(stations_m)) {
  if (stations_m_.empty()) throw InputError("blade load recorder: stations_m: expected at least one station, got none");
  bm_ = std::make_unique<rotor::BladeMomentModel>(model, stations_m_);
  bw_ = std::make_unique<rotor::BladeMomentWorkspace>(*bm_);
  out_ = std::make_unique<rotor::BladeMoments>(*bm_);
}

BladeLoadRecorder::~BladeLoadRecorder() = default;

void BladeLoadRecorder::clear() {
  psi_rad_.clear();
  values_.clear();
  have_previous_ = false;
}

void BladeLoadRecorder::frame(double t_s, const rotor::RotorState& st, const rotor::RotorWorkspace& ws,
                              const rotor::RotorOutputs&) {
  // blade_moments_from_loads wants the modal state at t_n, the instant of the workspace: the state after the
  // previous frame. The first frame only supplies it.
  if (!have_previous_) {
    previous_ = st.modal;
    have_previous_ = true;
    return;
  }
  rotor::blade_moments_from_loads(*bm_, ws, previous_, *bw_, *out_);
  psi_rad_.push_back(t_s * model_.options().omega_rad_s);
  for (int i = 0; i < n_blades_; ++i)
    for (int s = 0; s < n_stations(); ++s) {
      const Eigen::Vector3d M = out_->integrated_A(i, s);
      values_.push_back(rotor::flap_bending_N_m(M));
      values_.push_back(rotor::lag_bending_N_m(M));
      values_.push_back(rotor::torsion_N_m(M));
    }
  previous_ = st.modal;
}

double BladeLoadRecorder::moment(std::size_t j, int blade, int station, BladeMomentKind kind) const {
  const std::size_t per_sample = static_cast<std::size_t>(n_blades_ * n_stations() * 3);
  return values_[j * per_sample + static_cast<std::size_t>((blade * n_stations() + station) * 3 + static_cast<int>(kind))];
}

std::vector<double> BladeLoadRecorder::series(int blade, int station, BladeMomentKind kind) const {
  std::vector<double> v(n_samples());
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = moment(j, blade, station, kind);
  return v;
}

std::vector<double> BladeLoadRecorder::blade_sum(int station, BladeMomentKind kind) const {
  std::vector<double> v(n_samples(), 0.0);
  for (std::size_t j = 0; j < v.size(); ++j)
    for (int i = 0; i < n_blades_; ++i) v[j] += moment(j, i, station, kind);
  return v;
}

}  // namespace rotorsim::analysis
