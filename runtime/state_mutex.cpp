#include "runtime/state_mutex.hpp"

#include <exception>

namespace tweezers::runtime {

StateMutex::StateMutex() noexcept {
  pthread_mutexattr_t attr;
  pthread_mutexattr_init(&attr);
  // Where the system refuses priority inheritance the lock is a plain one.
  const bool inherits = pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT) == 0 &&
                        pthread_mutex_init(&mutex_, &attr) == 0;
  if (!inherits) pthread_mutex_init(&mutex_, nullptr);
  pthread_mutexattr_destroy(&attr);
}

StateMutex::~StateMutex() {
  pthread_mutex_destroy(&mutex_);
}

// A process-private, non-robust lock fails only on misuse (a destroyed lock, or the
// kernel refusing a priority-inheriting wait): a bug, not a state to go on in. A thread
// locking it twice deadlocks, as a normal mutex does; the host never does (held_by_this_thread).
void StateMutex::lock() noexcept {
  if (pthread_mutex_lock(&mutex_) != 0) std::terminate();
  owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
}

bool StateMutex::try_lock() noexcept {
  if (pthread_mutex_trylock(&mutex_) != 0) return false;
  owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
  return true;
}

void StateMutex::unlock() noexcept {
  owner_.store(std::thread::id{}, std::memory_order_relaxed);
  pthread_mutex_unlock(&mutex_);
}

}  // namespace tweezers::runtime
