#include "hw/link/controller_link.hpp"

#include <utility>

namespace tweezers::hw::link {

std::uint64_t LinkCounters::rejected_total() const noexcept {
  std::uint64_t total = 0;
  for (std::uint64_t r : rejected) total += r;
  return total;
}

ControllerLink::ControllerLink(safety::Supervisor& supervisor, UdpSocket socket,
                               Endpoint controller)
    : supervisor_(supervisor), socket_(std::move(socket)), controller_(controller) {}

int ControllerLink::receive(std::uint64_t now_ns) noexcept {
  int valid = 0;
  Endpoint from;
  for (;;) {
    const long n = socket_.receive(rx_, from);
    if (n < 0) break;
    if (!(from == controller_)) {
      ++counters_.foreign;
      continue;
    }
    if (static_cast<std::size_t>(n) > protocol::kMaxDatagramSize) {
      ++counters_.oversize;
      ++counters_.rejected[static_cast<std::size_t>(protocol::DecodeError::kBadLength)];
      continue;
    }
    const auto e = protocol::decode(
        std::span<const std::uint8_t>(rx_.data(), static_cast<std::size_t>(n)), scratch_);
    if (e != protocol::DecodeError::kOk) {
      ++counters_.rejected[static_cast<std::size_t>(e)];
      continue;
    }
    // Serial-number order (wraps at 2^32): a reply to an older command than the newest
    // accepted one is late or duplicated and must not overwrite newer state.
    if (have_state_ && static_cast<std::int32_t>(scratch_.echo_seq - state_.echo_seq) <= 0) {
      ++counters_.out_of_order;
      continue;
    }
    if (!supervisor_.on_state(scratch_, now_ns)) continue;
    state_ = scratch_;
    have_state_ = true;
    state_rx_ns_ = now_ns;
    last_rtt_ns_ = now_ns >= state_.echo_stamp_ns ? now_ns - state_.echo_stamp_ns : 0;
    ++counters_.states;
    ++valid;
  }
  return valid;
}

bool ControllerLink::send(std::uint64_t now_ns) noexcept {
  last_tick_ = supervisor_.tick(now_ns);
  if (!last_tick_.send) return false;
  protocol::CommandDatagram& cmd = last_tick_.cmd;
  cmd.seq = next_seq_++;
  cmd.stamp_ns = now_ns;
  const std::size_t size = protocol::encode(cmd, tx_);
  if (size == 0 || !socket_.send_to(std::span<const std::uint8_t>(tx_.data(), size), controller_)) {
    ++counters_.send_errors;
    return false;
  }
  ++counters_.sent;
  last_send_ns_ = now_ns;
  return true;
}

}  // namespace tweezers::hw::link
