#include "runtime/teardown_deadline.hpp"

#include <cstdio>
#include <cstdlib>

namespace tweezers::runtime {

void TeardownDeadline::arm(int exit_code) {
  std::lock_guard lock(mutex_);
  if (watch_.joinable() || done_) return;
  watch_ = std::thread([this, exit_code] {
    std::unique_lock wait(mutex_);
    if (cv_.wait_for(wait, limit_, [&] { return done_; })) return;
    log_.error(
        "the DDS teardown did not finish within %lld ms (Fast DDS 2.9.1 can deadlock "
        "in a secured participant's teardown): exiting with %d",
        static_cast<long long>(limit_.count()), exit_code);
    std::fflush(nullptr);
    std::_Exit(exit_code);
  });
}

TeardownDeadline::~TeardownDeadline() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  if (watch_.joinable()) watch_.join();
}

}  // namespace tweezers::runtime
