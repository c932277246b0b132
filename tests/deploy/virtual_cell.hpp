#pragma once
// A virtual cell for tests: scripts/netns_cell.sh's hosts (network namespaces on a
// bridge, each command with its own /dev/shm) and the processes a test starts on them,
// all removed by the destructors, and by the next run's sweep when a test was killed.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::test {

// tweezers-launch of one host's layout (config/launch/sim_hosts/LAYOUT) on `domain`, with
// the project's QoS file; `extra` adds launch arguments.
inline std::vector<std::string> host_launch_argv(const std::string& layout, int domain,
                                                 const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv = {bin_path("tweezers-launch"),
                                   source_path("config/launch/sim_hosts/" + layout),
                                   "--exit-with-parent",
                                   "--domain",
                                   std::to_string(domain),
                                   "--qos",
                                   source_path("config/qos/tweezers.xml")};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}
inline std::string cell_script() {
  return source_path("scripts/netns_cell.sh");
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a command to completion (no shell), output to log; returns its exit status.
inline int run_to_end(const std::vector<std::string>& argv, const std::string& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  const pid_t pid =
      common::spawn_process(argv, {.stdout_fd = fd, .stderr_fd = fd, .stdin_null = true});
  if (fd >= 0) ::close(fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct LinkStats {
  std::uint64_t rx_bytes = 0;
  std::uint64_t tx_bytes = 0;
};

// One process on a host of the cell. The chain setpriv -> script -> ip netns exec ->
// [unshare --time, which forks] -> sh -> CMD execs in place, so the pid is CMD's own
// (unshare's on a host with a clock offset), and it dies with the test.
class HostProcess {
 public:
  HostProcess(const std::string& prefix, const std::string& host,
              const std::vector<std::string>& cmd, const std::string& log,
              const std::vector<std::string>& env = {})
      : log_(log) {
    // setpriv first: the death signal survives the execs down to CMD (or to unshare,
    // which passes it on as SIGTERM, on a host with a clock offset).
    std::vector<std::string> argv = {"/usr/bin/setpriv", "--pdeathsig", "KILL", "--",
                                     cell_script(),      "exec",        prefix, host,
                                     "/usr/bin/env"};
    argv.insert(argv.end(), env.begin(), env.end());
    argv.insert(argv.end(), cmd.begin(), cmd.end());
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_ = common::spawn_process(
        argv, {.stdout_fd = fd, .stderr_fd = fd, .stdin_null = true, .own_process_group = true});
    if (fd >= 0) ::close(fd);
  }
  HostProcess(const HostProcess&) = delete;
  HostProcess& operator=(const HostProcess&) = delete;
  ~HostProcess() { stop(); }

  // Exit status once it ended within timeout, else -1 (still running).
  int wait_for(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() > end) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return status_;
  }

  // SIGTERM to the group (the launcher stops its children; unshare --fork ignores it and
  // ends with its child), SIGKILL after 8 s.
  void stop() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGTERM);
    if (wait_for(std::chrono::seconds(8)) < 0 && pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      wait_for(std::chrono::seconds(2));
    }
  }
  const std::string& log() const { return log_; }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::string log_;
};

class VirtualCell {
 public:
  // Empty error() when the cell is up; else why it could not be made (not root, ...).
  VirtualCell(const std::vector<std::string>& hosts, bool multicast, const std::string& log)
      : log_(log) {
    static int counter = 0;
    prefix_ = "tzc" + std::to_string(::getpid()) + "x" + std::to_string(++counter);
    if (::geteuid() != 0) {
      error_ = "needs root (network namespaces): run the test as root, as CI does";
      down_done_ = true;
      return;
    }
    run_to_end({cell_script(), "sweep"}, log_);
    std::vector<std::string> argv = {cell_script(), "up", prefix_, "--owner",
                                     std::to_string(::getpid())};
    if (!multicast) argv.push_back("--no-multicast");
    argv.insert(argv.end(), hosts.begin(), hosts.end());
    if (run_to_end(argv, log_) != 0) {
      error_ = "cannot make the cell (network namespaces, veths, time namespaces): " + slurp(log_);
      down();
      return;
    }
    // A command on each host goes through what HostProcess needs: ip netns exec (its own
    // mount namespace, made a slave of the host's with mount --make-rslave /), a tmpfs on
    // /dev/shm, and for a host with a clock offset a time namespace. A chroot or a
    // container can make the namespaces yet refuse those mounts: say so, do not fail later.
    for (const auto& host : hosts) {
      const std::string name = host.substr(0, host.find('@'));
      if (run_to_end({cell_script(), "exec", prefix_, name, "/bin/true"}, log_) != 0) {
        error_ = "cannot run a command on host '" + name +
                 "' of the cell: needs root, network namespaces, a mount namespace where "
                 "'mount --make-rslave /' and a tmpfs on /dev/shm work" +
                 (host.find('@') != std::string::npos ? ", and time namespaces" : "") + ": " +
                 slurp(log_);
        down();
        return;
      }
    }
  }
  VirtualCell(const VirtualCell&) = delete;
  VirtualCell& operator=(const VirtualCell&) = delete;
  ~VirtualCell() { down(); }

  void down() {
    if (!down_done_) run_to_end({cell_script(), "down", prefix_}, log_);
    down_done_ = true;
  }
  const std::string& error() const { return error_; }
  const std::string& prefix() const { return prefix_; }

  std::string address(const std::string& host) const { return out_of({"addr", prefix_, host}); }
  LinkStats stats(const std::string& host) const {
    std::istringstream in(out_of({"stats", prefix_, host}));
    LinkStats s;
    in >> s.rx_bytes >> s.tx_bytes;
    return s;
  }

 private:
  std::string out_of(const std::vector<std::string>& args) const {
    const std::string out = log_ + ".out";
    std::vector<std::string> argv = {cell_script()};
    argv.insert(argv.end(), args.begin(), args.end());
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const pid_t pid = common::spawn_process(argv, {.stdout_fd = fd, .stdin_null = true});
    if (fd >= 0) ::close(fd);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const std::string s = slurp(out);
    const auto end = s.find_last_not_of(" \n");
    return end == std::string::npos ? std::string() : s.substr(0, end + 1);
  }

  std::string prefix_;
  std::string log_;
  std::string error_;
  bool down_done_ = false;
};

}  // namespace tweezers::test
