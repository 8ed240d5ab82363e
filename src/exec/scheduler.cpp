// Absolute-deadline frame pacing and the overrun policies (see scheduler.hpp); multi-rate task table.
#include "rotorsim/exec/scheduler.hpp"

#include <cmath>
#include <stdexcept>

namespace rotorsim::exec {

FrameScheduler::FrameScheduler(const PacingSettings& s)
    : settings_(s),
      wall_period_ns_(static_cast<double>(s.frame_period_ns) / (s.mode == PacingMode::Scaled ? s.rate : 1.0)) {}

void FrameScheduler::anchor(std::int64_t frame, std::int64_t now_ns) {
  anchor_frame_ = frame;
  anchor_wall_ns_ = now_ns;
}

std::int64_t FrameScheduler::deadline_ns(std::int64_t frame) const {
  // From the anchor, never accumulated frame by frame: rounding and late wake-ups cannot drift.
  return anchor_wall_ns_ + std::llround(static_cast<double>(frame - anchor_frame_) * wall_period_ns_);
}

std::int64_t FrameScheduler::wait_for(std::int64_t frame, Clock& clock) {
  if (!paced()) return 0;
  const std::int64_t d = deadline_ns(frame);
  if (clock.now_ns() < d) clock.sleep_until_ns(d);
  return clock.now_ns() - d;
}

FrameScheduler::FrameEnd FrameScheduler::end_frame(std::int64_t next_frame, std::int64_t end_ns) {
  FrameEnd r;
  if (!paced()) return r;
  const std::int64_t d = deadline_ns(next_frame);
  if (end_ns <= d) {
    streak_ = 0;
    return r;
  }
  r.overrun = true;
  r.overrun_ns = end_ns - d;
  ++overruns_;
  ++streak_;
  if (streak_ > longest_streak_) longest_streak_ = streak_;
  const config::OverrunConfig& o = settings_.overrun;
  switch (o.policy) {
    case config::OverrunPolicy::Skip: {
      // Drop the wall-clock slots already missed; the next frame waits for the next slot on the same grid.
      const auto missed = static_cast<std::int64_t>(std::ceil(static_cast<double>(r.overrun_ns) / wall_period_ns_));
      skipped_slots_ += missed;
      anchor(next_frame, anchor_wall_ns_ + std::llround(static_cast<double>(next_frame - anchor_frame_ + missed) *
                                                        wall_period_ns_));
      break;
    }
    case config::OverrunPolicy::Abort:
      if (streak_ >= o.abort_consecutive) {
        r.abort = true;
        r.abort_on_streak = true;
      } else if (static_cast<double>(r.overrun_ns) > o.abort_overrun_s * 1e9) {
        r.abort = true;
      }
      [[fallthrough]];
    case config::OverrunPolicy::CatchUp: {
      // Run the late frames back to back, but forgive lateness beyond the debt bound so that a long
      // stall is not followed by an unbounded burst (ArduPilot clamps its sleep debt the same way).
      const auto max_debt_ns = static_cast<std::int64_t>(std::llround(o.max_catch_up_debt_s * 1e9));
      if (r.overrun_ns > max_debt_ns) {
        ++debt_clamps_;
        anchor(next_frame, end_ns - max_debt_ns);
      }
      break;
    }
  }
  return r;
}

void TaskTable::add(const char* name, int every_frames, int offset, Fn fn, void* context) {
  if (n_ >= kMaxTasks) throw std::invalid_argument("TaskTable: too many tasks");
  if (every_frames < 1 || offset < 0 || offset >= every_frames)
    throw std::invalid_argument("TaskTable: every_frames >= 1 and 0 <= offset < every_frames required");
  tasks_[static_cast<std::size_t>(n_++)] = {name, every_frames, offset, fn, context};
}

void TaskTable::run_due(std::int64_t frame) const {
  for (int i = 0; i < n_; ++i) {
    const Task& t = tasks_[static_cast<std::size_t>(i)];
    if (frame % t.every == t.offset) t.fn(t.context, frame);
  }
}

}  // namespace rotorsim::exec
