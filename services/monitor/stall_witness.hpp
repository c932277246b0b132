#pragma once
// Was the machine itself stopped when a deadline was missed? One thread per CPU of the
// monitor, pinned there at the top SCHED_FIFO priority, sleeps to every millisecond and
// does nothing else: nothing in the cell can delay it, so a wake-up late by more than
// the threshold is the machine not running that CPU (a hypervisor descheduling the
// vCPU, a halted vCPU woken late, firmware, a kernel section that cannot be pre-empted).
// A miss whose lateness such a stall covers is the machine's, not the pipeline's
// (miss_log.hpp); it still counts, flagged.
//
// The cost: per CPU, a wake-up per period (2 ms by default), dearer on a VM guest than on
// bare metal (bench/README.md has the figure). A stall is seen from the first wake-up it
// delays: up to one period of it goes unseen, so a miss is taken for the machine's less
// often, never more.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "services/monitor/stall_log.hpp"

namespace tweezers::monitor {

struct StallWitnessOptions {
  int priority = 99;  // SCHED_FIFO; 0: no witness
  std::chrono::nanoseconds period{std::chrono::milliseconds(2)};
  std::chrono::nanoseconds threshold{std::chrono::microseconds(500)};  // a later wake is a stall
};

// One witness step on plain numbers: the wake due at due_ns came at now_ns. Returns the
// next due time (the next period after now; a stall skips the periods it covered), and
// adds the stall to log when now_ns is later than due_ns by more than threshold_ns.
std::uint64_t witness_step(std::uint64_t due_ns, std::uint64_t now_ns, std::uint64_t period_ns,
                           std::uint64_t threshold_ns, StallLog& log) noexcept;

class StallWitness {
 public:
  // Starts the threads, one per CPU this process may run on. If SCHED_FIFO at the
  // priority or the pinning is refused, none runs and error() says why: a witness that the
  // pipeline's own threads could delay would take their lateness for the machine's.
  explicit StallWitness(StallWitnessOptions options);
  ~StallWitness();
  StallWitness(const StallWitness&) = delete;
  StallWitness& operator=(const StallWitness&) = delete;

  bool running() const noexcept { return logs_.running; }
  const std::string& error() const noexcept { return logs_.error; }
  int cpus() const noexcept { return static_cast<int>(logs_.per_cpu.size()); }
  // What it saw, for MissLog.
  const StallLogs& logs() const noexcept { return logs_; }

 private:
  void run(StallLog& log);
  StallWitnessOptions options_;
  StallLogs logs_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<int> ready_{0}, refused_{0};
};

}  // namespace tweezers::monitor
