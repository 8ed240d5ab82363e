// Lock-free hand-over between the frame thread and the LCM / recorder threads: a bounded
// single-producer/single-consumer ring and a latest-value triple buffer. Storage allocated once.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace rotorsim::exec {

// Bounded SPSC queue; capacity rounded up to a power of two. try_push/try_pop never block or allocate.
template <class T>
class SpscQueue {
 public:
  explicit SpscQueue(std::size_t capacity) {
    std::size_t c = 1;
    while (c < capacity) c <<= 1;
    mask_ = c - 1;
    slots_ = std::make_unique<T[]>(c);
  }
  std::size_t capacity() const { return mask_ + 1; }

  bool try_push(const T& v) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) > mask_) return false;
    slots_[head & mask_] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  bool try_pop(T& out) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }
  bool empty() const { return tail_.load(std::memory_order_acquire) == head_.load(std::memory_order_acquire); }

 private:
  std::unique_ptr<T[]> slots_;
  std::size_t mask_ = 0;
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

// Triple buffer: the producer always overwrites the latest value, the consumer always gets the most
// recent complete one. Neither side waits; a burst of writes between two reads keeps only the last.
template <class T>
class LatestValue {
 public:
  // Returns true when the previous value had not been read (it was superseded).
  bool write(const T& v) {
    buffers_[back_] = v;
    const std::uint8_t prev = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = prev & kIndex;
    return (prev & kFresh) != 0;
  }
  bool read(T& out) {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t prev = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = prev & kIndex;
    out = buffers_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  T buffers_[3]{};
  std::uint8_t back_ = 0;                 // producer-owned
  std::atomic<std::uint8_t> middle_{1};   // shared: index | fresh bit
  std::uint8_t front_ = 2;                // consumer-owned
};

}  // namespace rotorsim::exec
