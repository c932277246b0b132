#include "sim/world/outcome.hpp"

namespace tweezers::sim {

std::string_view outcome_name(Outcome o) noexcept {
  switch (o) {
    case Outcome::kRunning:
      return "running";
    case Outcome::kGrasped:
      return "grasped";
    case Outcome::kFlipped:
      return "flipped";
    case Outcome::kMissed:
      return "missed";
    case Outcome::kDropped:
      return "dropped";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kLost:
      return "lost";
  }
  return "unknown";
}

void TrialJudge::decide(Outcome o, double t) noexcept {
  outcome_ = o;
  outcome_time_ = t;
}

Outcome TrialJudge::update(const StepEvents& e) noexcept {
  if (outcome_ != Outcome::kRunning) return outcome_;
  if (e.target_visible && first_visible_ < 0.0) first_visible_ = e.t;
  // Physical events first: a grain knocked away is flipped even if the servo gives up
  // in the same step, because the flip is why it gave up.
  if (e.flipped) {
    decide(Outcome::kFlipped, e.t);
  } else if (e.released && held_since_ >= 0.0) {
    decide(Outcome::kDropped, e.t);
  } else if (e.held) {
    if (held_since_ < 0.0) held_since_ = e.t;
    if (e.t - held_since_ >= params_.hold_s - 1e-12) decide(Outcome::kGrasped, e.t);
  } else if (e.closed_empty || e.out_of_reach) {
    decide(Outcome::kMissed, e.t);
  } else if (e.servo_failed) {
    decide(Outcome::kLost, e.t);
  } else if (first_visible_ >= 0.0 && e.t - first_visible_ > params_.window_s + 1e-9) {
    // The window bounds the start of the grasp; a hold that began in time is allowed
    // to complete its verification.
    decide(Outcome::kTimeout, e.t);
  }
  if (!e.held && outcome_ == Outcome::kRunning) held_since_ = -1.0;
  return outcome_;
}

}  // namespace tweezers::sim
