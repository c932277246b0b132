#pragma once
// Fast DDS's transport receive threads at the node's real-time policy, its timer thread not.
//
// A node's participant is created with the thread at normal scheduling
// (NormalSchedulingScope, housekeeping.hpp) so that Fast DDS's timer thread, woken by every
// deadline and liveliness timer restart, does not run at the pipeline's priority. But the
// same participant starts the transports' receive threads, and a node fed by UDP (the servo
// and the bridge run `--shared-memory no`; the sim hears the servo's commands by UDP) then
// gets its input at normal priority, behind whatever else the machine runs. Fast DDS 2.9 has
// no per-thread settings and leaves its threads unnamed, so the receive threads are told
// from the others by what they are blocked in once the participant exists: a UDP receive
// thread sits in recvfrom/recvmsg, a shared-memory transport receive thread in a futex whose
// word lives in one of Fast DDS's /dev/shm/fastrtps_* segments (the port's condition). The
// timer, log and watchdog threads wait on futexes in the process's own memory.
#include <sched.h>
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace tweezers::runtime {

// The ids of this process's threads (/proc/self/task), sorted.
std::vector<pid_t> thread_ids();

// What a thread of this process is doing, read from /proc/self/task/TID/syscall and maps.
enum class ThreadWait {
  kRunning,       // on a CPU or runnable: not settled yet
  kSocketRecv,    // blocked in recvfrom / recvmsg / recvmmsg
  kSharedFutex,   // blocked in a futex inside a Fast DDS shared-memory transport segment
  kPrivateFutex,  // blocked in a futex elsewhere (timer, log, watchdog, condition variables)
  kOther,         // another system call, or gone
};
ThreadWait thread_wait(pid_t tid);

struct ReceiveThreadsResult {
  int promoted = 0;   // receive threads given the policy
  int others = 0;     // threads left as they were
  int unsettled = 0;  // threads still running when the settle time ran out (left as they were)
  std::string error;  // the first sched_setscheduler failure, if any
};

// Of the threads in fresh (started by a participant's creation), gives those blocked in a
// transport receive (kSocketRecv, kSharedFutex) the policy and priority. A thread is judged
// once it has shown the same wait twice, 2 ms apart, so one caught on its way (a mutex on
// its path to recvfrom) is not misread; threads still running after settle are left alone
// and counted.
ReceiveThreadsResult promote_receive_threads(const std::vector<pid_t>& fresh, int policy,
                                             const sched_param& param,
                                             std::chrono::milliseconds settle);

}  // namespace tweezers::runtime
