#include "services/servo/types.hpp"

namespace tweezers::servo {

const char* to_string(Strategy s) noexcept {
  switch (s) {
    case Strategy::kNone:
      return "none";
    case Strategy::kPlane:
      return "plane";
    case Strategy::kUpward:
      return "upward";
    case Strategy::kDownward:
      return "downward";
  }
  return "?";
}

const char* to_string(Contact c) noexcept {
  switch (c) {
    case Contact::kSoftFinger:
      return "soft_finger";
    case Contact::kPoint:
      return "point";
    case Contact::kSliding:
      return "sliding";
  }
  return "?";
}

const char* to_string(GraspState g) noexcept {
  switch (g) {
    case GraspState::kWait:
      return "wait";
    case GraspState::kApproach:
      return "approach";
    case GraspState::kClose:
      return "close";
    case GraspState::kVerify:
      return "verify";
    case GraspState::kDone:
      return "done";
    case GraspState::kFailed:
      return "failed";
  }
  return "?";
}

const char* to_string(StepResult r) noexcept {
  switch (r) {
    case StepResult::kOk:
      return "ok";
    case StepResult::kStaleFeatures:
      return "stale_features";
    case StepResult::kStaleJointState:
      return "stale_joint_state";
    case StepResult::kNoTarget:
      return "no_target";
    case StepResult::kBadInput:
      return "bad_input";
  }
  return "?";
}

}  // namespace tweezers::servo
