// LCM bridge thread (see lcm_bridge.hpp): decode/validate controls in, encode/publish queued records out.
#include "rotorsim/exec/lcm_bridge.hpp"

#include <rotorsim_lcm/rotorsim_blade_loads_t.hpp>
#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_exec_stats_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <thread>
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

namespace {
std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

LcmBridge::LcmBridge(const LcmBridgeSettings& s, Executive& exec, InputLatch& latch)
    : s_(s), exec_(exec), latch_(latch) {
  if (const std::string p = config::lcm_url_problem(s.url); !p.empty())
    throw InputError(fmt::format("LCM URL '{}': expected {}", s.url, p));
  handler_ = std::make_unique<Handler>(Handler{this});
  rotorsim_lcm::rotorsim_state_t st;
  rotorsim_lcm::rotorsim_exec_stats_t ss;
  rotorsim_lcm::rotorsim_blade_loads_t bl;
  rotorsim_lcm::rotorsim_controls_t ct;
  buffer_size_ = static_cast<std::size_t>(
      std::max({st.getEncodedSize(), ss.getEncodedSize(), bl.getEncodedSize(), ct.getEncodedSize()}));
  buffer_ = std::make_unique<unsigned char[]>(buffer_size_);
  if (open()) return;
  const bool udpm = s.url.rfind("udpm", 0) == 0;
  const std::string why = fmt::format(
      "LCM URL '{}': expected LCM to start, got a failure{}", s.url,
      udpm ? fmt::format(" (most often no multicast route; enable loopback multicast with: {})", kMulticastRouteFix) : "");
  if (!s.retry_unavailable) throw LcmUnavailable(why);
  fmt::print(s.messages, "rotorsim: warning: {}; flying on without LCM, retrying every {:g} s (or pass --lcm none)\n",
             why, s.retry_interval_s);
  std::fflush(s.messages);
  lost_ = true;
  lost_events_.fetch_add(1, std::memory_order_relaxed);
  lost_since_ns_ = steady_ns();
  next_retry_ns_ = lost_since_ns_ + static_cast<std::int64_t>(s.retry_interval_s * 1e9);
}

bool LcmBridge::open() {
  if (s_.faults && s_.faults->down.load(std::memory_order_relaxed)) return false;
  auto l = std::make_unique<lcm::LCM>(s_.url);
  // good() can be true without a usable descriptor (tcpq:// to a closed port): LCM's select() on -1 would abort.
  if (!l->good() || l->getFileno() < 0) return false;
  if (s_.subscribe_controls) {
    lcm::Subscription* sub = l->subscribe(s_.channels.controls, &Handler::handle, handler_.get());
    // LCM 1.3 keeps 30 undelivered messages per subscription by default and drops the rest silently.
    sub->setQueueCapacity(s_.queue_capacity);
  }
  lcm_ = std::move(l);
  open_.store(true, std::memory_order_release);
  return true;
}

void LcmBridge::note_publish(bool ok, const std::string& channel) {
  if (ok) {
    published_.fetch_add(1, std::memory_order_relaxed);
    if (lost_) {
      lost_ = false;
      recoveries_.fetch_add(1, std::memory_order_relaxed);
      fmt::print(s_.messages, "rotorsim: LCM is back after {:.1f} s: publishing again ({} publications lost so far)\n",
                 static_cast<double>(steady_ns() - lost_since_ns_) * 1e-9, publish_failures_.load());
      std::fflush(s_.messages);
    }
    return;
  }
  publish_failures_.fetch_add(1, std::memory_order_relaxed);
  if (!lost_) {
    lost_ = true;
    lost_since_ns_ = steady_ns();
    lost_events_.fetch_add(1, std::memory_order_relaxed);
    fmt::print(s_.messages, "rotorsim: warning: LCM lost (publishing on {} failed); flying on, publications are "
               "dropped and counted until it returns\n", channel);
    std::fflush(s_.messages);
  }
}

void LcmBridge::discard() {
  // LCM is down: empty the queues so they hold fresh data when it returns; each record is a lost publication.
  std::int64_t n = 0;
  AppliedInput a;
  while (exec_.applied_out().try_pop(a)) ++n;
  StateRecord r;
  while (exec_.state_out().try_pop(r)) ++n;
  while (exec_.blade_loads_out().try_pop(r)) ++n;
  StatsSnapshot st;
  while (exec_.stats_out().try_pop(st)) ++n;
  publish_failures_.fetch_add(n, std::memory_order_relaxed);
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
  // A source numbers its messages: a jump means messages lost before they reached us (an LCM queue overflow).
  int i = 0;
  while (i < n_sources_ && sources_[i].source != c.source_id) ++i;
  if (i < n_sources_) {
    if (c.sequence > sources_[i].last + 1) sequence_gaps_.fetch_add(c.sequence - sources_[i].last - 1, std::memory_order_relaxed);
    sources_[i].last = c.sequence;
  } else if (n_sources_ < static_cast<int>(sources_.size())) {
    sources_[n_sources_++] = {c.source_id, c.sequence};
  }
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
    if (n <= 0) return;
    const bool down = s_.faults && s_.faults->down.load(std::memory_order_relaxed);
    note_publish(!down && lcm_->publish(channel, buffer_.get(), static_cast<unsigned>(n)) == 0, channel);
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
      std::fprintf(s_.messages, "rotorsim: warning: no control input for more than %g s: holding the last input\n",
                   s_.input_timeout_s);
    if (!r.input_stale && stale_warned_) std::fprintf(s_.messages, "rotorsim: control input resumed\n");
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
    if (!lcm_) {
      // Unavailable since start: retry now and then; meanwhile the frame keeps flying and nothing piles up.
      if (steady_ns() >= next_retry_ns_) {
        if (open()) {
          fmt::print(s_.messages, "rotorsim: LCM started on '{}' after {:.1f} s: publishing ({} publications lost "
                     "before)\n", s_.url, static_cast<double>(steady_ns() - lost_since_ns_) * 1e-9,
                     publish_failures_.load());
          std::fflush(s_.messages);
          lost_ = false;
          recoveries_.fetch_add(1, std::memory_order_relaxed);
          continue;
        }
        next_retry_ns_ = steady_ns() + static_cast<std::int64_t>(s_.retry_interval_s * 1e9);
      }
      discard();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    lcm_->handleTimeout(1);  // ms; returns at once when a message was handled
    drain();
  }
  if (!lcm_) {
    discard();
    return;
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
