#include "runtime/receive_threads.hpp"

#include <dirent.h>
#include <sys/syscall.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace tweezers::runtime {

namespace {

bool is_socket_receive(long nr) {
  return nr == SYS_recvfrom || nr == SYS_recvmsg || nr == SYS_recvmmsg;
}

// Whether addr lies in a mapping of one of Fast DDS's shared-memory transport segments
// (ports and data segments are /dev/shm/fastrtps_*; data-sharing pools are fast_datasharing_*,
// whose listeners are created later, at reader creation, and keep the node's policy anyway).
bool in_transport_segment(std::uintptr_t addr) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find("/dev/shm/fastrtps_") == std::string::npos) continue;
    std::uintptr_t lo = 0;
    std::uintptr_t hi = 0;
    char dash = 0;
    std::istringstream in(line);
    in >> std::hex >> lo >> dash >> hi;
    if (in && dash == '-' && addr >= lo && addr < hi) return true;
  }
  return false;
}

}  // namespace

std::vector<pid_t> thread_ids() {
  std::vector<pid_t> ids;
  DIR* d = opendir("/proc/self/task");
  if (d == nullptr) return ids;
  while (dirent* e = readdir(d)) {
    if (e->d_name[0] >= '0' && e->d_name[0] <= '9') ids.push_back(std::atoi(e->d_name));
  }
  closedir(d);
  std::sort(ids.begin(), ids.end());
  return ids;
}

ThreadWait thread_wait(pid_t tid) {
  std::ifstream f("/proc/self/task/" + std::to_string(tid) + "/syscall");
  std::string first;
  if (!(f >> first)) return ThreadWait::kOther;
  if (first == "running") return ThreadWait::kRunning;
  long nr = 0;
  try {
    nr = std::stol(first);
  } catch (const std::exception&) {
    return ThreadWait::kOther;
  }
  if (nr < 0) return ThreadWait::kRunning;  // stopped in user space: still on its way
  if (is_socket_receive(nr)) return ThreadWait::kSocketRecv;
  if (nr != SYS_futex) return ThreadWait::kOther;
  std::string arg;
  if (!(f >> arg)) return ThreadWait::kOther;
  char* end = nullptr;
  const std::uintptr_t word = std::strtoull(arg.c_str(), &end, 16);
  if (end == arg.c_str()) return ThreadWait::kOther;
  return in_transport_segment(word) ? ThreadWait::kSharedFutex : ThreadWait::kPrivateFutex;
}

ReceiveThreadsResult promote_receive_threads(const std::vector<pid_t>& fresh, int policy,
                                             const sched_param& param,
                                             std::chrono::milliseconds settle) {
  struct Seen {
    pid_t tid;
    ThreadWait last;
    bool settled;
  };
  std::vector<Seen> seen;
  for (const pid_t t : fresh) seen.push_back({t, ThreadWait::kRunning, false});
  ReceiveThreadsResult r;
  const auto end = std::chrono::steady_clock::now() + settle;
  for (;;) {
    bool all = true;
    for (Seen& s : seen) {
      if (s.settled) continue;
      const ThreadWait w = thread_wait(s.tid);
      if (w != ThreadWait::kRunning && w == s.last) {
        s.settled = true;
        if (w == ThreadWait::kSocketRecv || w == ThreadWait::kSharedFutex) {
          if (sched_setscheduler(s.tid, policy, &param) == 0) {
            ++r.promoted;
            continue;
          }
          if (r.error.empty()) {
            r.error = "sched_setscheduler(" + std::to_string(s.tid) + "): " + std::strerror(errno);
          }
        }
        ++r.others;
        continue;
      }
      s.last = w;
      all = false;
    }
    if (all) return r;
    if (std::chrono::steady_clock::now() >= end) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  for (const Seen& s : seen) {
    if (!s.settled) ++r.unsettled;
  }
  return r;
}

}  // namespace tweezers::runtime
