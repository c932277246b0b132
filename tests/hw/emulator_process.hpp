#pragma once
// Starts tweezers-hw-emulator from TWEEZERS_BIN_DIR on a free port (--port 0, read back
// from its --json line) and stops it with SIGTERM, keeping its final counters.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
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

class EmulatorProcess {
 public:
  explicit EmulatorProcess(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {
        env_or_throw("TWEEZERS_BIN_DIR") + "/tweezers-hw-emulator",
        "--config",
        env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/services/hw_emulator.yaml",
        "--port",
        "0",
        "--json",
        "--log-level",
        "warn"};
    args.insert(args.end(), extra.begin(), extra.end());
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
    if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
    const std::string line = read_until('\n', 10'000);
    const auto at = line.find("\"listening\":");
    if (at == std::string::npos) throw std::runtime_error("emulator did not start: '" + line + "'");
    port_ = static_cast<std::uint16_t>(std::stoi(line.substr(at + 12)));
  }
  EmulatorProcess(const EmulatorProcess&) = delete;
  EmulatorProcess& operator=(const EmulatorProcess&) = delete;
  ~EmulatorProcess() {
    if (pid_ > 0) stop();
    if (out_ >= 0) close(out_);
  }

  std::uint16_t port() const { return port_; }
  pid_t pid() const { return pid_; }

  // SIGTERM, wait, and return its final JSON counters.
  std::string stop() {
    if (pid_ <= 0) return final_;
    kill(pid_, SIGCONT);
    kill(pid_, SIGTERM);
    final_ = read_until('\n', 10'000);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return final_;
  }

  // The integer after "key": in a flat or nested JSON text (first occurrence).
  static long long field(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    if (at == std::string::npos) throw std::runtime_error("no '" + key + "' in " + json);
    return std::stoll(json.substr(at + key.size() + 3));
  }

 private:
  std::string read_until(char end, int timeout_ms) {
    std::string text;
    char c = 0;
    while (true) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, timeout_ms) <= 0) break;
      if (read(out_, &c, 1) != 1) break;
      if (c == end) break;
      text += c;
    }
    return text;
  }
  pid_t pid_ = -1;
  int out_ = -1;
  std::uint16_t port_ = 0;
  std::string final_;
};

}  // namespace tweezers::hw::testing
