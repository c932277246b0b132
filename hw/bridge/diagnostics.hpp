#pragma once
// The bridge's counters as runtime named counters (published on system/diagnostics),
// registered once at start-up and refreshed each period without allocating.
#include <array>

#include "hw/link/controller_link.hpp"
#include "hw/safety/supervisor.hpp"
#include "runtime/node.hpp"

namespace tweezers::hw::bridge {

class BridgeCounters {
 public:
  explicit BridgeCounters(runtime::Node& node);
  void update(const safety::Supervisor& sup, const link::ControllerLink& link) noexcept;

 private:
  // One per safety event but kAccepted (cmd samples are counted per topic already).
  std::array<runtime::NamedCounter*, safety::kEventCount> events_{};
  runtime::NamedCounter* sent_;
  runtime::NamedCounter* send_errors_;
  runtime::NamedCounter* states_;
  runtime::NamedCounter* out_of_order_;
  runtime::NamedCounter* foreign_;
  runtime::NamedCounter* truncated_;
  runtime::NamedCounter* bad_crc_;
  runtime::NamedCounter* bad_version_;
  runtime::NamedCounter* bad_length_;
  runtime::NamedCounter* bad_other_;
  runtime::NamedCounter* lifecycle_;
};

}  // namespace tweezers::hw::bridge
