// The frame loop: latch inputs, step the model, run the due tasks (state / blade-load / stats
// publication, trajectory and input recording), measure, pace. Simulated time = frame x period.
// Everything it hands to other threads goes through preallocated lock-free queues.
#pragma once

#include "rotorsim/exec/clock.hpp"
#include "rotorsim/exec/frame_model.hpp"
#include "rotorsim/exec/frame_stats.hpp"
#include "rotorsim/exec/input_latch.hpp"
#include "rotorsim/exec/lockfree.hpp"
#include "rotorsim/exec/scheduler.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace rotorsim::exec {

// A state as published / written to traj.csv: frame index, outputs, the controls in effect.
struct StateRecord {
  std::int64_t frame = 0;
  VehicleOutputs y;
  AppliedInput input;
  bool input_stale = false;
  bool held = false;
};

struct ExecutiveSettings {
  PacingSettings pacing;
  int state_every_frames = 5;
  int blade_loads_every_frames = 50;
  int stats_every_frames = 250;
  int trajectory_every_frames = 5;
  double input_timeout_s = 1.0;
  bool publish = false;             // fill the LCM queues (state, applied inputs, blade loads, stats)
  bool record_inputs = false;       // fill the input-record queue (every applied input, lossless)
  bool record_trajectory = false;   // fill the trajectory queue (lossless)
  std::size_t queue_capacity = 4096;
  // Divergence guard, at the stage boundary after every step (and on the initial state): every published
  // output (VehicleOutputs) and the controls must be finite, |body velocity| <= max_speed_m_s and each body
  // rate <= max_rate_rad_s. Past these no model of a helicopter (nor the demonstration body) means anything:
  // 1000 m/s is about Mach 3; 100 rad/s is 16 rev/s of the airframe, twice the Bo105 rotor's speed.
  bool divergence_guard = true;
  double max_speed_m_s = 1000.0;
  double max_rate_rad_s = 100.0;
  // How long (wall ns) a frame may wait for the recorder when its lossless queue is full before the record
  // is dropped (counted in record_drops, the log then ends "incomplete"). -1: automatic, 0 in realtime and
  // scaled mode (the frame never blocks) and 5 s in fast mode (no deadline: a full recording matters more).
  std::int64_t record_wait_ns = -1;
};

// Diverged: the model's step threw DivergenceError (a non-finite state) or the executive's divergence guard
// found a non-finite or unphysical output after it; the frame it was stepping is `frames` (the last completed
// frame is frames - 1), nothing of it was published or recorded.
enum class RunEnd { Completed, Stopped, Aborted, Diverged };

struct RunResult {
  std::int64_t frames = 0;
  RunEnd end = RunEnd::Completed;
  std::string abort_reason;  // Aborted: the overrun limit; Diverged: the model's message
  AppliedInput diverged_input;  // Diverged: the controls the failed step was given
  bool diverged_by_guard = false;  // Diverged: found by the executive's guard (else thrown by the model)
  StatsSnapshot stats;
};

class Executive {
 public:
  Executive(FrameModel& model, Clock& clock, InputLatch& latch, const ExecutiveSettings& settings);

  // Runs frames until `n_frames` steps are done, a stop is requested or the overrun policy aborts.
  // Start-up work (reset, initial records) happens before the first frame; nothing allocates after.
  RunResult run(std::int64_t n_frames);

  // From any thread (signal handlers too: lock-free atomics only).
  void request_stop() { stop_.store(true, std::memory_order_relaxed); }
  void set_hold(bool hold) { hold_request_.store(hold, std::memory_order_relaxed); }
  std::int64_t frame() const { return frame_.load(std::memory_order_relaxed); }

  // Outgoing queues (consumers: the LCM bridge, the recorder).
  SpscQueue<StateRecord>& state_out() { return state_out_; }
  SpscQueue<AppliedInput>& applied_out() { return applied_out_; }
  SpscQueue<StateRecord>& blade_loads_out() { return blade_loads_out_; }
  SpscQueue<StatsSnapshot>& stats_out() { return stats_out_; }
  SpscQueue<AppliedInput>& input_record() { return input_record_; }
  SpscQueue<StateRecord>& trajectory_record() { return trajectory_record_; }
  // Counters the LCM thread keeps (malformed, clamped), folded into the published statistics.
  void set_input_counters(const std::atomic<std::int64_t>* malformed, const std::atomic<std::int64_t>* clamped) {
    malformed_ = malformed;
    clamped_ = clamped;
  }

  // The last applied inputs (at most kRecentInputs, oldest first): what led to a divergence. Allocates.
  static constexpr std::size_t kRecentInputs = 64;
  std::vector<AppliedInput> recent_inputs() const;

  const FrameStats& stats() const { return stats_; }
  const FrameScheduler& scheduler() const { return scheduler_; }
  const ExecutiveSettings& settings() const { return settings_; }

 private:
  void make_record(std::int64_t frame, StateRecord& r) const;
  // The divergence guard on outputs_ (frame `frame`); false and result filled when it trips.
  bool guard_ok(std::int64_t frame, RunResult& result);
  void snapshot(StatsSnapshot& s, bool running) const;
  void hold_loop();
  void note_applied(const AppliedInput& a);
  template <class T>
  void push_record(SpscQueue<T>& q, const T& v, bool& stalled);
  static void task_state(void* self, std::int64_t frame);
  static void task_blade_loads(void* self, std::int64_t frame);
  static void task_stats(void* self, std::int64_t frame);
  static void task_trajectory(void* self, std::int64_t frame);

  FrameModel& model_;
  Clock& clock_;
  InputLatch& latch_;
  ExecutiveSettings settings_;
  FrameScheduler scheduler_;
  TaskTable tasks_;
  FrameStats stats_;
  std::int64_t stale_after_frames_;
  bool stale_ = false;
  bool held_ = false;
  std::int64_t wall_start_ns_ = 0;  // start of the current stretch of wall time (after start-up or a hold)
  std::int64_t publish_drops_ = 0;
  std::int64_t record_drops_ = 0;
  std::int64_t record_wait_ns_ = 0;
  // Per record queue: a wait for the recorder timed out; drop without waiting until a push succeeds again.
  bool trajectory_stalled_ = false, inputs_stalled_ = false;
  VehicleOutputs outputs_;           // the model's outputs at frame outputs_frame_ (guard and records)
  std::int64_t outputs_frame_ = -1;
  const std::atomic<std::int64_t>* malformed_ = nullptr;
  const std::atomic<std::int64_t>* clamped_ = nullptr;
  SpscQueue<StateRecord> state_out_, blade_loads_out_, trajectory_record_;
  SpscQueue<AppliedInput> applied_out_, input_record_;
  SpscQueue<StatsSnapshot> stats_out_;
  std::array<AppliedInput, kRecentInputs> recent_{};  // ring of the last applied inputs
  std::uint64_t n_applied_ = 0;
  StateRecord scratch_record_;
  StatsSnapshot scratch_stats_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> hold_request_{false};
  std::atomic<std::int64_t> frame_{0};
};

}  // namespace rotorsim::exec
