#pragma once
// A non-blocking IPv4 UDP socket. Set-up (bind, resolve) throws with the address in
// the message; the per-datagram calls are noexcept and never block or allocate, so the
// control loop drains and sends with them.
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace tweezers::hw::link {

struct Endpoint {
  sockaddr_in addr{};
  // Numeric IPv4 or a host name, resolved once at start-up; throws std::runtime_error
  // naming host and port.
  static Endpoint resolve(const std::string& host, std::uint16_t port);
  std::uint16_t port() const noexcept;
  std::string str() const;
  bool operator==(const Endpoint& other) const noexcept;
};

class UdpSocket {
 public:
  // Binds host:port (port 0 picks a free one); throws std::runtime_error on failure.
  static UdpSocket bind(const std::string& host, std::uint16_t port);
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // True when the whole datagram was handed to the kernel.
  bool send_to(std::span<const std::uint8_t> data, const Endpoint& to) noexcept;
  // Size of the next pending datagram copied into buf (truncated datagrams report their
  // full size, larger than buf), 0 for an empty one, -1 when nothing is pending or on
  // error.
  long receive(std::span<std::uint8_t> buf, Endpoint& from) noexcept;
  // Waits up to timeout_ms (0 = just check) for a datagram; false on timeout.
  bool wait_readable(int timeout_ms) const noexcept;

  int fd() const noexcept { return fd_; }
  std::uint16_t local_port() const noexcept;

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace tweezers::hw::link
