// Recorder thread: applied-input log and traj.csv writer (see recorder.hpp).
#include "rotorsim/exec/recorder.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace rotorsim::exec {

const char* trajectory_csv_header() {
  return "frame,time_s,u_m_s,v_m_s,w_m_s,p_rad_s,q_rad_s,r_rad_s,phi_rad,theta_rad,psi_rad,"
         "north_m,east_m,down_m,collective_pct,longitudinal_pct,lateral_pct,pedal_pct,controls_sequence,"
         "controls_source,main_rotor_thrust_N,main_rotor_torque_N_m,main_rotor_power_W,tail_rotor_thrust_N,"
         "inflow_mean,hub_Fx_N,hub_Fy_N,hub_Fz_N,hub_L_N_m,hub_M_N_m,hub_N_N_m,input_stale,held";
}

std::string trajectory_csv_row(const StateRecord& r, std::int64_t period_ns) {
  fmt::memory_buffer b;
  // 17 significant digits round-trip a double: equal rows mean equal states.
  auto out = std::back_inserter(b);
  fmt::format_to(out, "{},{:.17g}", r.frame, static_cast<double>(r.frame) * static_cast<double>(period_ns) * 1e-9);
  for (const auto* a : {&r.y.velocity_body_m_s, &r.y.rates_body_rad_s, &r.y.euler_rad, &r.y.position_earth_m})
    for (double v : *a) fmt::format_to(out, ",{:.17g}", v);
  const ControlInputs& u = r.input.values;
  fmt::format_to(out, ",{:.17g},{:.17g},{:.17g},{:.17g},{},{}", u.collective_pct, u.longitudinal_pct, u.lateral_pct,
                 u.pedal_pct, r.input.sequence, r.input.source_id);
  fmt::format_to(out, ",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", r.y.main_rotor_thrust_N, r.y.main_rotor_torque_N_m,
                 r.y.main_rotor_power_W, r.y.tail_rotor_thrust_N, r.y.inflow_mean);
  for (const auto* a : {&r.y.hub_force_body_N, &r.y.hub_moment_body_N_m})
    for (double v : *a) fmt::format_to(out, ",{:.17g}", v);
  fmt::format_to(out, ",{},{}\n", r.input_stale ? 1 : 0, r.held ? 1 : 0);
  return fmt::to_string(b);
}

Recorder::Recorder(Executive& exec, const std::string& input_log_path, const InputLogHeader& header,
                   const std::string& trajectory_path)
    : exec_(exec), traj_path_(trajectory_path) {
  if (!input_log_path.empty()) inputs_log_ = std::make_unique<InputLogWriter>(input_log_path, header);
  if (!trajectory_path.empty()) {
    traj_ = std::fopen(trajectory_path.c_str(), "w");
    if (!traj_) throw InputError(fmt::format("{}: cannot create the trajectory file: {}", trajectory_path, std::strerror(errno)));
    const std::string h = std::string(trajectory_csv_header()) + "\n";
    std::fwrite(h.data(), 1, h.size(), traj_);
    hash_.add(h.data(), h.size());
  }
}

Recorder::~Recorder() {
  if (thread_.joinable()) {
    stop_.store(true);
    thread_.join();
  }
  if (traj_) std::fclose(traj_);
}

void Recorder::start() {
  thread_ = std::thread([this] { loop(); });
}

bool Recorder::drain() {
  bool any = false;
  AppliedInput a;
  while (exec_.input_record().try_pop(a)) {
    if (inputs_log_) inputs_log_->write(a);
    ++inputs_;
    any = true;
  }
  StateRecord r;
  while (exec_.trajectory_record().try_pop(r)) {
    if (traj_) {
      const std::string row = trajectory_csv_row(r, exec_.settings().pacing.frame_period_ns);
      std::fwrite(row.data(), 1, row.size(), traj_);
      hash_.add(row.data(), row.size());
    }
    ++rows_;
    any = true;
  }
  return any;
}

void Recorder::loop() {
  while (!stop_.load(std::memory_order_relaxed)) {
    if (!drain()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Recorder::finish(std::int64_t end_frame, const std::string& reason) {
  if (finished_) return;
  finished_ = true;
  if (thread_.joinable()) {
    stop_.store(true);
    thread_.join();
  }
  drain();
  if (inputs_log_) inputs_log_->finish(end_frame, reason);
  if (traj_) {
    std::fclose(traj_);
    traj_ = nullptr;
  }
}

}  // namespace rotorsim::exec
