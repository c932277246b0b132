#include "hw/link/udp_socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tweezers::hw::link {
namespace {

const sockaddr* as_sockaddr(const sockaddr_in* a) {
  return reinterpret_cast<const sockaddr*>(a);
}
sockaddr* as_sockaddr(sockaddr_in* a) {
  return reinterpret_cast<sockaddr*>(a);
}

}  // namespace

Endpoint Endpoint::resolve(const std::string& host, std::uint16_t port) {
  Endpoint e;
  e.addr.sin_family = AF_INET;
  e.addr.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &e.addr.sin_addr) == 1) return e;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw std::runtime_error("cannot resolve UDP host '" + host + "' (port " +
                             std::to_string(port) + "): " + gai_strerror(rc));
  }
  e.addr.sin_addr = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return e;
}

std::uint16_t Endpoint::port() const noexcept {
  return ntohs(addr.sin_port);
}

std::string Endpoint::str() const {
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &addr.sin_addr, text, sizeof text);
  return std::string(text) + ":" + std::to_string(port());
}

bool Endpoint::operator==(const Endpoint& other) const noexcept {
  return addr.sin_addr.s_addr == other.addr.sin_addr.s_addr && addr.sin_port == other.addr.sin_port;
}

UdpSocket UdpSocket::bind(const std::string& host, std::uint16_t port) {
  const Endpoint local = Endpoint::resolve(host, port);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  UdpSocket s(fd);
  if (::bind(fd, as_sockaddr(&local.addr), sizeof local.addr) != 0) {
    throw std::runtime_error("cannot bind UDP " + local.str() + ": " + std::strerror(errno));
  }
  return s;
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send_to(std::span<const std::uint8_t> data, const Endpoint& to) noexcept {
  const ssize_t n =
      ::sendto(fd_, data.data(), data.size(), 0, as_sockaddr(&to.addr), sizeof to.addr);
  return n == static_cast<ssize_t>(data.size());
}

long UdpSocket::receive(std::span<std::uint8_t> buf, Endpoint& from) noexcept {
  socklen_t len = sizeof from.addr;
  // MSG_TRUNC reports the real size of an oversized datagram, so it is rejected as too
  // long instead of being decoded from its first bytes.
  const ssize_t n =
      ::recvfrom(fd_, buf.data(), buf.size(), MSG_TRUNC, as_sockaddr(&from.addr), &len);
  return n < 0 ? -1 : static_cast<long>(n);
}

bool UdpSocket::wait_readable(int timeout_ms) const noexcept {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
}

std::uint16_t UdpSocket::local_port() const noexcept {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, as_sockaddr(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

}  // namespace tweezers::hw::link
