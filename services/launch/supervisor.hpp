#pragma once
// Runs the processes of a launch spec: starts them in order (delay, readiness line),
// prefixes every line they print with their name, restarts a crashed one per its policy
// with backoff, and stops them all (SIGTERM to each process group, SIGKILL after the
// grace period) on SIGINT/SIGTERM, when a required process ends, or when one fails to
// start. Single-threaded: one poll() over the children's pipes and a signalfd.
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/launch_spec.hpp"
#include "common/log.hpp"
#include "services/launch/line_buffer.hpp"

namespace tweezers::launch {

struct ProcessOutcome {
  std::string name;
  int starts = 0;
  int restarts = 0;
  bool failed = false;      // ended for good with a failure (not by the launcher's stop)
  std::string last_status;  // "exited with status 0", "killed by signal 11 (...)", "running"
};

struct LaunchResult {
  int exit_code = 0;
  std::string reason;  // why everything stopped
  std::vector<ProcessOutcome> processes;
};

class Supervisor {
 public:
  // executables[i] is the resolved path of spec.processes[i] ("" for disabled ones).
  // signal_fd is a signalfd for SIGINT, SIGTERM, SIGHUP and SIGCHLD, which the caller
  // has blocked in this (single-threaded) process.
  Supervisor(LaunchSpec spec, std::vector<std::string> executables, int signal_fd,
             common::Logger& log);
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  LaunchResult run();

  // --exit-with-parent: the parent-death signal comes once for each thread of the dying
  // parent (the kernel re-parents to its next live thread, and signals each time), so a
  // signal sent by `parent` is never a second interrupt: it does not cut the grace short.
  void set_parent(pid_t parent) { parent_ = parent; }

 private:
  enum class State { kIdle, kRunning, kWaitRestart, kDone };
  struct Instance {
    const ProcessSpec* spec = nullptr;
    std::string executable;
    pid_t pid = -1;
    std::uint64_t started_ns = 0;
    std::uint64_t restart_at_ns = 0;
    int starts = 0;
    int restarts = 0;
    State state = State::kIdle;
    bool ready = false;
    bool failed = false;
    std::string last_status = "not started";
  };
  struct Stream {
    int fd = -1;
    std::size_t process = 0;
    bool is_stderr = false;
    LineBuffer lines;
  };

  bool spawn(Instance& inst);
  void pump(std::uint64_t until_ns);
  void read_stream(Stream& s);
  void close_stream(Stream& s);
  void write_line(const Stream& s, std::string_view line);
  void handle_signals();
  void reap();
  void on_exit(Instance& inst, int status);
  void start_due_restarts();
  void request_stop(const std::string& reason, int exit_code);
  void stop_all();
  bool any_running() const;
  bool all_done() const;
  std::uint64_t next_restart_ns() const;

  LaunchSpec spec_;
  std::vector<Instance> instances_;
  std::vector<Stream> streams_;
  int signal_fd_;
  common::Logger& log_;
  std::size_t name_width_ = 0;
  bool stopping_ = false;
  bool kill_now_ = false;
  pid_t parent_ = -1;
  int exit_code_ = 0;
  std::string reason_;
};

// "exited with status 3", "killed by signal 9 (Killed)".
std::string describe_status(int wait_status);

}  // namespace tweezers::launch
