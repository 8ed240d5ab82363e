// The executive's frame loop (see executive.hpp): a fixed sequence per frame, readable top to bottom.
#include "rotorsim/exec/executive.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace rotorsim::exec {

Executive::Executive(FrameModel& model, Clock& clock, InputLatch& latch, const ExecutiveSettings& s)
    : model_(model), clock_(clock), latch_(latch), settings_(s), scheduler_(s.pacing),
      stale_after_frames_(static_cast<std::int64_t>(std::ceil(s.input_timeout_s * 1e9 /
                                                               static_cast<double>(s.pacing.frame_period_ns)))),
      state_out_(s.queue_capacity), blade_loads_out_(s.queue_capacity / 8 + 1), trajectory_record_(s.queue_capacity),
      applied_out_(s.queue_capacity), input_record_(s.queue_capacity), stats_out_(64) {
  record_wait_ns_ = s.record_wait_ns >= 0 ? s.record_wait_ns : s.pacing.mode == PacingMode::Fast ? 5'000'000'000 : 0;
  tasks_.add("state", s.state_every_frames, 0, &Executive::task_state, this);
  tasks_.add("blade_loads", s.blade_loads_every_frames, 0, &Executive::task_blade_loads, this);
  tasks_.add("stats", s.stats_every_frames, 0, &Executive::task_stats, this);
  tasks_.add("trajectory", s.trajectory_every_frames, 0, &Executive::task_trajectory, this);
}

template <class T>
void Executive::push_record(SpscQueue<T>& q, const T& v, bool& stalled) {
  // A paced frame never waits for the recorder: a full queue drops the record (counted; the input log then
  // ends "incomplete" and is not replayable). In fast mode the frame may wait up to record_wait_ns_ of wall
  // time (steady_clock: a fake clock does not move while we spin) so that a slow disk loses nothing.
  if (q.try_push(v)) {
    stalled = false;
    return;
  }
  // Once a wait has timed out the consumer is taken as stalled: later records drop at once (no 5 s per record)
  // until a push succeeds again.
  if (record_wait_ns_ > 0 && !stalled) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::nanoseconds(record_wait_ns_);
    do {
      std::this_thread::yield();
      if (q.try_push(v)) return;
    } while (std::chrono::steady_clock::now() < until);
    stalled = true;
  }
  ++record_drops_;
}

namespace {
// The first non-finite or out-of-limit output; name and value (no allocation: string literals).
struct BadValue {
  const char* field = nullptr;
  int index = 0;
  double value = 0.0;
  bool finite_but_limit = false;
};
template <std::size_t N>
bool scan(const char* field, const std::array<double, N>& a, BadValue& b) {
  for (std::size_t i = 0; i < N; ++i)
    if (!std::isfinite(a[i])) {
      b = {field, static_cast<int>(i), a[i], false};
      return false;
    }
  return true;
}
bool scan(const char* field, double v, BadValue& b) {
  if (std::isfinite(v)) return true;
  b = {field, -1, v, false};
  return false;
}
bool outputs_finite(const VehicleOutputs& y, const ControlInputs& u, BadValue& b) {
  return scan("velocity_body_m_s", y.velocity_body_m_s, b) && scan("rates_body_rad_s", y.rates_body_rad_s, b) &&
         scan("euler_rad", y.euler_rad, b) && scan("position_earth_m", y.position_earth_m, b) &&
         scan("main_rotor_thrust_N", y.main_rotor_thrust_N, b) && scan("main_rotor_torque_N_m", y.main_rotor_torque_N_m, b) &&
         scan("main_rotor_power_W", y.main_rotor_power_W, b) && scan("tail_rotor_thrust_N", y.tail_rotor_thrust_N, b) &&
         scan("tail_rotor_torque_N_m", y.tail_rotor_torque_N_m, b) && scan("inflow_mean", y.inflow_mean, b) &&
         scan("flap_mbc_rad", y.flap_mbc_rad, b) && scan("lag_mbc_rad", y.lag_mbc_rad, b) &&
         scan("hub_force_body_N", y.hub_force_body_N, b) && scan("hub_moment_body_N_m", y.hub_moment_body_N_m, b) &&
         scan("station_r_m", y.station_r_m, b) && scan("flap_bending_N_m", y.flap_bending_N_m, b) &&
         scan("lag_bending_N_m", y.lag_bending_N_m, b) && scan("torsion_N_m", y.torsion_N_m, b) &&
         scan("controls.collective_pct", u.collective_pct, b) && scan("controls.longitudinal_pct", u.longitudinal_pct, b) &&
         scan("controls.lateral_pct", u.lateral_pct, b) && scan("controls.pedal_pct", u.pedal_pct, b);
}
}  // namespace

