#pragma once
// The lock a lifecycle host holds over its node's state. Two things std::mutex does not do:
//   - priority inheritance: a SCHED_OTHER delivery thread holding it is raised to the
//     priority of the real-time thread waiting for it (the sim's clock, the servo's host),
//     instead of leaving that thread behind whatever else runs at normal priority;
//   - it knows whether the calling thread holds it. A node's write can be delivered
//     in-process, in the writing thread, to a reader of the same node (a composed sim,
//     tracker and servo close the loop sim -> ... -> sim inside the frame's write); that
//     delivery must not lock again, and the host defers it (runtime/lifecycle.hpp).
#include <pthread.h>

#include <atomic>
#include <mutex>
#include <thread>

namespace tweezers::runtime {

class StateMutex {
 public:
  StateMutex() noexcept;
  ~StateMutex();
  StateMutex(const StateMutex&) = delete;
  StateMutex& operator=(const StateMutex&) = delete;

  void lock() noexcept;
  bool try_lock() noexcept;
  void unlock() noexcept;
  // True in the thread that holds it, false in any other (read without the lock: no other
  // thread can store this thread's id).
  bool held_by_this_thread() const noexcept {
    return owner_.load(std::memory_order_relaxed) == std::this_thread::get_id();
  }

 private:
  pthread_mutex_t mutex_;
  std::atomic<std::thread::id> owner_{};
};

using StateLock = std::unique_lock<StateMutex>;

}  // namespace tweezers::runtime
