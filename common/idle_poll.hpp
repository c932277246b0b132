#pragma once
// Keeps the CPUs out of their halt state while a real-time job runs: one SCHED_IDLE
// thread per CPU of the process's affinity mask, spinning on a pause instruction.
//
// Why: on a virtual machine a halted vCPU is handed back to the host, and waking it for
// a sample costs the host's scheduling (on the PVM test guest, 100s of us at the tail of
// each hop). Bare metal does this with idle=poll, cpuidle's haltpoll or
// /dev/cpu_dma_latency; this guest has no cpuidle driver, so a spinner that anything
// pre-empts (SCHED_IDLE runs only when nothing else can) is what is left. It costs the
// CPUs' idle time (energy, and the host's CPU on a shared host), so it is opt-in
// (`--idle-poll` on tweezers-launch and tweezers-trials).
#include <sys/types.h>

#include <atomic>
#include <thread>
#include <vector>

#include "common/log.hpp"

namespace tweezers::common {

class IdlePoller {
 public:
  // Starts the spinners; logs a warning and runs fewer where the kernel refuses one.
  explicit IdlePoller(Logger& log);
  ~IdlePoller();
  IdlePoller(const IdlePoller&) = delete;
  IdlePoller& operator=(const IdlePoller&) = delete;

  // The spinners' thread ids (for tests and logs), once they are running.
  std::vector<pid_t> thread_ids() const;
  std::size_t size() const { return threads_.size(); }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
  std::vector<std::atomic<pid_t>> tids_;
};

}  // namespace tweezers::common
