// LCM bridge thread (see lcm_bridge.hpp): decode/validate controls in, encode/publish queued records out.
#include "rotorsim/exec/lcm_bridge.hpp"

#include <rotorsim_lcm/rotorsim_blade_loads_t.hpp>
#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_exec_stats_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rotorsim::exec {

struct LcmBridge::Handler {
  LcmBridge* bridge;
  void handle(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    bridge->on_controls(rbuf->data, rbuf->data_size);
  }
};

LcmBridge::LcmBridge(const LcmBridgeSettings& s, Executive& exec, InputLatch& latch)
    : s_(s), exec_(exec), latch_(latch) {
  if (const std::string p = config::lcm_url_problem(s.url); !p.empty())
    throw InputError(fmt::format("LCM URL '{}': expected {}", s.url, p));
  lcm_ = std::make_unique<lcm::LCM>(s.url);
  if (!lcm_->good()) {
    lcm_.reset();
    const bool udpm = s.url.rfind("udpm", 0) == 0;
    throw LcmUnavailable(fmt::format(
        "LCM URL '{}': expected LCM to start, got a failure{}", s.url,
        udpm ? fmt::format(" (most often no multicast route; enable loopback multicast with: {})", kMulticastRouteFix)
             : ""));
  }
  handler_ = std::make_unique<Handler>(Handler{this});
  if (s.subscribe_controls) {
    lcm::Subscription* sub = lcm_->subscribe(s.channels.controls, &Handler::handle, handler_.get());
    // LCM 1.3 keeps 30 undelivered messages per subscription by default and drops the rest silently.
    sub->setQueueCapacity(s.queue_capacity);
  }
  rotorsim_lcm::rotorsim_state_t st;
  rotorsim_lcm::rotorsim_exec_stats_t ss;
  rotorsim_lcm::rotorsim_blade_loads_t bl;
  rotorsim_lcm::rotorsim_controls_t ct;
  buffer_size_ = static_cast<std::size_t>(
      std::max({st.getEncodedSize(), ss.getEncodedSize(), bl.getEncodedSize(), ct.getEncodedSize()}));
  buffer_ = std::make_unique<unsigned char[]>(buffer_size_);
}

LcmBridge::~LcmBridge() { stop(); }

void LcmBridge::start() {
  stop_.store(false);
  thread_ = std::thread([this] { loop(); });
}

void LcmBridge::stop() {
  if (!thread_.joinable()) return;
  stop_.store(true);
  thread_.join();
}