bool Executive::guard_ok(std::int64_t frame, RunResult& result) {
  if (!settings_.divergence_guard) return true;
  const VehicleOutputs& y = outputs_;
  BadValue b;
  bool ok = outputs_finite(y, latch_.current().values, b);
  double speed = 0.0;
  if (ok) {
    const auto& v = y.velocity_body_m_s;
    speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (speed > settings_.max_speed_m_s) {
      ok = false;
      b = {"|velocity_body_m_s|", -1, speed, true};
    }
    for (int i = 0; ok && i < 3; ++i)
      if (std::abs(y.rates_body_rad_s[i]) > settings_.max_rate_rad_s) {
        ok = false;
        b = {"rates_body_rad_s", i, y.rates_body_rad_s[i], true};
      }
  }
  if (ok) return true;
  // The run ends here: formatting may allocate.
  const std::string name = b.index >= 0 ? fmt::format("{}[{}]", b.field, b.index) : std::string(b.field);
  result.end = RunEnd::Diverged;
  result.diverged_by_guard = true;
  result.diverged_input = latch_.current();
  result.abort_reason =
      !b.finite_but_limit
          ? fmt::format("divergence guard: {} = {} (not finite) at frame {}", name, b.value, frame)
          : fmt::format("divergence guard: {} = {:.6g} {} at frame {}, beyond the physical limit {:g} {}", name, b.value,
                        b.field[0] == '|' ? "m/s" : "rad/s", frame,
                        b.field[0] == '|' ? settings_.max_speed_m_s : settings_.max_rate_rad_s,
                        b.field[0] == '|' ? "m/s (max_speed_m_s)" : "rad/s (max_rate_rad_s)");
  return false;
}

void Executive::make_record(std::int64_t frame, StateRecord& r) const {
  r.frame = frame;
  // The guard already asked the model for this frame's outputs (a function of the state alone): reuse them.
  if (frame == outputs_frame_) r.y = outputs_;
  else model_.outputs(r.y);
  r.input = latch_.current();
  r.input_stale = stale_;
  r.held = held_;
}

void Executive::snapshot(StatsSnapshot& s, bool running) const {
  stats_.fill(s, frame_.load(std::memory_order_relaxed), settings_.pacing.frame_period_ns,
              running ? clock_.now_ns() - wall_start_ns_ : 0);
  s.overruns = scheduler_.overruns();
  s.longest_overrun_streak = scheduler_.longest_streak();
  s.skipped_slots = scheduler_.skipped_slots();
  s.debt_clamps = scheduler_.debt_clamps();
  s.inputs_received = latch_.offered();
  s.inputs_coalesced = latch_.coalesced();
  s.inputs_late = latch_.late();
  s.inputs_malformed = malformed_ ? malformed_->load(std::memory_order_relaxed) : 0;
  s.inputs_clamped = clamped_ ? clamped_->load(std::memory_order_relaxed) : 0;
  s.publish_drops = publish_drops_;
  s.inputs_dropped = latch_.dropped();
  s.record_drops = record_drops_;
  s.input_stale = stale_;
  s.held = held_;
}

void Executive::task_state(void* self, std::int64_t frame) {
  auto* e = static_cast<Executive*>(self);
  if (!e->settings_.publish) return;
  e->make_record(frame, e->scratch_record_);
  if (!e->state_out_.try_push(e->scratch_record_)) ++e->publish_drops_;
}

void Executive::task_blade_loads(void* self, std::int64_t frame) {
  auto* e = static_cast<Executive*>(self);
  if (!e->settings_.publish) return;
  e->make_record(frame, e->scratch_record_);
  if (!e->blade_loads_out_.try_push(e->scratch_record_)) ++e->publish_drops_;
}

void Executive::task_stats(void* self, std::int64_t) {
  auto* e = static_cast<Executive*>(self);
  if (!e->settings_.publish) return;
  e->snapshot(e->scratch_stats_, true);
  if (!e->stats_out_.try_push(e->scratch_stats_)) ++e->publish_drops_;
}

void Executive::task_trajectory(void* self, std::int64_t frame) {
  auto* e = static_cast<Executive*>(self);
  if (!e->settings_.record_trajectory) return;
  e->make_record(frame, e->scratch_record_);
  e->push_record(e->trajectory_record_, e->scratch_record_, e->trajectory_stalled_);
}

void Executive::note_applied(const AppliedInput& a) {
  recent_[n_applied_ % kRecentInputs] = a;
  ++n_applied_;
}

std::vector<AppliedInput> Executive::recent_inputs() const {
  std::vector<AppliedInput> v;
  const std::uint64_t n = std::min<std::uint64_t>(n_applied_, kRecentInputs);
  for (std::uint64_t i = n_applied_ - n; i < n_applied_; ++i) v.push_back(recent_[i % kRecentInputs]);
  return v;
}

void Executive::hold_loop() {
  // Simulated time is frozen; wall time passes in steps of one frame period and is not counted in
  // the pacing ratio. Leaving hold re-anchors the schedule so no catch-up burst follows.
  held_ = true;
  if (settings_.publish) {
    make_record(frame_.load(std::memory_order_relaxed), scratch_record_);
    if (!state_out_.try_push(scratch_record_)) ++publish_drops_;
  }
  const auto step_ns = static_cast<std::int64_t>(scheduler_.wall_period_ns());
  while (hold_request_.load(std::memory_order_relaxed) && !stop_.load(std::memory_order_relaxed))
    clock_.sleep_until_ns(clock_.now_ns() + step_ns);
  held_ = false;
}

