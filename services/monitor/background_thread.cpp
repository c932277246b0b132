#include "services/monitor/background_thread.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace tweezers::monitor {

bool lower_this_thread() noexcept {
  // On Linux a nice value belongs to the thread (its tid), not to the process.
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  return setpriority(PRIO_PROCESS, tid, 19) == 0;
}

}  // namespace tweezers::monitor
