#include "services/monitor/stall_witness.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstring>
#include <mutex>

#include "common/clock.hpp"

namespace tweezers::monitor {

std::uint64_t witness_step(std::uint64_t due_ns, std::uint64_t now_ns, std::uint64_t period_ns,
                           std::uint64_t threshold_ns, StallLog& log) noexcept {
  if (now_ns > due_ns + threshold_ns) log.add(due_ns, now_ns);
  const std::uint64_t next = due_ns + period_ns;
  if (now_ns < next) return next;
  return next + (now_ns - next) / period_ns * period_ns + period_ns;
}

namespace {

std::vector<int> allowed_cpus() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  }
  return cpus;
}

// Pins the calling thread to cpu at SCHED_FIFO priority: "" or why not.
std::string take_cpu(int cpu, int priority) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (const int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0) {
    return "cannot pin a thread to CPU " + std::to_string(cpu) + ": " + std::strerror(e);
  }
  sched_param p{};
  p.sched_priority = priority;
  if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); e != 0) {
    return "SCHED_FIFO " + std::to_string(priority) + " refused (" + std::strerror(e) +
           "; needs root or CAP_SYS_NICE)";
  }
  return "";
}

}  // namespace

StallWitness::StallWitness(StallWitnessOptions options) : options_(options) {
  if (options_.priority <= 0) {
    logs_.error = "off (stall_witness priority 0)";
    return;
  }
  const std::vector<int> cpus = allowed_cpus();
  if (cpus.empty()) {
    logs_.error = "no CPU in this process's affinity mask";
    return;
  }
  std::mutex m;
  std::string why_not;
  for (std::size_t i = 0; i < cpus.size(); ++i) {
    logs_.per_cpu.push_back(std::make_unique<StallLog>());
  }
  for (std::size_t i = 0; i < cpus.size(); ++i) {
    threads_.emplace_back([this, &m, &why_not, cpu = cpus[i], log = logs_.per_cpu[i].get()] {
      const std::string why = take_cpu(cpu, options_.priority);
      if (!why.empty()) {
        {
          std::lock_guard lock(m);
          if (why_not.empty()) why_not = why;
        }
        refused_.fetch_add(1);  // after the lock: the constructor's m may go once it counts
        return;
      }
      ready_.fetch_add(1);
      run(*log);
    });
  }
  while (ready_.load() + refused_.load() < static_cast<int>(cpus.size())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (refused_.load() > 0) {
    stop_.store(true);
    for (auto& t : threads_) t.join();
    threads_.clear();
    logs_.error = why_not;
    return;
  }
  logs_.running = true;
}

StallWitness::~StallWitness() {
  stop_.store(true);
  for (auto& t : threads_) t.join();
}

void StallWitness::run(StallLog& log) {
  const auto period = static_cast<std::uint64_t>(options_.period.count());
  const auto threshold = static_cast<std::uint64_t>(options_.threshold.count());
  std::uint64_t due = common::monotonic_ns() + period;
  while (!stop_.load(std::memory_order_relaxed)) {
    common::sleep_until_ns(due);
    due = witness_step(due, common::monotonic_ns(), period, threshold, log);
  }
}

}  // namespace tweezers::monitor
