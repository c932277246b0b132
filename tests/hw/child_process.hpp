#pragma once
// A child process started with posix_spawn whose stdout the test reads line by line;
// stopped with SIGTERM (after SIGCONT, in case a test paused it) and reaped.
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace tweezers::hw::testing {

inline std::string env_or_throw(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr)
    throw std::runtime_error(std::string("environment variable ") + name + " not set");
  return v;
}

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    out_ = fds[0];
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error("cannot start " + args[0]);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    stop();
    if (out_ >= 0) close(out_);
  }

  pid_t pid() const { return pid_; }

  // One line of stdout (without the newline); "" on timeout or end of output.
  std::string read_line(int timeout_ms) {
    std::string text;
    char c = 0;
    while (true) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, timeout_ms) <= 0) break;
      if (read(out_, &c, 1) != 1 || c == '\n') break;
      text += c;
    }
    return text;
  }

  // SIGTERM, then the rest of its stdout, then reap. Returns the exit status (or -1).
  int stop(std::string* rest = nullptr) {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGCONT);
    kill(pid_, SIGTERM);
    std::string all;
    for (std::string line; !(line = read_line(10'000)).empty();) all += line + "\n";
    if (rest != nullptr) *rest = all;
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
};

}  // namespace tweezers::hw::testing
