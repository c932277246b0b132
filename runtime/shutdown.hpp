#pragma once
// Clean shutdown on SIGINT/SIGTERM without a global flag: the signals are blocked in
// every thread (construct this first in main, before any thread starts, so threads
// inherit the mask) and one thread waits for them with sigwait.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace tweezers::runtime {

class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  bool requested() const noexcept { return requested_.load(std::memory_order_relaxed); }
  // Sleeps up to timeout; true if shutdown was requested (before or during the wait).
  bool wait_for(std::chrono::nanoseconds timeout);
  void request();
  int signal_number() const noexcept { return signal_.load(); }

 private:
  void watch();
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  std::mutex mutex_;
  std::condition_variable cv_;
  std::thread watcher_;
};

}  // namespace tweezers::runtime