RunResult Executive::run(std::int64_t n_frames) {
  RunResult result;
  // --- start-up (may allocate) ---------------------------------------------------------------------
  model_.reset();
  std::int64_t k = 0;
  frame_.store(0, std::memory_order_relaxed);
  AppliedInput applied;
  if (!latch_.latch(0, applied)) applied = latch_.current();
  n_applied_ = 0;
  record_drops_ = 0;
  trajectory_stalled_ = inputs_stalled_ = false;
  outputs_frame_ = -1;
  note_applied(applied);
  // The initial state through the same guard (a model may start from a non-finite or absurd state).
  model_.outputs(outputs_);
  outputs_frame_ = 0;
  if (!guard_ok(0, result)) {
    result.frames = 0;
    snapshot(result.stats, false);
    return result;
  }
  if (settings_.record_inputs) push_record(input_record_, applied, inputs_stalled_);
  if (settings_.publish && !applied_out_.try_push(applied)) ++publish_drops_;
  tasks_.run_due(0);  // the initial state at frame 0
  wall_start_ns_ = clock_.now_ns();
  scheduler_.anchor(0, wall_start_ns_);
  bool first = true;

  // --- frames (no allocation, no lock, no I/O) ------------------------------------------------------
  while (k < n_frames) {
    if (stop_.load(std::memory_order_relaxed)) {
      result.end = RunEnd::Stopped;
      break;
    }
    // 1. Wait for the frame's start on the absolute schedule.
    std::int64_t lateness = scheduler_.wait_for(k, clock_);
    // A hold starts at a frame boundary (after the previous frame's whole slot) and re-anchors the
    // schedule when it ends, so held wall time is neither paced nor caught up.
    if (hold_request_.load(std::memory_order_relaxed)) {
      stats_.add_wall_ns(clock_.now_ns() - wall_start_ns_);
      hold_loop();
      wall_start_ns_ = clock_.now_ns();
      scheduler_.anchor(k, wall_start_ns_);
      lateness = 0;
      if (stop_.load(std::memory_order_relaxed)) {
        result.end = RunEnd::Stopped;
        break;
      }
    }
    const std::int64_t t_start = clock_.now_ns();
    // 2. Controls due at this frame (frame 0 was latched at start-up).
    if (!first && latch_.latch(k, applied)) {
      note_applied(applied);
      if (settings_.record_inputs) push_record(input_record_, applied, inputs_stalled_);
      if (settings_.publish && !applied_out_.try_push(applied)) ++publish_drops_;
    }
    first = false;
    stale_ = latch_.last_live_frame() >= 0 && k - latch_.last_live_frame() > stale_after_frames_;
    // 3. Physics: one fixed step from t = k * period.
    const double dt_s = static_cast<double>(settings_.pacing.frame_period_ns) * 1e-9;
    try {
      model_.step(latch_.current().values, static_cast<double>(k) * dt_s, dt_s);
    } catch (const DivergenceError& e) {
      // The run ends here: frame k is not counted and nothing of it is published (the caller dumps the
      // state and the inputs that led there; the records so far are complete).
      result.end = RunEnd::Diverged;
      result.abort_reason = e.what();
      result.diverged_input = latch_.current();
      break;
    }
    // 3b. Stage boundary: nothing non-finite or unphysical leaves the physics (cheap: a scan of the outputs,
    // which the records of this frame then reuse).
    model_.outputs(outputs_);
    outputs_frame_ = k + 1;
    if (!guard_ok(k, result)) break;
    ++k;
    frame_.store(k, std::memory_order_relaxed);
    // 4. Outputs due at the new frame.
    tasks_.run_due(k);
    // 5. Measure and apply the overrun policy.
    const std::int64_t t_end = clock_.now_ns();
    stats_.record_frame(t_end - t_start, lateness);
    const FrameScheduler::FrameEnd fe = scheduler_.end_frame(k, t_end);
    if (fe.abort) {
      result.end = RunEnd::Aborted;
      result.abort_reason =
          fe.abort_on_streak
              ? fmt::format("{} consecutive overruns (limit executive.overrun.abort_consecutive = {})",
                            scheduler_.streak(), settings_.pacing.overrun.abort_consecutive)
              : fmt::format("an overrun of {:.3f} ms (limit executive.overrun.abort_overrun_s = {:g} s)",
                            static_cast<double>(fe.overrun_ns) * 1e-6, settings_.pacing.overrun.abort_overrun_s);
      break;
    }
  }
  // The last frame's slot lasts one period too: wait for its end, so that a paced run of N frames takes
  // N periods of wall time (pacing ratio 1) and simulated time never runs ahead of the clock.
  if (k == n_frames) scheduler_.wait_for(k, clock_);
  stats_.add_wall_ns(clock_.now_ns() - wall_start_ns_);
  result.frames = k;
  snapshot(result.stats, false);
  if (settings_.publish) stats_out_.try_push(result.stats);
  return result;
}

}  // namespace rotorsim::exec
