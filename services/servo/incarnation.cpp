#include "services/servo/incarnation.hpp"

#include <unistd.h>

#include <random>

#include "common/clock.hpp"

namespace tweezers::servo {

namespace {

// splitmix64's finaliser: spreads the time and pid over every bit.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t new_incarnation() {
  std::uint64_t entropy = 0;
  try {
    std::random_device rd;
    entropy = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  } catch (...) {
    // No entropy source: the time and the pid alone still differ between two starts.
  }
  const auto pid = static_cast<std::uint64_t>(::getpid());
  const std::uint64_t value = entropy ^ mix(common::monotonic_ns() ^ (pid << 40));
  return value == 0 ? 1 : value;
}

}  // namespace tweezers::servo
