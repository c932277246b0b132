#pragma once
// Starts one child process for the supervisor: fork, then in the child (async-signal-safe
// calls only) its own process group, stdin from /dev/null, stdout and stderr into pipes,
// default signal handling, the requested scheduling, and exec. What went wrong between
// fork and exec comes back through a close-on-exec pipe.
#include <sys/types.h>

#include <string>
#include <vector>

namespace tweezers::launch {

struct SpawnRequest {
  std::vector<std::string> argv;  // argv[0]: the resolved executable
  std::vector<std::string> env;   // "NAME=VALUE", the child's whole environment
  int rt_priority = 0;            // SCHED_FIFO 1..99; 0: normal scheduling
  std::vector<int> cpus;          // CPU affinity; empty: any CPU
};

struct SpawnResult {
  pid_t pid = -1;   // > 0: the child runs
  int out_fd = -1;  // its stdout and stderr, non-blocking
  int err_fd = -1;
  std::string error;  // no child: "cannot fork", "cannot create pipes" (errno in error_code)
  int error_code = 0;
  int exec_errno = 0;  // no child: exec failed with this errno (the child was reaped)
  std::vector<std::string> warnings;  // scheduling the kernel refused; it runs anyway
};

SpawnResult spawn_child(const SpawnRequest& request);

// The child's environment: ours, with additions replacing any same name.
std::vector<std::string> make_environment(
    const std::vector<std::pair<std::string, std::string>>& additions);

}  // namespace tweezers::launch
