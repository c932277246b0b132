#pragma once
// The bounded hand-off between the threads that take samples (Fast DDS's delivery
// threads, which must never wait on the disk) and the one thread that writes the file.
// Slots are allocated once, in two sizes (frames and everything else), so a taker never
// allocates: it acquires a free slot, fills it (the sample's CDR, copied straight out of
// the middleware's loan), and commits it; with no free slot the sample is dropped and
// counted, never waited for. The writer pops committed slots in commit order and
// releases them.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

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
  // The oldest committed slot, waiting up to timeout; nullptr if none came.
  Slot* pop(std::chrono::milliseconds timeout) noexcept;
  void release(Slot* slot) noexcept;

  QueueStats stats() const;
  std::size_t small_bytes() const noexcept { return small_bytes_; }
  std::size_t large_bytes() const noexcept { return large_bytes_; }

 private:
  std::vector<Slot> slots_;
  std::vector<Slot*> free_large_;
  std::vector<Slot*> free_small_;
  std::vector<Slot*> ring_;  // committed, FIFO; capacity = every slot
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::size_t large_total_;
  std::size_t small_total_;
  std::size_t large_bytes_;
  std::size_t small_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  QueueStats stats_;
};

}  // namespace tweezers::record
