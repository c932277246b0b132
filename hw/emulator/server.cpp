#include "hw/emulator/server.hpp"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/clock.hpp"

namespace tweezers::hw::emulator {

Server::Server(Plant plant, link::UdpSocket socket, FaultConfig faults)
    : plant_(std::move(plant)),
      socket_(std::move(socket)),
      faults_(faults),
      rng_(faults.seed),
      queue_(256) {
  if (!(faults_.drop_fraction >= 0.0 && faults_.drop_fraction <= 1.0)) {
    throw std::invalid_argument("emulator: drop_fraction must be in [0, 1]");
  }
}

bool Server::coin() noexcept {
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return u < faults_.drop_fraction;
}

void Server::handle(std::span<const std::uint8_t> datagram, const link::Endpoint& from,
                    std::uint64_t now_ns) noexcept {
  const protocol::DecodeError e = protocol::decode(datagram, cmd_);
  if (e != protocol::DecodeError::kOk) {
    ++counters_.rejected[static_cast<std::size_t>(e)];
    return;
  }
  if (!plant_.apply(cmd_, now_ns)) {
    ++counters_.wrong_model;
    return;
  }
  ++counters_.commands;
  if (faults_.silent_after != 0 && counters_.replies >= faults_.silent_after) {
    if (counters_.silenced == 0) silent_since_ns_ = now_ns;
    ++counters_.silenced;
    if (cmd_.mode != protocol::ControlMode::kHold) {
      ++counters_.silent_motion;
      counters_.silent_motion_window_ns = now_ns - silent_since_ns_;
    }
    return;
  }
  if (faults_.drop_fraction > 0.0 && coin()) {
    ++counters_.dropped;
    return;
  }
  plant_.fill_state(state_);
  state_.seq = seq_++;
  state_.stamp_ns = now_ns;
  const std::size_t size = protocol::encode(state_, tx_);
  if (size == 0) return;
  if (faults_.delay_ns == 0) {
    if (socket_.send_to(std::span<const std::uint8_t>(tx_.data(), size), from)) {
      ++counters_.replies;
    }
    return;
  }
  if (queued_ == queue_.size()) {
    ++counters_.queue_full;
    return;
  }
  Pending& p = queue_[(head_ + queued_) % queue_.size()];
  p.due_ns = now_ns + faults_.delay_ns;
  p.to = from;
  p.size = size;
  std::copy_n(tx_.begin(), size, p.bytes.begin());
  ++queued_;
  ++counters_.replies;
}

void Server::flush_due(std::uint64_t now_ns) noexcept {
  while (queued_ > 0 && queue_[head_].due_ns <= now_ns) {
    const Pending& p = queue_[head_];
    socket_.send_to(std::span<const std::uint8_t>(p.bytes.data(), p.size), p.to);
    head_ = (head_ + 1) % queue_.size();
    --queued_;
  }
}

void Server::serve_once(int stop_fd, std::uint64_t max_wait_ns) noexcept {
  std::uint64_t wait_ns = max_wait_ns;
  if (queued_ > 0) {
    const std::uint64_t now = common::monotonic_ns();
    const std::uint64_t due = queue_[head_].due_ns;
    wait_ns = due <= now ? 0 : std::min(max_wait_ns, due - now);
  }
  // ppoll, not poll: a sub-millisecond reply delay must not turn into a busy wait.
  const timespec timeout = common::to_timespec(wait_ns);
  pollfd fds[2] = {{socket_.fd(), POLLIN, 0}, {stop_fd, POLLIN, 0}};
  const int ready = ::ppoll(fds, stop_fd >= 0 ? 2 : 1, &timeout, nullptr);
  if (ready > 0 && stop_fd >= 0 && (fds[1].revents & POLLIN) != 0) stopped_ = true;
  link::Endpoint from;
  for (;;) {
    const long n = socket_.receive(rx_, from);
    if (n < 0) break;
    const std::uint64_t now = common::monotonic_ns();
    if (static_cast<std::size_t>(n) > protocol::kMaxDatagramSize) {
      ++counters_.oversize;
      ++counters_.rejected[static_cast<std::size_t>(protocol::DecodeError::kBadLength)];
      continue;
    }
    handle(std::span<const std::uint8_t>(rx_.data(), static_cast<std::size_t>(n)), from, now);
  }
  const std::uint64_t now = common::monotonic_ns();
  plant_.advance(now);
  flush_due(now);
}

void Server::run(int stop_fd) {
  while (!stopped_) serve_once(stop_fd, 1'000'000);
}

}  // namespace tweezers::hw::emulator
