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

#include <atomic>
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

struct LcmBridgeSettings {
  std::string url;
  config::ExecutiveChannelsConfig channels;
  int queue_capacity = 1000;
  bool subscribe_controls = true;  // false when replaying: live inputs are then ignored
  std::uint64_t config_fingerprint = 0;
  double input_timeout_s = 1.0;
  bool warn_on_stale = true;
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

  // The LCM instance (thread-safe for publish): in-process injection over memq:// in tests.
  lcm::LCM& lcm() { return *lcm_; }
  const std::atomic<std::int64_t>& malformed() const { return malformed_; }
  const std::atomic<std::int64_t>& clamped() const { return clamped_; }
  std::int64_t published() const { return published_.load(std::memory_order_relaxed); }

 private:
  struct Handler;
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
  bool stale_warned_ = false;
  std::unique_ptr<unsigned char[]> buffer_;
  std::size_t buffer_size_ = 0;
};

}  // namespace rotorsim::exec
