#include "sim/world/rng.hpp"

#include <cmath>
#include <numbers>

namespace tweezers::sim {

double SimRng::normal() noexcept {
  if (has_cached_) {
    has_cached_ = false;
    return cached_;
  }
  // 1 - unit() lies in (0, 1], so the logarithm is finite.
  const double r = std::sqrt(-2.0 * std::log(1.0 - unit()));
  const double phi = 2.0 * std::numbers::pi * unit();
  cached_ = r * std::sin(phi);
  has_cached_ = true;
  return r * std::cos(phi);
}

}  // namespace tweezers::sim
