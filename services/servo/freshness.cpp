#include "services/servo/freshness.hpp"

namespace tweezers::servo {

namespace {
// A stamp in the future (clock skew between hosts, or a bad message) is not trusted.
bool too_old(std::uint64_t stamp, std::uint64_t now, std::uint64_t max_age) noexcept {
  return stamp == 0 || stamp > now || now - stamp > max_age;
}
}  // namespace

StepResult Freshness::check(const FeaturesIn& f, const JointStateIn& s,
                            std::uint64_t now_ns) noexcept {
  if ((has_seq_ && f.frame_seq <= last_seq_) ||
      too_old(f.exposure_ns, now_ns, p_.max_feature_age_ns)) {
    return StepResult::kStaleFeatures;
  }
  if (too_old(s.stamp_ns, now_ns, p_.max_joint_age_ns)) return StepResult::kStaleJointState;
  has_seq_ = true;
  last_seq_ = f.frame_seq;
  return StepResult::kOk;
}

}  // namespace tweezers::servo
