// The aircraft as the executive's FrameModel (aircraft_frame_model.hpp: the timing and the state layout).
#include "rotorsim/flight/aircraft_frame_model.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>  // cross

#include <fmt/format.h>

#include <cmath>
#include <utility>

namespace rotorsim::flight {
namespace {

constexpr std::size_t kLbFields = aero::LbBatch::kStateFields;
static_assert(sizeof(aero::LbState) == kLbFields * sizeof(double), "LbState: 17 doubles (kLbNames lists them)");
constexpr const char* kLbNames[kLbFields] = {"alpha_rad", "alpha34_rad", "q", "x1", "x2", "i_alpha",
                                             "i_q", "i_mq", "k3q", "cn_p", "d_p", "f_prime",
                                             "d_f", "f_pp", "c_v", "cn_v", "tau_v"};
constexpr const char* kBodyNames[4] = {"uvw_m_s", "pqr_rad_s", "euler_rad", "position_ned_m"};
constexpr const char* kRateNames[4] = {"uvw_dot_m_s2", "pqr_dot_rad_s2", "euler_dot_rad_s", "position_dot_ned_m_s"};
constexpr std::size_t kPhScalars = 10;  // lambda_m .. curvature_floor_count
constexpr const char* kPhScalarNames[kPhScalars] = {"lambda_m", "distortion.skew_x", "distortion.spacing_s",
                                                    "distortion.kappa_c", "distortion.kappa_s", "skew_factored",
                                                    "factored", "mass_flow_floor_count", "skew_clamp_count",
                                                    "curvature_floor_count"};
constexpr const char* kPublishedNames[PublishedLoads::kSize] = {
    "thrust_N", "torque_N_m", "power_W", "tail_thrust_N", "tail_torque_N_m", "lambda_mean",
    "flap_mbc_rad[0]", "flap_mbc_rad[1]", "flap_mbc_rad[2]", "flap_mbc_rad[3]",
    "lag_mbc_rad[0]", "lag_mbc_rad[1]", "lag_mbc_rad[2]", "lag_mbc_rad[3]",
    "hub_force_body_N[0]", "hub_force_body_N[1]", "hub_force_body_N[2]",
    "hub_moment_body_N_m[0]", "hub_moment_body_N_m[1]", "hub_moment_body_N_m[2]"};

// LbState as its 17 doubles, in declaration order (kLbNames).
void lb_to(const aero::LbState& s, double* x) {
  const double v[kLbFields] = {s.alpha_rad, s.alpha34_rad, s.q,    s.x1,      s.x2,  s.i_alpha, s.i_q, s.i_mq, s.k3q,
                               s.cn_p,      s.d_p,         s.f_prime, s.d_f, s.f_pp, s.c_v,     s.cn_v, s.tau_v};
  for (std::size_t f = 0; f < kLbFields; ++f) x[f] = v[f];
}
aero::LbState lb_from(const double* x) {
  return aero::LbState{x[0], x[1], x[2],  x[3],  x[4],  x[5],  x[6],  x[7], x[8],
                       x[9], x[10], x[11], x[12], x[13], x[14], x[15], x[16]};
}

void published_to(const PublishedLoads& p, double* x) {
  x[0] = p.thrust_N, x[1] = p.torque_N_m, x[2] = p.power_W, x[3] = p.tail_thrust_N, x[4] = p.tail_torque_N_m;
  x[5] = p.lambda_mean;
  for (int i = 0; i < 4; ++i) x[6 + i] = p.flap_mbc_rad[i], x[10 + i] = p.lag_mbc_rad[i];
  for (int i = 0; i < 3; ++i) x[14 + i] = p.hub_force_body_N[i], x[17 + i] = p.hub_moment_body_N_m[i];
}
PublishedLoads published_from(const double* x) {
  PublishedLoads p;
  p.thrust_N = x[0], p.torque_N_m = x[1], p.power_W = x[2], p.tail_thrust_N = x[3], p.tail_torque_N_m = x[4];
  p.lambda_mean = x[5];
  for (int i = 0; i < 4; ++i) p.flap_mbc_rad[i] = x[6 + i], p.lag_mbc_rad[i] = x[10 + i];
  for (int i = 0; i < 3; ++i) p.hub_force_body_N[i] = x[14 + i], p.hub_moment_body_N_m[i] = x[17 + i];
  return p;
}

bool finite(const PublishedLoads& p) {
  double x[PublishedLoads::kSize];
  published_to(p, x);
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

std::vector<double> checked_stations(std::vector<double> s) {
  if (s.size() > static_cast<std::size_t>(exec::kMaxLoadStations))
    throw InputError(fmt::format("aircraft frame model: at most {} blade-load stations, got {}", exec::kMaxLoadStations,
                                 s.size()));
  if (s.empty()) throw InputError("aircraft frame model: expected at least one blade-load station, got none");
  return s;  // each station's range is checked by BladeMomentModel (InputError naming it)
}

}  // namespace

PublishedLoads published_loads(const aircraft::AircraftModel& model, const aircraft::AircraftOutputs& out) {
  PublishedLoads p;
  p.thrust_N = out.rotor.performance.thrust_N;
  p.torque_N_m = out.rotor.performance.torque_N_m;
  p.power_W = out.rotor.performance.power_W;
  p.tail_thrust_N = out.tail.thrust_N;
  p.tail_torque_N_m = out.tail.torque_N_m;
  p.lambda_mean = out.rotor.lambda_mean;
  p.flap_mbc_rad = {out.rotor.flap.collective, out.rotor.flap.cos1, out.rotor.flap.sin1, out.rotor.flap.differential};
  p.lag_mbc_rad = {out.rotor.lag.collective, out.rotor.lag.cos1, out.rotor.lag.sin1, out.rotor.lag.differential};
  // The rotor's load on the body is given about the CG; about the hub centre: M_hub = M_cg - r_hub x F.
  const Eigen::Vector3d& F = out.rotor.body.force_N;
  const Eigen::Vector3d M_hub =
      out.rotor.body.moment_about_cg_N_m - model.options().main_rotor.hub.hub_position_body_m.cross(F);
  for (int i = 0; i < 3; ++i) p.hub_force_body_N[i] = F(i), p.hub_moment_body_N_m[i] = M_hub(i);
  return p;
}

AircraftFrameModel::AircraftFrameModel(std::unique_ptr<const aircraft::AircraftModel> model,
                                       const aircraft::AircraftState& initial,
                                       const aircraft::PilotControls& initial_controls,
                                       std::vector<double> load_stations_m, std::string name)
    : model_(std::move(model)),
      initial_(initial),
      state_(initial),
      initial_controls_(initial_controls),
      ws_(*model_),
      moments_model_(*model_->rotor, checked_stations(std::move(load_stations_m))),
      moments_(moments_model_),
      name_(std::move(name)) {
  const rotor::RotorModel& r = *model_->rotor;
  const std::size_t nm = static_cast<std::size_t>(r.modal.n_modes()), nb = static_cast<std::size_t>(r.n_blades());
  if (initial_.rotor.modal.q.rows() != static_cast<Eigen::Index>(nm) || initial_.rotor.Q_previous.cols() != static_cast<Eigen::Index>(nb) ||
      initial_.rotor.lb.size() != r.size())
    throw InputError("aircraft frame model: the initial state is not of this aircraft model (sizes differ)");
  has_peters_he_ = r.peters_he.has_value();
  n_cos_ = has_peters_he_ ? static_cast<std::size_t>(initial_.rotor.peters_he.alpha.size()) : 0;
  n_sin_ = has_peters_he_ ? static_cast<std::size_t>(initial_.rotor.peters_he.beta.size()) : 0;
  off_modal_ = 1 + 12 + 12 + 1;
  off_Q_ = off_modal_ + 2 * nm * nb;
  off_lb_ = off_Q_ + nm * nb + 1;
  off_ph_ = off_lb_ + kLbFields * r.size();
  off_lp_ = off_ph_ + (has_peters_he_ ? n_cos_ + n_sin_ + kPhScalars : 0);
  off_lift_ = off_lp_ + (has_peters_he_ ? r.size() + 1 : 0);
  off_tail_ = off_lift_ + (has_peters_he_ ? r.size() + 1 : 0);
  off_pub_ = off_tail_ + 1;
  off_before_ = off_pub_ + PublishedLoads::kSize;
  size_ = off_before_ + 7;

  // The frame-0 outputs: the loads of the initial state, as the first step will compute them (on a copy).
  aircraft::AircraftState probe = initial_;
  aircraft::AircraftWorkspace ws(*model_);
  const aircraft::AircraftOutputs out =
      aircraft::aircraft_loads_frame(*model_, initial_controls_, Eigen::Vector3d::Zero(), model_->dt_s(), probe, ws);
  initial_published_ = published_loads(*model_, out);
  published_ = initial_published_;
}

exec::ControlInputs AircraftFrameModel::initial_controls() const {
  return {initial_controls_.collective_pct, initial_controls_.longitudinal_pct, initial_controls_.lateral_pct,
          initial_controls_.pedal_pct};
}

void AircraftFrameModel::reset() {
  state_ = initial_;
  published_ = initial_published_;
}

void AircraftFrameModel::step(const exec::ControlInputs& u, double, double dt_s) {
  const aircraft::PilotControls pc{u.collective_pct, u.longitudinal_pct, u.lateral_pct, u.pedal_pct};
  const aircraft::AircraftOutputs out = aircraft::aircraft_step(*model_, pc, Eigen::Vector3d::Zero(), dt_s, state_, ws_);
  published_ = published_loads(*model_, out);
  check_finite_after_step();
}

void AircraftFrameModel::check_finite_after_step() const {
  const aircraft::AircraftState& s = state_;
  const char* what = nullptr;
  if (!(s.body.uvw_m_s.allFinite() && s.body.pqr_rad_s.allFinite() && s.body.euler_rad.allFinite() &&
        s.body.position_ned_m.allFinite()))
    what = "rigid-body state";
  else if (!(s.last_rates.uvw_dot_m_s2.allFinite() && s.last_rates.pqr_dot_rad_s2.allFinite() &&
             s.last_rates.euler_dot_rad_s.allFinite() && s.last_rates.position_dot_ned_m_s.allFinite()))
    what = "rigid-body rates";
  else if (!(std::isfinite(s.rotor.psi_rad) && s.rotor.modal.q.allFinite() && s.rotor.modal.q_dot.allFinite()))
    what = "blade modal coordinates";
  else if (has_peters_he_ && !(s.rotor.peters_he.alpha.allFinite() && s.rotor.peters_he.beta.allFinite() &&
                               std::isfinite(s.rotor.peters_he.lambda_m)))
    what = "Peters-He inflow states";
  else if (!std::isfinite(s.tail_rotor.lambda0))
    what = "tail-rotor inflow";
  else if (!finite(published_))
    what = "rotor loads";
  if (what) throw DivergenceError(fmt::format("{}: non-finite {} at t = {:.6f} s", name_, what, s.time_s));
}

void AircraftFrameModel::outputs(exec::VehicleOutputs& y) const {
  y = exec::VehicleOutputs{};
  const aircraft::RigidBodyState& b = state_.body;
  for (int i = 0; i < 3; ++i) {
    y.velocity_body_m_s[i] = b.uvw_m_s(i);
    y.rates_body_rad_s[i] = b.pqr_rad_s(i);
    y.euler_rad[i] = b.euler_rad(i);
    y.position_earth_m[i] = b.position_ned_m(i);
  }
  const PublishedLoads& p = published_;
  y.main_rotor_thrust_N = p.thrust_N;
  y.main_rotor_torque_N_m = p.torque_N_m;
  y.main_rotor_power_W = p.power_W;
  y.tail_rotor_thrust_N = p.tail_thrust_N;
  y.tail_rotor_torque_N_m = p.tail_torque_N_m;
  y.inflow_mean = p.lambda_mean;
  y.flap_mbc_rad = p.flap_mbc_rad;
  y.lag_mbc_rad = p.lag_mbc_rad;
  y.hub_force_body_N = p.hub_force_body_N;
  y.hub_moment_body_N_m = p.hub_moment_body_N_m;
  // Blade 1's moments at the stations, curvature form (eq 79) of the state's modal coordinates.
  rotor::blade_moments_from_curvature(moments_model_, state_.rotor.modal, moments_);
  y.n_load_stations = moments_model_.n_stations;
  for (int s = 0; s < moments_model_.n_stations; ++s) {
    const Eigen::Vector3d& M = moments_.curvature_A[static_cast<std::size_t>(s)];  // blade 0
    y.station_r_m[s] = moments_model_.stations_m[static_cast<std::size_t>(s)];
    y.flap_bending_N_m[s] = rotor::flap_bending_N_m(M);
    y.lag_bending_N_m[s] = rotor::lag_bending_N_m(M);
    y.torsion_N_m[s] = rotor::torsion_N_m(M);
  }
}

void AircraftFrameModel::do_save_state(std::span<double> x) const {
  const aircraft::AircraftState& s = state_;
  std::size_t k = 0;
  x[k++] = s.time_s;
  for (const Eigen::Vector3d* v : {&s.body.uvw_m_s, &s.body.pqr_rad_s, &s.body.euler_rad, &s.body.position_ned_m})
    for (int i = 0; i < 3; ++i) x[k++] = (*v)(i);
  for (const Eigen::Vector3d* v : {&s.last_rates.uvw_dot_m_s2, &s.last_rates.pqr_dot_rad_s2, &s.last_rates.euler_dot_rad_s,
                                   &s.last_rates.position_dot_ned_m_s})
    for (int i = 0; i < 3; ++i) x[k++] = (*v)(i);
  x[k++] = s.rotor.psi_rad;
  for (const Eigen::MatrixXd* m : {&s.rotor.modal.q, &s.rotor.modal.q_dot, &s.rotor.Q_previous})
    for (Eigen::Index i = 0; i < m->size(); ++i) x[k++] = m->data()[i];
  x[k++] = s.rotor.has_Q_previous ? 1.0 : 0.0;
  for (std::size_t e = 0; e < s.rotor.lb.size(); ++e, k += kLbFields) lb_to(s.rotor.lb.state(e), &x[k]);
  if (has_peters_he_) {
    const inflow::PetersHeState& ph = s.rotor.peters_he;
    for (Eigen::Index i = 0; i < ph.alpha.size(); ++i) x[k++] = ph.alpha(i);
    for (Eigen::Index i = 0; i < ph.beta.size(); ++i) x[k++] = ph.beta(i);
    x[k++] = ph.lambda_m;
    x[k++] = ph.distortion.skew_x;
    x[k++] = ph.distortion.spacing_s;
    x[k++] = ph.distortion.kappa_c;
    x[k++] = ph.distortion.kappa_s;
    x[k++] = ph.skew_factored;
    x[k++] = ph.factored ? 1.0 : 0.0;
    x[k++] = static_cast<double>(ph.mass_flow_floor_count);
    x[k++] = static_cast<double>(ph.skew_clamp_count);
    x[k++] = static_cast<double>(ph.curvature_floor_count);
    for (Eigen::Index i = 0; i < s.rotor.lambda_previous.size(); ++i) x[k++] = s.rotor.lambda_previous.data()[i];
    x[k++] = s.rotor.has_lambda_previous ? 1.0 : 0.0;
    for (Eigen::Index i = 0; i < s.rotor.lift_previous_N_m.size(); ++i) x[k++] = s.rotor.lift_previous_N_m.data()[i];
    x[k++] = s.rotor.has_lift_previous ? 1.0 : 0.0;
  }
  x[k++] = s.tail_rotor.lambda0;
  published_to(published_, &x[k]);
  k += PublishedLoads::kSize;
  for (const Eigen::Vector3d* v : {&s.uvw_dot_before_m_s2, &s.pqr_dot_before_rad_s2})
    for (int i = 0; i < 3; ++i) x[k++] = (*v)(i);
  x[k++] = s.has_rates_before ? 1.0 : 0.0;
}

void AircraftFrameModel::do_restore_state(std::span<const double> x) {
  // Check first (nothing changes on a refusal): flags 0 or 1, counters whole numbers in [0, 2^53].
  const auto refuse = [&](std::size_t i, const char* expected) {
    throw InputError(fmt::format("{} state: expected {} at index {} ({}), got {:.17g}", name_, expected, i,
                                 state_label(i), x[i]));
  };
  const auto flag = [&](std::size_t i) {
    if (x[i] != 0.0 && x[i] != 1.0) refuse(i, "a flag, 0 or 1,");
  };
  flag(off_Q_ + static_cast<std::size_t>(state_.rotor.Q_previous.size()));
  if (has_peters_he_) {
    const std::size_t s0 = off_ph_ + n_cos_ + n_sin_;
    flag(s0 + 6);
    for (std::size_t i = s0 + 7; i < s0 + 10; ++i)
      if (!(x[i] >= 0.0 && x[i] <= 9007199254740992.0 && x[i] == std::floor(x[i]))) refuse(i, "a whole count >= 0");
    flag(off_lift_ - 1);  // has_lambda_previous
    flag(off_tail_ - 1);  // has_lift_previous
  }
  flag(size_ - 1);  // has_rates_before

  aircraft::AircraftState& s = state_;
  std::size_t k = 0;
  s.time_s = x[k++];
  for (Eigen::Vector3d* v : {&s.body.uvw_m_s, &s.body.pqr_rad_s, &s.body.euler_rad, &s.body.position_ned_m})
    for (int i = 0; i < 3; ++i) (*v)(i) = x[k++];
  for (Eigen::Vector3d* v : {&s.last_rates.uvw_dot_m_s2, &s.last_rates.pqr_dot_rad_s2, &s.last_rates.euler_dot_rad_s,
                             &s.last_rates.position_dot_ned_m_s})
    for (int i = 0; i < 3; ++i) (*v)(i) = x[k++];
  s.rotor.psi_rad = x[k++];
  for (Eigen::MatrixXd* m : {&s.rotor.modal.q, &s.rotor.modal.q_dot, &s.rotor.Q_previous})
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = x[k++];
  s.rotor.has_Q_previous = x[k++] == 1.0;
  for (std::size_t e = 0; e < s.rotor.lb.size(); ++e, k += kLbFields) s.rotor.lb.set_state(e, lb_from(&x[k]));
  if (has_peters_he_) {
    inflow::PetersHeState& ph = s.rotor.peters_he;
    for (Eigen::Index i = 0; i < ph.alpha.size(); ++i) ph.alpha(i) = x[k++];
    for (Eigen::Index i = 0; i < ph.beta.size(); ++i) ph.beta(i) = x[k++];
    ph.lambda_m = x[k++];
    ph.distortion.skew_x = x[k++];
    ph.distortion.spacing_s = x[k++];
    ph.distortion.kappa_c = x[k++];
    ph.distortion.kappa_s = x[k++];
    ph.skew_factored = x[k++];
    ph.factored = x[k++] == 1.0;
    ph.mass_flow_floor_count = static_cast<std::uint64_t>(x[k++]);
    ph.skew_clamp_count = static_cast<std::uint64_t>(x[k++]);
    ph.curvature_floor_count = static_cast<std::uint64_t>(x[k++]);
    for (Eigen::Index i = 0; i < s.rotor.lambda_previous.size(); ++i) s.rotor.lambda_previous.data()[i] = x[k++];
    s.rotor.has_lambda_previous = x[k++] == 1.0;
    for (Eigen::Index i = 0; i < s.rotor.lift_previous_N_m.size(); ++i) s.rotor.lift_previous_N_m.data()[i] = x[k++];
    s.rotor.has_lift_previous = x[k++] == 1.0;
  }
  s.tail_rotor.lambda0 = x[k++];
  published_ = published_from(&x[k]);
  k += PublishedLoads::kSize;
  for (Eigen::Vector3d* v : {&s.uvw_dot_before_m_s2, &s.pqr_dot_before_rad_s2})
    for (int i = 0; i < 3; ++i) (*v)(i) = x[k++];
  s.has_rates_before = x[k++] == 1.0;
}

std::string AircraftFrameModel::state_label(std::size_t i) const {
  if (i >= size_) return {};
  if (i == 0) return "time_s";
  if (i < 13) return fmt::format("body.{}[{}]", kBodyNames[(i - 1) / 3], (i - 1) % 3);
  if (i < 25) return fmt::format("last_rates.{}[{}]", kRateNames[(i - 13) / 3], (i - 13) % 3);
  if (i == 25) return "rotor.psi_rad";
  const rotor::RotorModel& r = *model_->rotor;
  const std::size_t nm = static_cast<std::size_t>(r.modal.n_modes());
  const auto mode_name = [&](std::size_t j) {
    static constexpr const char* dof[3] = {"flap", "lag", "torsion"};
    for (int d = 0; d < 3; ++d)
      if (static_cast<int>(j) >= r.modal.first[d] && static_cast<int>(j) < r.modal.first[d] + r.modal.count[d])
        return fmt::format("{} {}", dof[d], static_cast<int>(j) - r.modal.first[d] + 1);
    return fmt::format("mode {}", j);
  };
  if (i < off_Q_ + nm * static_cast<std::size_t>(r.n_blades())) {
    const bool in_Q = i >= off_Q_;
    const std::size_t base = in_Q ? off_Q_ : off_modal_;
    const std::size_t block = nm * static_cast<std::size_t>(r.n_blades());
    const std::size_t j = (i - base) % block;
    const char* what = in_Q ? "rotor.Q_previous" : (i - base) / block == 0 ? "rotor.modal.q" : "rotor.modal.q_dot";
    return fmt::format("{}[{}, blade {}]", what, mode_name(j % nm), j / nm + 1);
  }
  if (i < off_lb_) return "rotor.has_Q_previous";
  if (i < off_ph_) {
    const std::size_t e = (i - off_lb_) / kLbFields, f = (i - off_lb_) % kLbFields;
    const std::size_t ne = static_cast<std::size_t>(r.n_elements());
    return fmt::format("rotor.lb[blade {}, element {}].{}", e / ne + 1, e % ne + 1, kLbNames[f]);
  }
  if (i >= off_lp_ && i < off_lift_) {
    if (i == off_lift_ - 1) return "rotor.has_lambda_previous";
    const std::size_t j = i - off_lp_, ne = static_cast<std::size_t>(r.n_elements());
    return fmt::format("rotor.lambda_previous[blade {}, element {}]", j / ne + 1, j % ne + 1);
  }
  if (i >= off_lift_ && i < off_tail_) {
    if (i == off_tail_ - 1) return "rotor.has_lift_previous";
    const std::size_t j = i - off_lift_, ne = static_cast<std::size_t>(r.n_elements());
    return fmt::format("rotor.lift_previous_N_m[blade {}, element {}]", j / ne + 1, j % ne + 1);
  }
  if (i < off_tail_) {
    const std::size_t j = i - off_ph_;
    if (j < n_cos_) return fmt::format("rotor.peters_he.alpha[{}]", j);
    if (j < n_cos_ + n_sin_) return fmt::format("rotor.peters_he.beta[{}]", j - n_cos_);
    return fmt::format("rotor.peters_he.{}", kPhScalarNames[j - n_cos_ - n_sin_]);
  }
  if (i == off_tail_) return "tail_rotor.lambda0";
  if (i < off_before_) return fmt::format("published.{}", kPublishedNames[i - off_pub_]);
  if (i + 1 == size_) return "has_rates_before";
  return fmt::format("rates_before.{}[{}]", kRateNames[(i - off_before_) / 3], (i - off_before_) % 3);
}

}  // namespace rotorsim::flight
