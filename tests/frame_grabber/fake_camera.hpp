#pragma once
// What the tests against Aravis's fake GigE Vision camera need: finding it, running it
// (and the grabber) as child processes, and the lock on the port it binds.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"

namespace tweezers::frame_grabber::fake_camera {

using namespace std::chrono_literals;

inline constexpr const char* kFakeCamera = "arv-fake-gv-camera-0.8";

// The executable `name` on $PATH, "" when it is not there.
inline std::string find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= p.size();) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const std::string candidate = p.substr(start, end - start) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

// A process this test started: stopped by its pid (SIGTERM, then SIGKILL) and reaped.
class Process {
 public:
  Process(std::vector<std::string> argv, const std::string& log) {
    fd_ = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    pid_ = common::spawn_process(argv, {.stdout_fd = fd_, .stderr_fd = fd_, .stdin_null = true});
  }
  ~Process() {
    stop(SIGTERM, 30s);
    if (fd_ >= 0) ::close(fd_);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  pid_t pid() const { return pid_; }
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) pid_ = -1;
    return pid_ > 0;
  }
  // Returns the exit code, or -1 if it had to be killed (or was not running).
  int stop(int sig, std::chrono::milliseconds grace) {
    if (pid_ <= 0) return -1;
    kill(pid_, sig);
    const auto end = std::chrono::steady_clock::now() + grace;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(20ms);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
};

// Holds the loopback GVCP port the fake camera binds, so two tests never start one each
// at once (test_aravis_fake_camera.cpp says why).
class PortLock {
 public:
  PortLock() {
    fd_ = ::open("/tmp/tweezers-arv-fake-gvcp-3956.lock", O_RDWR | O_CREAT, 0666);
    if (fd_ >= 0) locked_ = flock(fd_, LOCK_EX) == 0;
  }
  ~PortLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool locked() const { return locked_; }

 private:
  int fd_ = -1;
  bool locked_ = false;
};

}  // namespace tweezers::frame_grabber::fake_camera
