#pragma once
// A bounded lock-free FIFO of pointers for several producers and consumers (D. Vyukov's
// bounded MPMC queue): each cell carries a sequence number that says whether it is free
// for the push at its position or holds the value for the pop there. Neither side ever
// waits for the other: a full ring refuses a push, an empty one a pop. The recorder
// needs that because its threads run at very different priorities (the writer thread
// at SCHED_IDLE, the delivery threads normal or SCHED_FIFO): a mutex held by a
// pre-empted writer thread would stall a delivery thread, and the frames behind it would
// be lost in the middleware, where the recorder cannot count them.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace tweezers::record {

template <class T>
class SlotRing {
 public:
  // Holds at least capacity values (rounded up to a power of two).
  explicit SlotRing(std::size_t capacity) {
    std::size_t n = 1;
    while (n < capacity) n <<= 1;
    mask_ = n - 1;
    cells_ = std::make_unique<Cell[]>(n);
    for (std::size_t i = 0; i < n; ++i) cells_[i].seq.store(i, std::memory_order_relaxed);
  }

  bool push(T* value) noexcept {
    std::size_t pos = tail_.load(std::memory_order_relaxed);
    while (true) {
      Cell& c = cells_[pos & mask_];
      const std::size_t seq = c.seq.load(std::memory_order_acquire);
      const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos);
      if (diff == 0) {
        if (tail_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
          c.value = value;
          c.seq.store(pos + 1, std::memory_order_release);
          return true;
        }
      } else if (diff < 0) {
        return false;  // full
      } else {
        pos = tail_.load(std::memory_order_relaxed);
      }
    }
  }

  T* pop() noexcept {
    std::size_t pos = head_.load(std::memory_order_relaxed);
    while (true) {
      Cell& c = cells_[pos & mask_];
      const std::size_t seq = c.seq.load(std::memory_order_acquire);
      const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos + 1);
      if (diff == 0) {
        if (head_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
          T* v = c.value;
          c.seq.store(pos + mask_ + 1, std::memory_order_release);
          return v;
        }
      } else if (diff < 0) {
        return nullptr;  // empty (or the push at pos not finished yet)
      } else {
        pos = head_.load(std::memory_order_relaxed);
      }
    }
  }

 private:
  struct Cell {
    std::atomic<std::size_t> seq{0};
    T* value = nullptr;
  };
  std::unique_ptr<Cell[]> cells_;
  std::size_t mask_ = 0;
  alignas(64) std::atomic<std::size_t> tail_{0};
  alignas(64) std::atomic<std::size_t> head_{0};
};

}  // namespace tweezers::record
