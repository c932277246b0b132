#pragma once
// tweezers-launch as a child of a pipeline test, its output in a file the test reads for
// the PIDs the launcher logs ("started NAME (pid N)", once per start and restart).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"
#include "run_tool.hpp"

class LaunchLog {
 public:
  LaunchLog(const std::vector<std::string>& args, const std::string& log) : log_(log) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    try {
      pid_ = tweezers::common::spawn_process(args, {.stdout_fd = fd, .stderr_fd = fd});
    } catch (const std::exception&) {
      pid_ = -1;
    }
    ::close(fd);
  }
  ~LaunchLog() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
    std::system("fastdds shm clean >/dev/null 2>&1");
  }
  LaunchLog(const LaunchLog&) = delete;
  LaunchLog& operator=(const LaunchLog&) = delete;

  // Every PID the launcher logged for a process, in start order.
  std::vector<pid_t> pids_of(const std::string& name) const {
    const std::regex re("started " + name + " \\(pid ([0-9]+)\\)");
    std::vector<pid_t> out;
    std::ifstream in(log_);
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
      if (std::regex_search(line, m, re)) out.push_back(static_cast<pid_t>(std::stol(m[1])));
    }
    return out;
  }
  // The PID of the n-th start (0 = first) of a process, waiting for it; -1 if none came.
  pid_t pid_of(const std::string& name, std::chrono::milliseconds timeout,
               std::size_t nth = 0) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto pids = pids_of(name);
      if (pids.size() > nth) return pids[nth];
      if (std::chrono::steady_clock::now() >= end) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  // How many lines of the log contain text.
  int count_lines(const std::string& text) const {
    std::ifstream in(log_);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) n += line.find(text) != std::string::npos;
    return n;
  }
  bool started() const { return pid_ > 0; }
  const std::string& path() const { return log_; }

 private:
  pid_t pid_ = -1;
  std::string log_;
};

// The sim pipeline in real time under tweezers-launch on `domain`, the monitor writing its
// JSON lines to monitor_out; `extra` adds launch arguments (e.g. "--set", "NAME.env.X=Y").
inline std::vector<std::string> realtime_pipeline_args(int domain, const std::string& monitor_out,
                                                       const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {bin_path("tweezers-launch"),
                                   source_path("config/launch/sim.yaml"),
                                   "--exit-with-parent",
                                   "--domain",
                                   std::to_string(domain),
                                   "--qos",
                                   source_path("config/qos/tweezers.xml"),
                                   "--set",
                                   "sim.arg=--realtime",
                                   "--set",
                                   "monitor.arg=--json-out",
                                   "--set",
                                   "monitor.arg=" + monitor_out};
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer build runs every process several times slower: at the scenarios' 500 fps
  // its pipeline falls behind and the trials time out. At 200 fps (deadlines, sim and
  // servo all follow --camera-rate) the tests keep their meaning.
  args.insert(args.end(), {"--camera-rate", "200"});
#endif
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}
