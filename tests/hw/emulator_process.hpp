#pragma once
// Starts tweezers-hw-emulator from TWEEZERS_BIN_DIR on a free port (--port 0, read back
// from its --json line) and stops it with SIGTERM, keeping its final counters.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/hw/child_process.hpp"

namespace tweezers::hw::testing {

class EmulatorProcess {
 public:
  explicit EmulatorProcess(const std::vector<std::string>& extra = {}) : child_(args(extra)) {
    const std::string line = child_.read_line(10'000);
    const auto at = line.find("\"listening\":");
    if (at == std::string::npos) throw std::runtime_error("emulator did not start: '" + line + "'");
    port_ = static_cast<std::uint16_t>(std::stoi(line.substr(at + 12)));
  }

  std::uint16_t port() const { return port_; }
  pid_t pid() const { return child_.pid(); }

  // SIGTERM, wait, and return its final JSON counters.
  std::string stop() {
    std::string rest;
    child_.stop(&rest);
    return rest;
  }

  // The integer after "key": in a JSON text (first occurrence).
  static long long field(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    if (at == std::string::npos) throw std::runtime_error("no '" + key + "' in " + json);
    return std::stoll(json.substr(at + key.size() + 3));
  }

 private:
  static std::vector<std::string> args(const std::vector<std::string>& extra) {
    std::vector<std::string> a = {
        env_or_throw("TWEEZERS_BIN_DIR") + "/tweezers-hw-emulator",
        "--config",
        env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/services/hw_emulator.yaml",
        "--port",
        "0",
        "--json",
        "--log-level",
        "warn"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  ChildProcess child_;
  std::uint16_t port_ = 0;
};

}  // namespace tweezers::hw::testing
