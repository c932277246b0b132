#include "hw/bridge/diagnostics.hpp"

#include <string>

namespace tweezers::hw::bridge {

using protocol::DecodeError;

BridgeCounters::BridgeCounters(runtime::Node& node)
    : sent_(&node.counter("udp_sent")),
      send_errors_(&node.counter("udp_send_errors")),
      states_(&node.counter("udp_states")),
      out_of_order_(&node.counter("udp_out_of_order")),
      foreign_(&node.counter("udp_foreign")),
      truncated_(&node.counter("udp_rejected_truncated")),
      bad_crc_(&node.counter("udp_rejected_bad_crc")),
      bad_version_(&node.counter("udp_rejected_bad_version")),
      bad_length_(&node.counter("udp_rejected_bad_length")),
      bad_other_(&node.counter("udp_rejected_other")),
      // 0 unconfigured, 1 configured, 2 active, 3 fault: a gauge, not a count.
      lifecycle_(&node.counter("lifecycle")) {
  for (std::size_t i = 0; i < safety::kEventCount; ++i) {
    const auto e = static_cast<safety::Event>(i);
    if (e != safety::Event::kAccepted)
      events_[i] = &node.counter(std::string(safety::to_string(e)));
  }
}

void BridgeCounters::update(const safety::Supervisor& sup,
                            const link::ControllerLink& link) noexcept {
  const auto& all = sup.counters().all();
  for (std::size_t i = 0; i < safety::kEventCount; ++i) {
    if (events_[i] != nullptr) events_[i]->value.store(all[i], std::memory_order_relaxed);
  }
  const link::LinkCounters& c = link.counters();
  const auto r = [&](DecodeError e) { return c.rejected[static_cast<std::size_t>(e)]; };
  sent_->value.store(c.sent, std::memory_order_relaxed);
  send_errors_->value.store(c.send_errors, std::memory_order_relaxed);
  states_->value.store(c.states, std::memory_order_relaxed);
  out_of_order_->value.store(c.out_of_order, std::memory_order_relaxed);
  foreign_->value.store(c.foreign, std::memory_order_relaxed);
  truncated_->value.store(r(DecodeError::kTruncated), std::memory_order_relaxed);
  bad_crc_->value.store(r(DecodeError::kBadCrc), std::memory_order_relaxed);
  bad_version_->value.store(r(DecodeError::kBadVersion), std::memory_order_relaxed);
  bad_length_->value.store(r(DecodeError::kBadLength), std::memory_order_relaxed);
  bad_other_->value.store(r(DecodeError::kBadMagic) + r(DecodeError::kBadType) +
                              r(DecodeError::kBadCount) + r(DecodeError::kBadField) +
                              r(DecodeError::kNonFinite),
                          std::memory_order_relaxed);
  lifecycle_->value.store(static_cast<std::uint64_t>(sup.lifecycle()), std::memory_order_relaxed);
}

}  // namespace tweezers::hw::bridge
