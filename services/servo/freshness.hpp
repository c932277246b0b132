#pragma once
// Whether the inputs of a step are new enough to act on. Acting on an old frame
// servoes toward where the grain was, so a repeated or out-of-order frame (by seq), a
// frame older than max age (by exposure stamp) or an old joint state makes the step
// hold instead, and is counted.
#include <cstdint>

#include "services/servo/types.hpp"

namespace tweezers::servo {

struct FreshnessParams {
  std::uint64_t max_feature_age_ns = 0;
  std::uint64_t max_joint_age_ns = 0;
};

class Freshness {
 public:
  explicit Freshness(FreshnessParams p) noexcept : p_(p) {}
  void reset() noexcept { has_seq_ = false; }
  // kOk, kStaleFeatures or kStaleJointState. A fresh frame's seq is remembered.
  StepResult check(const FeaturesIn& f, const JointStateIn& s, std::uint64_t now_ns) noexcept;

 private:
  FreshnessParams p_;
  bool has_seq_ = false;
  std::uint64_t last_seq_ = 0;
};

}  // namespace tweezers::servo
