// The executive's frame loop (see executive.hpp): a fixed sequence per frame, readable top to bottom.
#include "rotorsim/exec/executive.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace rotorsim::exec {

Executive::Executive(FrameModel& model, Clock& clock, InputLatch& latch, const ExecutiveSettings& s)
    : model_(model), clock_(clock), latch_(latch), settings_(s), scheduler_(s.pacing),
      stale_after_frames_(static_cast<std::int64_t>(std::ceil(s.input_timeout_s * 1e9 /
                                                               static_cast<double>(s.pacing.frame_period_ns)))),
      state_out_(s.queue_capacity), blade_loads_out_(s.queue_capacity / 8 + 1), trajectory_record_(s.queue_capacity),
      applied_out_(s.queue_capacity), input_record_(s.queue_capacity), stats_out_(64) {
  tasks_.add("state", s.state_every_frames, 0, &Executive::task_state, this);
  tasks_.add("blade_loads", s.blade_loads_every_frames, 0, &Executive::task_blade_loads, this);
  tasks_.add("stats", s.stats_every_frames, 0, &Executive::task_stats, this);
  tasks_.add("trajectory", s.trajectory_every_frames, 0, &Executive::task_trajectory, this);
}

template <class T>
void Executive::push_lossless(SpscQueue<T>& q, const T& v) {
  // Records must be complete: if the recorder falls behind the frame waits (visible as an overrun).
  while (!q.try_push(v)) std::this_thread::yield();
}

void Executive::make_record(std::int64_t frame, StateRecord& r) const {
  r.frame = frame;
  model_.outputs(r.y);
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
  e->push_lossless(e->trajectory_record_, e->scratch_record_);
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
  note_applied(applied);
  if (settings_.record_inputs) push_lossless(input_record_, applied);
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
      if (settings_.record_inputs) push_lossless(input_record_, applied);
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