void LcmBridge::on_controls(const void* data, std::uint32_t size) {
  ControlCommand c;
  bool clamped = false;
  if (!decode_controls(data, size, c, clamped)) {
    malformed_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (clamped) clamped_.fetch_add(1, std::memory_order_relaxed);
  latch_.offer(c);
}

namespace {
template <std::size_t N>
void copy_array(double (&dst)[N], const std::array<double, N>& src) {
  std::copy(src.begin(), src.end(), dst);
}
}  // namespace

void LcmBridge::drain() {
  const auto fp = static_cast<std::int64_t>(s_.config_fingerprint);
  const double period_s = static_cast<double>(exec_.settings().pacing.frame_period_ns) * 1e-9;
  // LCM's utime (microseconds) of frame k: k x period, from the integer frame clock.
  auto utime_of = [&](auto frame) { return frame * exec_.settings().pacing.frame_period_ns / 1000; };
  auto publish = [&](const std::string& channel, const auto& msg) {
    const int n = msg.encode(buffer_.get(), 0, static_cast<int>(buffer_size_));
    if (n > 0 && lcm_->publish(channel, buffer_.get(), static_cast<unsigned>(n)) == 0)
      published_.fetch_add(1, std::memory_order_relaxed);
  };
  AppliedInput a;
  while (exec_.applied_out().try_pop(a)) {
    rotorsim_lcm::rotorsim_controls_t m;
    m.sequence = a.sequence;
    m.source_id = a.source_id;
    m.collective_pct = a.values.collective_pct;
    m.longitudinal_pct = a.values.longitudinal_pct;
    m.lateral_pct = a.values.lateral_pct;
    m.pedal_pct = a.values.pedal_pct;
    m.apply_frame = a.frame;
    m.config_fingerprint = fp;
    publish(s_.channels.applied_controls, m);
  }
  StateRecord r;
  while (exec_.state_out().try_pop(r)) {
    rotorsim_lcm::rotorsim_state_t m;
    m.frame = r.frame;
    m.utime = utime_of(r.frame);
    m.time_s = static_cast<double>(r.frame) * period_s;
    m.config_fingerprint = fp;
    copy_array(m.velocity_body_m_s, r.y.velocity_body_m_s);
    copy_array(m.rates_body_rad_s, r.y.rates_body_rad_s);
    copy_array(m.euler_rad, r.y.euler_rad);
    copy_array(m.position_earth_m, r.y.position_earth_m);
    m.controls_pct[0] = r.input.values.collective_pct;
    m.controls_pct[1] = r.input.values.longitudinal_pct;
    m.controls_pct[2] = r.input.values.lateral_pct;
    m.controls_pct[3] = r.input.values.pedal_pct;
    m.controls_sequence = r.input.sequence;
    m.controls_source = r.input.source_id;
    m.main_rotor_thrust_N = r.y.main_rotor_thrust_N;
    m.main_rotor_torque_N_m = r.y.main_rotor_torque_N_m;
    m.main_rotor_power_W = r.y.main_rotor_power_W;
    m.tail_rotor_thrust_N = r.y.tail_rotor_thrust_N;
    m.tail_rotor_torque_N_m = r.y.tail_rotor_torque_N_m;
    m.inflow_mean = r.y.inflow_mean;
    copy_array(m.flap_mbc_rad, r.y.flap_mbc_rad);
    copy_array(m.lag_mbc_rad, r.y.lag_mbc_rad);
    copy_array(m.hub_force_body_N, r.y.hub_force_body_N);
    copy_array(m.hub_moment_body_N_m, r.y.hub_moment_body_N_m);
    m.input_stale = r.input_stale ? 1 : 0;
    m.held = r.held ? 1 : 0;
    publish(s_.channels.state, m);
    if (s_.warn_on_stale && r.input_stale && !stale_warned_)
      std::fprintf(stderr, "rotorsim: warning: no control input for more than %g s: holding the last input\n",
                   s_.input_timeout_s);
    if (!r.input_stale && stale_warned_) std::fprintf(stderr, "rotorsim: control input resumed\n");
    stale_warned_ = r.input_stale;
  }
  while (exec_.blade_loads_out().try_pop(r)) {
    rotorsim_lcm::rotorsim_blade_loads_t m;
    m.frame = r.frame;
    m.utime = utime_of(r.frame);
    m.n_stations = r.y.n_load_stations;
    copy_array(m.station_r_m, r.y.station_r_m);
    copy_array(m.flap_bending_N_m, r.y.flap_bending_N_m);
    copy_array(m.lag_bending_N_m, r.y.lag_bending_N_m);
    copy_array(m.torsion_N_m, r.y.torsion_N_m);
    publish(s_.channels.blade_loads, m);
  }
  StatsSnapshot s;
  while (exec_.stats_out().try_pop(s)) {
    rotorsim_lcm::rotorsim_exec_stats_t m;
    m.frame = s.frame;
    m.utime = utime_of(s.frame);
    m.frame_period_s = s.frame_period_s;
    m.compute_p50_s = s.compute_p50_s;
    m.compute_p99_s = s.compute_p99_s;
    m.compute_p999_s = s.compute_p999_s;
    m.compute_max_s = s.compute_max_s;
    m.lateness_p50_s = s.lateness_p50_s;
    m.lateness_p99_s = s.lateness_p99_s;
    m.lateness_p999_s = s.lateness_p999_s;
    m.lateness_max_s = s.lateness_max_s;
    m.overruns = s.overruns;
    m.longest_overrun_streak = s.longest_overrun_streak;
    m.skipped_slots = s.skipped_slots;
    m.time_ratio = s.time_ratio;
    m.pacing_ratio = s.pacing_ratio;
    m.inputs_received = s.inputs_received;
    m.inputs_malformed = s.inputs_malformed;
    m.inputs_clamped = s.inputs_clamped;
    m.inputs_coalesced = s.inputs_coalesced;
    m.input_stale = s.input_stale ? 1 : 0;
    m.held = s.held ? 1 : 0;
    publish(s_.channels.stats, m);
  }
}

void LcmBridge::loop() {
  while (!stop_.load(std::memory_order_relaxed)) {
    lcm_->handleTimeout(1);  // ms; returns at once when a message was handled
    drain();
  }
  // Deliver what is still pending on the subscription, then publish the rest of the queues, then
  // deliver those last messages to in-process subscribers (memq://, loggers in the same process).
  while (lcm_->handleTimeout(0) > 0) {
  }
  drain();
  while (lcm_->handleTimeout(0) > 0) {
  }
}

}  // namespace rotorsim::exec
