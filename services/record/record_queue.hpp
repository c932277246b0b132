#pragma once
// The bounded hand-off between the threads that take samples (Fast DDS's delivery
// threads, which must never wait on the disk) and the one thread that writes the file.
// Slots are allocated once, in two sizes (frames and everything else), so a taker never
// allocates: it acquires a free slot, fills it (the sample's CDR, copied straight out of
// the middleware's loan), and commits it; with no free slot the sample is dropped and
// counted, never waited for. The writer pops committed slots in commit order and
// releases them (a frame's slot once the chunk that borrows it is written).
//
// No lock anywhere (slot_ring.hpp): the writer thread runs at the lowest priority and may
// be pre-empted at any instruction without holding up a taker. It sleeps on a futex when
// nothing is queued; a commit wakes it only when it sleeps.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "services/record/slot_ring.hpp"

namespace tweezers::record {

struct Slot {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::size_t size = 0;
  std::vector<std::uint8_t> data;  // capacity fixed at start-up
  bool large = false;
};

struct QueueStats {
  std::uint64_t committed = 0;
  std::uint64_t dropped_large = 0;
  std::uint64_t dropped_small = 0;
  std::size_t max_in_use_large = 0;
  std::size_t max_in_use_small = 0;
};

class RecordQueue {
 public:
  RecordQueue(std::size_t large_slots, std::size_t large_bytes, std::size_t small_slots,
              std::size_t small_bytes);

  // A free slot of the size class, or nullptr (counted as a drop) when none is free.
  Slot* acquire(bool large) noexcept;
  // Gives back an acquired slot unused (the sample did not serialise).
  void abandon(Slot* slot) noexcept;
  void commit(Slot* slot) noexcept;
  // The oldest committed slot, waiting up to timeout; nullptr if none came (or wake()).
  Slot* pop(std::chrono::milliseconds timeout) noexcept;
  // Ends a pop() waiting now (the writer's stop).
  void wake() noexcept;
  void release(Slot* slot) noexcept;

  QueueStats stats() const;
  // Slots of the size class taken and not yet released, and the class's total.
  std::size_t in_use(bool large) const noexcept {
    return (large ? large_ : small_).in_use.load(std::memory_order_relaxed);
  }
  std::size_t total(bool large) const noexcept { return (large ? large_ : small_).total; }
  std::size_t small_bytes() const noexcept { return small_bytes_; }
  std::size_t large_bytes() const noexcept { return large_bytes_; }

 private:
  struct Pool {
    explicit Pool(std::size_t n) : free(n), total(n) {}
    SlotRing<Slot> free;
    std::size_t total;
    std::atomic<std::size_t> in_use{0};
    std::atomic<std::size_t> peak{0};
    std::atomic<std::uint64_t> dropped{0};
  };
  Pool& pool(bool large) noexcept { return large ? large_ : small_; }
  void ring_bell() noexcept;

  std::vector<Slot> slots_;
  Pool large_;
  Pool small_;
  SlotRing<Slot> committed_;
  std::size_t large_bytes_;
  std::size_t small_bytes_;
  std::atomic<std::uint64_t> commits_{0};
  alignas(64) std::atomic<std::uint32_t> bell_{0};  // the futex the writer sleeps on
  std::atomic<std::uint32_t> sleeping_{0};
};

}  // namespace tweezers::record
