#include "model/tweezers_spring.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/model_error.hpp"

namespace tweezers::model {

TweezersSpring::TweezersSpring(double stiffness, double preload, double max_opening)
    : k_(stiffness), preload_(preload), max_opening_(max_opening) {
  if (!(k_ > 0.0) || !std::isfinite(k_)) {
    throw ModelError("tweezers spring: stiffness " + std::to_string(k_) + " N/m must be > 0");
  }
  if (!(preload_ >= 0.0) || !std::isfinite(preload_)) {
    throw ModelError("tweezers spring: preload " + std::to_string(preload_) + " N must be >= 0");
  }
  if (!(max_opening_ > 0.0) || !std::isfinite(max_opening_)) {
    throw ModelError("tweezers spring: max opening " + std::to_string(max_opening_) +
                     " m must be > 0");
  }
}

double TweezersSpring::opening(double squeeze_force) const noexcept {
  if (!(squeeze_force > preload_)) return max_opening_;
  return std::max(0.0, max_opening_ - (squeeze_force - preload_) / k_);
}

double TweezersSpring::squeeze_for_opening(double gap) const noexcept {
  const double g = std::clamp(gap, 0.0, max_opening_);
  return preload_ + k_ * (max_opening_ - g);
}

}  // namespace tweezers::model
