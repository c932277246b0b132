#include "runtime/shutdown.hpp"

#include <pthread.h>
#include <signal.h>

namespace tweezers::runtime {

namespace {
sigset_t shutdown_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);  // internal: wakes the watcher at destruction
  return set;
}
}  // namespace

ShutdownSignal::ShutdownSignal() {
  const sigset_t set = shutdown_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([this] { watch(); });
}

ShutdownSignal::~ShutdownSignal() {
  pthread_kill(watcher_.native_handle(), SIGUSR2);
  watcher_.join();
}

void ShutdownSignal::watch() {
  const sigset_t set = shutdown_signals();
  int sig = 0;
  if (sigwait(&set, &sig) == 0 && sig != SIGUSR2) {
    signal_.store(sig);
  }
  request();
}

void ShutdownSignal::request() {
  {
    std::lock_guard lock(mutex_);
    requested_.store(true);
  }
  cv_.notify_all();
}

bool ShutdownSignal::wait_for(std::chrono::nanoseconds timeout) {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, timeout, [this] { return requested_.load(); });
  return requested_.load();
}

}  // namespace tweezers::runtime
