#include "services/monitor/stall_log.hpp"

#include <algorithm>

namespace tweezers::monitor {

void StallLog::add(std::uint64_t from_ns, std::uint64_t to_ns) noexcept {
  if (to_ns <= from_ns) return;
  const std::uint64_t n = count_.load(std::memory_order_relaxed);
  Entry& e = entries_[n % kCapacity];
  e.index.store(0, std::memory_order_relaxed);  // being written
  std::atomic_thread_fence(std::memory_order_release);
  e.from.store(from_ns, std::memory_order_relaxed);
  e.to.store(to_ns, std::memory_order_relaxed);
  e.index.store(n + 1, std::memory_order_release);
  count_.store(n + 1, std::memory_order_release);
  if (to_ns - from_ns > longest_.load(std::memory_order_relaxed)) {
    longest_.store(to_ns - from_ns, std::memory_order_relaxed);
  }
}

std::uint64_t StallLog::stalled_within(std::uint64_t from_ns, std::uint64_t to_ns) const noexcept {
  if (to_ns <= from_ns) return 0;
  const std::uint64_t n = count_.load(std::memory_order_acquire);
  const std::uint64_t first = n > kCapacity ? n - kCapacity : 0;
  std::uint64_t covered = 0;
  // Newest first: the window is recent.
  for (std::uint64_t i = n; i > first; --i) {
    const Entry& e = entries_[(i - 1) % kCapacity];
    if (e.index.load(std::memory_order_acquire) != i) continue;
    const std::uint64_t a = e.from.load(std::memory_order_relaxed);
    const std::uint64_t b = e.to.load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (e.index.load(std::memory_order_relaxed) != i) continue;  // overwritten meanwhile
    if (b <= from_ns) break;  // one writer adds them in time order: the rest are older
    const std::uint64_t lo = std::max(a, from_ns), hi = std::min(b, to_ns);
    if (hi > lo) covered += hi - lo;
  }
  return covered;
}

std::uint64_t StallLogs::stalled_within(std::uint64_t from_ns, std::uint64_t to_ns) const noexcept {
  std::uint64_t most = 0;
  if (!running) return 0;
  for (const auto& l : per_cpu) most = std::max(most, l->stalled_within(from_ns, to_ns));
  return most;
}

std::uint64_t StallLogs::stalls() const noexcept {
  std::uint64_t n = 0;
  for (const auto& l : per_cpu) n += l->count();
  return n;
}

std::uint64_t StallLogs::longest_ns() const noexcept {
  std::uint64_t most = 0;
  for (const auto& l : per_cpu) most = std::max(most, l->longest_ns());
  return most;
}

}  // namespace tweezers::monitor
