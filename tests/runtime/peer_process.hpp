#pragma once
// Starts a test peer process and terminates it when the test ends.
#include <signal.h>
#include <sys/wait.h>
#include <stdexcept>

#include <string>
#include <vector>

#include "common/child_process.hpp"

class PeerProcess {
 public:
  explicit PeerProcess(const std::vector<std::string>& args) {
    try {
      pid_ = tweezers::common::spawn_process(args);
    } catch (const std::exception&) {
      pid_ = -1;
    }
  }
  ~PeerProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};
