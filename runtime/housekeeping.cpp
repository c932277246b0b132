#include "runtime/housekeeping.hpp"

#include <pthread.h>

namespace tweezers::runtime {

NormalSchedulingScope::NormalSchedulingScope() noexcept {
  if (pthread_getschedparam(pthread_self(), &policy_, &param_) != 0) return;
  if (policy_ != SCHED_FIFO && policy_ != SCHED_RR) return;
  sched_param normal{};
  normal.sched_priority = 0;
  // Lowering one's own priority needs no privilege, so this only fails on a bad thread.
  dropped_ = pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal) == 0;
}

NormalSchedulingScope::~NormalSchedulingScope() {
  if (!dropped_) return;
  // Going back up needs the privilege the process started with (CAP_SYS_NICE or an rtprio
  // limit), which it still has: the launcher or the unit gave it before exec.
  pthread_setschedparam(pthread_self(), policy_, &param_);
}

}  // namespace tweezers::runtime
