#include "services/record/record_queue.hpp"

#include <algorithm>

namespace tweezers::record {

RecordQueue::RecordQueue(std::size_t large_slots, std::size_t large_bytes, std::size_t small_slots,
                         std::size_t small_bytes)
    : slots_(large_slots + small_slots),
      ring_(large_slots + small_slots, nullptr),
      large_total_(large_slots),
      small_total_(small_slots),
      large_bytes_(large_bytes),
      small_bytes_(small_bytes) {
  free_large_.reserve(large_slots);
  free_small_.reserve(small_slots);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    s.large = i < large_slots;
    s.data.resize(s.large ? large_bytes : small_bytes);
    (s.large ? free_large_ : free_small_).push_back(&s);
  }
}

Slot* RecordQueue::acquire(bool large) noexcept {
  std::lock_guard lock(mutex_);
  auto& pool = large ? free_large_ : free_small_;
  if (pool.empty()) {
    ++(large ? stats_.dropped_large : stats_.dropped_small);
    return nullptr;
  }
  Slot* s = pool.back();
  pool.pop_back();
  const std::size_t in_use = (large ? large_total_ : small_total_) - pool.size();
  auto& peak = large ? stats_.max_in_use_large : stats_.max_in_use_small;
  peak = std::max(peak, in_use);
  return s;
}

void RecordQueue::abandon(Slot* slot) noexcept {
  release(slot);
}

void RecordQueue::commit(Slot* slot) noexcept {
  {
    std::lock_guard lock(mutex_);
    ring_[(head_ + count_) % ring_.size()] = slot;
    ++count_;
    ++stats_.committed;
  }
  ready_.notify_one();
}

Slot* RecordQueue::pop(std::chrono::milliseconds timeout) noexcept {
  std::unique_lock lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [&] { return count_ > 0; })) return nullptr;
  Slot* s = ring_[head_];
  head_ = (head_ + 1) % ring_.size();
  --count_;
  return s;
}

void RecordQueue::release(Slot* slot) noexcept {
  std::lock_guard lock(mutex_);
  // The pools were reserved to hold every slot: push_back does not allocate.
  (slot->large ? free_large_ : free_small_).push_back(slot);
}

QueueStats RecordQueue::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace tweezers::record
