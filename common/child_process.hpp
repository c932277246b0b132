#pragma once
// Starting a child process (posix_spawn) the way the tools and tests need it: optional
// redirection of stdout/stderr to a file descriptor, stdin from /dev/null, its own
// process group, and a cleared signal mask (a parent that blocks SIGTERM for its
// ShutdownSignal would otherwise pass the block on).
#include <sys/types.h>

#include <string>
#include <vector>

namespace tweezers::common {

struct SpawnOptions {
  int stdout_fd = -1;  // -1: inherit
  int stderr_fd = -1;  // -1: inherit
  bool stdin_null = false;
  bool own_process_group = false;
  bool clear_signal_mask = true;
};

// Starts argv[0] (a path) with argv. Throws std::runtime_error naming it on failure.
pid_t spawn_process(const std::vector<std::string>& argv, const SpawnOptions& options = {});

}  // namespace tweezers::common
