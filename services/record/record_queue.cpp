#include "services/record/record_queue.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <ctime>

namespace tweezers::record {

namespace {

void futex_wait(std::atomic<std::uint32_t>& word, std::uint32_t seen,
                std::chrono::milliseconds timeout) noexcept {
  const auto ms = timeout.count();
  timespec ts{static_cast<time_t>(ms / 1000), static_cast<long>(ms % 1000) * 1000000L};
  // Returns at once if word is no longer seen (a commit rang in between), else on a wake,
  // a signal or the timeout; the caller looks at the queue again in every case.
  ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT_PRIVATE, seen, &ts,
            nullptr, 0);
}

void futex_wake(std::atomic<std::uint32_t>& word) noexcept {
  ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE_PRIVATE, 1, nullptr,
            nullptr, 0);
}

}  // namespace

RecordQueue::RecordQueue(std::size_t large_slots, std::size_t large_bytes, std::size_t small_slots,
                         std::size_t small_bytes)
    : slots_(large_slots + small_slots),
      large_(large_slots),
      small_(small_slots),
      committed_(large_slots + small_slots),
      large_bytes_(large_bytes),
      small_bytes_(small_bytes) {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    s.large = i < large_slots;
    s.data.resize(s.large ? large_bytes : small_bytes);
    pool(s.large).free.push(&s);
  }
}

Slot* RecordQueue::acquire(bool large) noexcept {
  Pool& p = pool(large);
  Slot* s = p.free.pop();
  if (s == nullptr) {
    p.dropped.fetch_add(1, std::memory_order_relaxed);
    return nullptr;
  }
  const std::size_t in_use = p.in_use.fetch_add(1, std::memory_order_relaxed) + 1;
  std::size_t peak = p.peak.load(std::memory_order_relaxed);
  while (in_use > peak && !p.peak.compare_exchange_weak(peak, in_use, std::memory_order_relaxed)) {
  }
  return s;
}

void RecordQueue::abandon(Slot* slot) noexcept {
  release(slot);
}

void RecordQueue::commit(Slot* slot) noexcept {
  // The ring holds every slot: a push cannot find it full.
  committed_.push(slot);
  commits_.fetch_add(1, std::memory_order_relaxed);
  // The push must be visible before sleeping_ is read (pop() does the mirror image).
  std::atomic_thread_fence(std::memory_order_seq_cst);
  if (sleeping_.load(std::memory_order_seq_cst) != 0) ring_bell();
}

void RecordQueue::ring_bell() noexcept {
  bell_.fetch_add(1, std::memory_order_seq_cst);
  futex_wake(bell_);
}

void RecordQueue::wake() noexcept {
  ring_bell();
}

Slot* RecordQueue::pop(std::chrono::milliseconds timeout) noexcept {
  if (Slot* s = committed_.pop()) return s;
  const std::uint32_t seen = bell_.load(std::memory_order_seq_cst);
  sleeping_.store(1, std::memory_order_seq_cst);
  // A commit after the first look either shows here or has seen sleeping_ and rung.
  Slot* s = committed_.pop();
  if (s == nullptr) {
    futex_wait(bell_, seen, timeout);
    s = committed_.pop();
  }
  sleeping_.store(0, std::memory_order_relaxed);
  return s;
}

void RecordQueue::release(Slot* slot) noexcept {
  Pool& p = pool(slot->large);
  p.in_use.fetch_sub(1, std::memory_order_relaxed);
  // The free ring holds the whole pool: a push cannot find it full.
  p.free.push(slot);
}

QueueStats RecordQueue::stats() const {
  QueueStats q;
  q.committed = commits_.load(std::memory_order_relaxed);
  q.dropped_large = large_.dropped.load(std::memory_order_relaxed);
  q.dropped_small = small_.dropped.load(std::memory_order_relaxed);
  q.max_in_use_large = large_.peak.load(std::memory_order_relaxed);
  q.max_in_use_small = small_.peak.load(std::memory_order_relaxed);
  return q;
}

}  // namespace tweezers::record
