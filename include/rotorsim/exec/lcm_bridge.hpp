// The LCM side of the executive, on its own thread: subscribes the controls channel (explicit queue
// capacity, malformed / foreign messages counted, out-of-range values clamped and counted) and
// publishes what the frame thread queued (state, applied inputs, blade loads, statistics).
#pragma once

#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/control_decoder.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/exec/input_latch.hpp"
#include "rotorsim/config/lcm_url.hpp"

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace lcm {
class LCM;
}

namespace rotorsim::exec {

inline constexpr const char* kMulticastRouteFix = "sudo ip route add 224.0.0.0/4 dev lo";

// Thrown when LCM cannot start on a syntactically valid URL (e.g. no multicast route).
class LcmUnavailable : public InputError {
 public:
  using InputError::InputError;
};

// Test seam (fault injection): while `down` is true the bridge behaves as on a lost network: opening LCM
// fails and every publication fails. Production passes none.
struct LcmFaults {
  std::atomic<bool> down{false};
};

struct LcmBridgeSettings {
  std::string url;
  config::ExecutiveChannelsConfig channels;
  int queue_capacity = 1000;
  bool subscribe_controls = true;  // false when replaying: live inputs are then ignored
  std::uint64_t config_fingerprint = 0;
  double input_timeout_s = 1.0;
  bool warn_on_stale = true;
  // LCM that cannot start: false throws LcmUnavailable; true flies on without it, warns, and retries every
  // retry_interval_s (the bridge thread; queued publications are dropped meanwhile and counted).
  bool retry_unavailable = false;
  double retry_interval_s = 1.0;
  LcmFaults* faults = nullptr;     // the test seam above
  std::FILE* messages = stderr;    // warnings (lost, recovered, stale input)
};

class LcmBridge {
 public:
  // Opens LCM; throws InputError for a bad URL, LcmUnavailable when LCM cannot start.
  LcmBridge(const LcmBridgeSettings& s, Executive& exec, InputLatch& latch);
  ~LcmBridge();
  LcmBridge(const LcmBridge&) = delete;
  LcmBridge& operator=(const LcmBridge&) = delete;

  void start();
  // Publishes what is still queued, then joins the thread.
  void stop();

  // The LCM instance (thread-safe for publish): in-process injection over memq:// in tests. Only once
  // available() is true (it is from construction unless LCM was unavailable at start).
  lcm::LCM& lcm() { return *lcm_; }
  bool available() const { return open_.load(std::memory_order_acquire); }
  // Fault counters: times LCM was lost (a publication failed after working, or it could not start), times it
  // came back, publications that failed or were dropped while it was down, control messages missing from a
  // source's sequence (lost in transport: an LCM queue overflow in a flood, a lossy network).
  std::int64_t lost_events() const { return lost_events_.load(std::memory_order_relaxed); }
  std::int64_t recoveries() const { return recoveries_.load(std::memory_order_relaxed); }
  std::int64_t publish_failures() const { return publish_failures_.load(std::memory_order_relaxed); }
  std::int64_t sequence_gaps() const { return sequence_gaps_.load(std::memory_order_relaxed); }
  const std::atomic<std::int64_t>& malformed() const { return malformed_; }
  const std::atomic<std::int64_t>& clamped() const { return clamped_; }
  std::int64_t published() const { return published_.load(std::memory_order_relaxed); }

 private:
  struct Handler;
  bool open();  // creates lcm_ and subscribes; false when LCM cannot start
  void discard();  // empties the outgoing queues while LCM is down (counted)
  void note_publish(bool ok, const std::string& channel);
  void loop();
  void drain();
  void on_controls(const void* data, std::uint32_t size);

  LcmBridgeSettings s_;
  Executive& exec_;
  InputLatch& latch_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::unique_ptr<Handler> handler_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> malformed_{0}, clamped_{0}, published_{0};
  std::atomic<std::int64_t> lost_events_{0}, recoveries_{0}, publish_failures_{0}, sequence_gaps_{0};
  std::atomic<bool> open_{false};
  bool lost_ = false;               // bridge-thread state
  std::int64_t lost_since_ns_ = 0;
  std::int64_t next_retry_ns_ = 0;
  bool stale_warned_ = false;
  // Last sequence number seen per control source (the first 8 sources; a gap means lost messages).
  struct SourceSeq {
    std::int32_t source;
    std::int64_t last;
  };
  std::array<SourceSeq, 8> sources_{};
  int n_sources_ = 0;
  std::unique_ptr<unsigned char[]> buffer_;
  std::size_t buffer_size_ = 0;
};

}  // namespace rotorsim::exec
