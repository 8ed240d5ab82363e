// When frames start: absolute deadlines start + k * period / rate (realtime rate 1, scaled rate k,
// fast = no deadlines), the overrun policy (catch_up with bounded debt, skip, abort) and the
// table of multi-rate tasks run at integer divisors of the frame.
#pragma once

#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/exec/clock.hpp"

#include <array>
#include <cstdint>

namespace rotorsim::exec {

enum class PacingMode { Realtime, Scaled, Fast };

struct PacingSettings {
  PacingMode mode = PacingMode::Realtime;
  double rate = 1.0;  // simulated seconds per wall second (Scaled); 1 for Realtime
  std::int64_t frame_period_ns = 2'000'000;
  config::OverrunConfig overrun;
};

class FrameScheduler {
 public:
  explicit FrameScheduler(const PacingSettings& s);

  // Frame `frame` is due at `now_ns`; later frames follow on the absolute grid.
  void anchor(std::int64_t frame, std::int64_t now_ns);
  std::int64_t deadline_ns(std::int64_t frame) const;
  // Sleeps until the deadline of `frame` (not in fast mode); returns the start lateness in ns.
  std::int64_t wait_for(std::int64_t frame, Clock& clock);

  struct FrameEnd {
    bool overrun = false;
    std::int64_t overrun_ns = 0;  // how far past the next frame's deadline this frame finished
    bool abort = false;
    bool abort_on_streak = false;  // else on a single overrun above the bound
  };
  // Frame `next_frame - 1` finished at `end_ns`: classify it and apply the overrun policy.
  FrameEnd end_frame(std::int64_t next_frame, std::int64_t end_ns);

  std::int64_t overruns() const { return overruns_; }
  std::int64_t streak() const { return streak_; }
  std::int64_t longest_streak() const { return longest_streak_; }
  std::int64_t skipped_slots() const { return skipped_slots_; }
  std::int64_t debt_clamps() const { return debt_clamps_; }
  double wall_period_ns() const { return wall_period_ns_; }
  bool paced() const { return settings_.mode != PacingMode::Fast; }

 private:
  PacingSettings settings_;
  double wall_period_ns_;
  std::int64_t anchor_frame_ = 0;
  std::int64_t anchor_wall_ns_ = 0;
  std::int64_t overruns_ = 0, streak_ = 0, longest_streak_ = 0, skipped_slots_ = 0, debt_clamps_ = 0;
};

// Up to kMaxTasks periodic jobs, each every N frames at an offset; plain function pointers (no
// std::function, no allocation). A task runs on frames k with k % every == offset.
class TaskTable {
 public:
  static constexpr int kMaxTasks = 8;
  using Fn = void (*)(void* context, std::int64_t frame);
  // Throws std::invalid_argument when full or when `every_frames` < 1 or offset is not in [0, every).
  void add(const char* name, int every_frames, int offset, Fn fn, void* context);
  void run_due(std::int64_t frame) const;
  int size() const { return n_; }

 private:
  struct Task {
    const char* name;
    int every;
    int offset;
    Fn fn;
    void* context;
  };
  std::array<Task, kMaxTasks> tasks_{};
  int n_ = 0;
};

}  // namespace rotorsim::exec
