#pragma once
// The bridge's side of the UDP link, without DDS: each control period it drains the
// controller's replies into the supervisor and sends what the supervisor decides. The
// node (hw/bridge) and the loopback tests drive it the same way:
//
//   link.receive(now);   // all pending states -> supervisor
//   link.send(now);      // supervisor.tick(now) -> one command datagram (or none)
//
// Nothing allocates after construction; receive/send are noexcept.
#include <array>
#include <cstdint>

#include "hw/link/udp_socket.hpp"
#include "hw/protocol/codec.hpp"
#include "hw/safety/supervisor.hpp"

namespace tweezers::hw::link {

struct LinkCounters {
  std::uint64_t sent = 0;          // command datagrams handed to the kernel
  std::uint64_t send_errors = 0;   // sendto failures (counted, the next period retries)
  std::uint64_t states = 0;        // valid, in-order states passed to the supervisor
  std::uint64_t out_of_order = 0;  // valid states answering an older command than the last
  std::uint64_t foreign = 0;       // datagrams from an address that is not the controller
  std::uint64_t oversize = 0;      // datagrams longer than any valid one
  std::array<std::uint64_t, protocol::kDecodeErrorCount> rejected{};  // by DecodeError
  std::uint64_t rejected_total() const noexcept;
};

class ControllerLink {
 public:
  ControllerLink(safety::Supervisor& supervisor, UdpSocket socket, Endpoint controller);

  // Drains every pending datagram; returns how many valid states arrived.
  int receive(std::uint64_t now_ns) noexcept;
  // Asks the supervisor what to send now and sends it; true when a datagram went out.
  bool send(std::uint64_t now_ns) noexcept;

  // The newest valid state and when it arrived (0 before the first).
  const protocol::StateDatagram& state() const noexcept { return state_; }
  std::uint64_t state_rx_ns() const noexcept { return state_rx_ns_; }
  // Round trip of the newest state: its arrival minus the send time of the command it
  // echoes, both on this host's clock.
  std::uint64_t last_rtt_ns() const noexcept { return last_rtt_ns_; }
  // The last tick's decision (what was, or would have been, sent).
  const safety::TickOutput& last_tick() const noexcept { return last_tick_; }
  std::uint64_t last_send_ns() const noexcept { return last_send_ns_; }

  const LinkCounters& counters() const noexcept { return counters_; }
  const UdpSocket& socket() const noexcept { return socket_; }

 private:
  safety::Supervisor& supervisor_;
  UdpSocket socket_;
  Endpoint controller_;
  std::uint32_t next_seq_ = 1;
  bool have_state_ = false;
  protocol::StateDatagram state_;
  protocol::StateDatagram scratch_;
  std::uint64_t state_rx_ns_ = 0;
  std::uint64_t last_rtt_ns_ = 0;
  std::uint64_t last_send_ns_ = 0;
  safety::TickOutput last_tick_;
  LinkCounters counters_;
  // Room for an oversized datagram, so MSG_TRUNC can tell it from a valid one.
  std::array<std::uint8_t, 2048> rx_{};
  std::array<std::uint8_t, protocol::kMaxDatagramSize> tx_{};
};

}  // namespace tweezers::hw::link
