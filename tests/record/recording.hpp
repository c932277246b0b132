#pragma once
// Test helpers: tweezers-record and the known-sample publisher as child processes.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::test {

inline pid_t start_process(const std::vector<std::string>& argv, const std::string& out_file) {
  common::SpawnOptions o;
  o.stdin_null = true;
  int fd = -1;
  if (!out_file.empty()) {
    fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    o.stdout_fd = fd;
  }
  const pid_t pid = common::spawn_process(argv, o);
  if (fd >= 0) ::close(fd);
  return pid;
}

// Waits up to timeout for pid; its exit status, or -1 (then it is killed).
inline int wait_exit(pid_t pid, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

// The recorder's arguments; it creates out + ".ready" once its readers exist.
inline std::vector<std::string> record_args(int domain, const std::string& out,
                                            const std::vector<std::string>& extra = {}) {
  std::remove((out + ".ready").c_str());
  std::vector<std::string> a = {bin_path("tweezers-record"),
                                "--domain",
                                std::to_string(domain),
                                "--out",
                                out,
                                "--json",
                                "--ready-file",
                                out + ".ready"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// True once the recorder writing out has its readers (false after timeout).
inline bool wait_ready(const std::string& out, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (::access((out + ".ready").c_str(), F_OK) == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

inline std::string publisher_path() {
  return env_or("TWEEZERS_TEST_BIN_DIR", "build/tests") + std::string("/record_publisher");
}

inline void clean_shm() {
  [[maybe_unused]] const int rc = std::system("fastdds shm clean >/dev/null 2>&1");
}

}  // namespace tweezers::test
