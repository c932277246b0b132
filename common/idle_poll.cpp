#include "common/idle_poll.hpp"

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tweezers::common {

namespace {

inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

}  // namespace

IdlePoller::IdlePoller(Logger& log) {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) {
    log.warn("idle poll: cannot read the CPU affinity (%s); not polling", std::strerror(errno));
    return;
  }
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
  }
  tids_ = std::vector<std::atomic<pid_t>>(cpus.size());
  for (std::size_t i = 0; i < cpus.size(); ++i) {
    threads_.emplace_back([this, i, cpu = cpus[i], &log] {
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      sched_param idle{};
      idle.sched_priority = 0;
      // Both are the thread's own settings and need no privilege.
      if (pthread_setaffinity_np(pthread_self(), sizeof one, &one) != 0 ||
          pthread_setschedparam(pthread_self(), SCHED_IDLE, &idle) != 0) {
        log.warn("idle poll: cannot pin a SCHED_IDLE spinner to CPU %d; not polling it", cpu);
        return;
      }
      tids_[i].store(gettid());
      // pause: a spin without it competes for the core's pipeline with its SMT sibling,
      // which on a VM may be the other vCPU (docs/design/idle-polling.md).
      while (!stop_.load(std::memory_order_relaxed)) cpu_relax();
    });
  }
  log.info("idle poll: %zu CPUs kept out of halt by SCHED_IDLE spinners", cpus.size());
}

IdlePoller::~IdlePoller() {
  stop_.store(true);
  for (auto& t : threads_) t.join();
}

std::vector<pid_t> IdlePoller::thread_ids() const {
  std::vector<pid_t> ids;
  for (const auto& t : tids_) {
    if (const pid_t id = t.load(); id != 0) ids.push_back(id);
  }
  return ids;
}

}  // namespace tweezers::common
