// Inputs latched at the top of a frame: live commands from the LCM thread (latest-value mailbox for
// "next frame", SPSC ring for commands stamped with a frame) and a preloaded scenario/replay schedule.
// The result is one applied command per frame at most, logged with that frame index.
#pragma once

#include "rotorsim/exec/controls.hpp"
#include "rotorsim/exec/lockfree.hpp"

#include <atomic>
#include <cstdint>
#include <vector>

namespace rotorsim::exec {

class InputLatch {
 public:
  explicit InputLatch(std::size_t ring_capacity = 1024, std::size_t pending_capacity = 256);

  // --- producer: exactly one thread (the LCM bridge) ----------------------------------------------
  void offer(const ControlCommand& c);

  // --- set-up, before the run, on the frame thread ----------------------------------------------------
  void set_initial(const ControlInputs& u);
  // Scenario or replay commands: applied at their apply_frame (negative: frame 0), in file order
  // within a frame. Sorted here (stable); the run then only walks it.
  void set_schedule(std::vector<ControlCommand> commands);

  // --- consumer: the frame thread ---------------------------------------------------------------
  // Latches what is due at `frame`; true when a new command took effect (then `applied` describes it).
  // Live commands win over the schedule within a frame; among live ones the latest arrival wins.
  bool latch(std::int64_t frame, AppliedInput& applied);
  const AppliedInput& current() const { return current_; }
  // Frame at which a live (LCM) command last took effect; -1 if none ever did.
  std::int64_t last_live_frame() const { return last_live_frame_; }

  std::int64_t offered() const { return offered_.load(std::memory_order_relaxed); }
  std::int64_t coalesced() const { return coalesced_.load(std::memory_order_relaxed) + coalesced_frame_; }
  std::int64_t late() const { return late_; }  // stamped for a frame already past: applied at once
  std::int64_t dropped() const { return dropped_.load(std::memory_order_relaxed) + dropped_pending_; }

 private:
  LatestValue<ControlCommand> next_frame_;
  SpscQueue<ControlCommand> stamped_;
  std::vector<ControlCommand> pending_;  // capacity reserved once; never grows past it
  std::size_t pending_capacity_;
  std::vector<ControlCommand> schedule_;
  std::size_t schedule_pos_ = 0;
  AppliedInput current_;
  std::int64_t last_live_frame_ = -1;
  std::uint64_t next_arrival_ = 1;  // producer-owned
  std::atomic<std::int64_t> offered_{0}, coalesced_{0}, dropped_{0};
  std::int64_t coalesced_frame_ = 0, late_ = 0, dropped_pending_ = 0;
};

}  // namespace rotorsim::exec
