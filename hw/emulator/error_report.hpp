#pragma once
// The emulator's bad-datagram counters while it runs: one log line when they grew since
// the last line and at least a period has passed, so a flood is seen at once but logged
// once a period, not once a datagram (and not only at exit). Plain data, no I/O.
#include <cstdint>
#include <optional>
#include <string>

#include "hw/emulator/server.hpp"

namespace tweezers::hw::emulator {

class ErrorReport {
 public:
  explicit ErrorReport(std::uint64_t period_ns) : period_ns_(period_ns) {}

  // The line to log now, if any: "bad datagrams: 12 (+12 in 1.0 s): bad_crc 10, ...".
  std::optional<std::string> update(const ServerCounters& c, std::uint64_t now_ns);

 private:
  std::uint64_t period_ns_;
  std::uint64_t last_total_ = 0;
  std::uint64_t last_ns_ = 0;
  bool any_ = false;
};

// Rejected datagrams of every reason, wrong model hash, oversize and full reply queue.
std::uint64_t error_total(const ServerCounters& c) noexcept;

}  // namespace tweezers::hw::emulator
