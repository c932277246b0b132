#pragma once
// The emulator's UDP loop: answers each valid command with one state, and can be told to
// misbehave the ways a real controller link does (lose replies, answer late, go silent)
// so the bridge's safety rules can be exercised over a real socket.
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "hw/emulator/plant.hpp"
#include "hw/link/udp_socket.hpp"
#include "hw/protocol/codec.hpp"

namespace tweezers::hw::emulator {

struct FaultConfig {
  double drop_fraction = 0.0;      // probability a reply is not sent, [0, 1]
  std::uint64_t delay_ns = 0;      // every reply is sent this late
  std::uint64_t silent_after = 0;  // stop replying after this many replies (0 = never)
  std::uint64_t seed = 1;          // for drop_fraction, so a run can be repeated
};

struct ServerCounters {
  std::uint64_t commands = 0;  // valid commands applied
  std::uint64_t replies = 0;   // states sent
  std::uint64_t dropped = 0;   // replies dropped by drop_fraction
  std::uint64_t silenced = 0;  // replies not sent after silent_after
  // Commands that asked for motion (not hold) while silent, and how long after the first
  // silenced command the last of them came: how soon the other side stopped moving.
  std::uint64_t silent_motion = 0;
  std::uint64_t silent_motion_window_ns = 0;
  std::uint64_t wrong_model = 0;  // valid datagrams for another joint order
  std::uint64_t oversize = 0;
  std::uint64_t queue_full = 0;  // delayed replies that found the queue full
  std::array<std::uint64_t, protocol::kDecodeErrorCount> rejected{};
};

class Server {
 public:
  // Throws std::invalid_argument on a fault config out of its domain.
  Server(Plant plant, link::UdpSocket socket, FaultConfig faults);

  // Serves until stop_fd (a signalfd or pipe) becomes readable.
  void run(int stop_fd);
  // Handles what is pending now and sends replies that are due; waits at most
  // max_wait_ns for the first datagram (less when a delayed reply falls due sooner).
  void serve_once(int stop_fd, std::uint64_t max_wait_ns) noexcept;
  bool stopped() const noexcept { return stopped_; }

  const ServerCounters& counters() const noexcept { return counters_; }
  const link::UdpSocket& socket() const noexcept { return socket_; }
  const Plant& plant() const noexcept { return plant_; }

 private:
  struct Pending {
    std::uint64_t due_ns = 0;
    link::Endpoint to;
    std::size_t size = 0;
    std::array<std::uint8_t, protocol::kMaxDatagramSize> bytes{};
  };
  void handle(std::span<const std::uint8_t> datagram, const link::Endpoint& from,
              std::uint64_t now_ns) noexcept;
  void flush_due(std::uint64_t now_ns) noexcept;
  bool coin() noexcept;

  Plant plant_;
  link::UdpSocket socket_;
  FaultConfig faults_;
  ServerCounters counters_;
  std::uint64_t silent_since_ns_ = 0;
  std::mt19937_64 rng_;
  std::uint32_t seq_ = 1;
  bool stopped_ = false;
  protocol::CommandDatagram cmd_;
  protocol::StateDatagram state_;
  std::array<std::uint8_t, 2048> rx_{};
  std::array<std::uint8_t, protocol::kMaxDatagramSize> tx_{};
  std::vector<Pending> queue_;  // ring, allocated once
  std::size_t head_ = 0;
  std::size_t queued_ = 0;
};

}  // namespace tweezers::hw::emulator
