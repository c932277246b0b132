#pragma once
// Intervals in which this machine ran nothing for a while, as the stall witness saw them
// (stall_witness.hpp): plain data, one writer (a witness thread per CPU, each its own
// log), any number of readers, no lock (the witness runs at the top real-time priority
// and must never wait for a thread it pre-empts).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tweezers::monitor {

class StallLog {
 public:
  static constexpr std::size_t kCapacity = 512;

  // The witness's thread: nothing ran it from from_ns to to_ns.
  void add(std::uint64_t from_ns, std::uint64_t to_ns) noexcept;
  // How much of [from_ns, to_ns] the kept stalls cover (stalls do not overlap each other).
  // A stall overwritten while being read (kCapacity newer ones since) is skipped.
  std::uint64_t stalled_within(std::uint64_t from_ns, std::uint64_t to_ns) const noexcept;
  std::uint64_t count() const noexcept { return count_.load(std::memory_order_acquire); }
  std::uint64_t longest_ns() const noexcept { return longest_.load(std::memory_order_relaxed); }

 private:
  struct Entry {
    std::atomic<std::uint64_t> from{0}, to{0};
    std::atomic<std::uint64_t> index{0};  // which add() filled it, + 1
  };
  std::array<Entry, kCapacity> entries_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> longest_{0};
};

// One log per CPU watched, and whether the watching runs.
struct StallLogs {
  std::vector<std::unique_ptr<StallLog>> per_cpu;
  bool running = false;
  std::string error;  // why not, when it does not

  // The most any one CPU was stopped within [from_ns, to_ns] (0 when not running).
  std::uint64_t stalled_within(std::uint64_t from_ns, std::uint64_t to_ns) const noexcept;
  std::uint64_t stalls() const noexcept;
  std::uint64_t longest_ns() const noexcept;
};

}  // namespace tweezers::monitor
