// Top-of-frame input latching (see input_latch.hpp): lock-free hand-over from the LCM thread.
#include "rotorsim/exec/input_latch.hpp"

#include <algorithm>

namespace rotorsim::exec {

InputLatch::InputLatch(std::size_t ring_capacity, std::size_t pending_capacity)
    : stamped_(ring_capacity), pending_capacity_(pending_capacity) {
  pending_.reserve(pending_capacity);
}

void InputLatch::offer(const ControlCommand& c) {
  ControlCommand cmd = c;
  cmd.arrival = next_arrival_++;
  offered_.fetch_add(1, std::memory_order_relaxed);
  if (cmd.apply_frame < 0) {
    if (next_frame_.write(cmd)) coalesced_.fetch_add(1, std::memory_order_relaxed);
  } else if (!stamped_.try_push(cmd)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

void InputLatch::set_initial(const ControlInputs& u) {
  current_ = AppliedInput{};
  current_.values = u;
}

void InputLatch::set_schedule(std::vector<ControlCommand> commands) {
  std::stable_sort(commands.begin(), commands.end(), [](const ControlCommand& a, const ControlCommand& b) {
    return std::max<std::int64_t>(a.apply_frame, 0) < std::max<std::int64_t>(b.apply_frame, 0);
  });
  schedule_ = std::move(commands);
  schedule_pos_ = 0;
}

bool InputLatch::latch(std::int64_t frame, AppliedInput& applied) {
  const ControlCommand* winner = nullptr;
  int candidates = 0;
  // Preloaded schedule: every command due at this frame, the last in file order wins among them.
  while (schedule_pos_ < schedule_.size() && schedule_[schedule_pos_].apply_frame <= frame) {
    winner = &schedule_[schedule_pos_++];
    ++candidates;
  }
  // Live commands stamped with a frame: move what arrived into `pending_`, then take what is due.
  ControlCommand c;
  while (pending_.size() < pending_capacity_ && stamped_.try_pop(c)) pending_.push_back(c);
  ControlCommand live{};
  bool have_live = false;
  for (std::size_t i = 0; i < pending_.size();) {
    if (pending_[i].apply_frame <= frame) {
      if (pending_[i].apply_frame < frame) ++late_;
      if (!have_live || pending_[i].arrival > live.arrival) live = pending_[i];
      have_live = true;
      ++candidates;
      pending_[i] = pending_.back();
      pending_.pop_back();
    } else {
      ++i;
    }
  }
  if (next_frame_.read(c)) {
    if (!have_live || c.arrival > live.arrival) live = c;
    have_live = true;
    ++candidates;
  }
  if (have_live) {
    winner = &live;
    last_live_frame_ = frame;
  }
  if (!winner) return false;
  coalesced_frame_ += candidates - 1;
  current_.frame = frame;
  current_.sequence = winner->sequence;
  current_.source_id = winner->source_id;
  current_.values = winner->values;
  applied = current_;
  return true;
}

}  // namespace rotorsim::exec
