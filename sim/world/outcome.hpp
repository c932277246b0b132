#pragma once
// The trial's outcome, decided from what happened in each step. It knows nothing of
// geometry: the world reports events (the tips caught the grain, a closing tip struck
// it, ...) and the judge applies the trial rules (sim.yaml, the scenario's hold_s) and
// the paper's 200 ms window.
#include <string_view>

namespace tweezers::sim {

enum class Outcome { kRunning, kGrasped, kFlipped, kMissed, kDropped, kTimeout, kLost };

std::string_view outcome_name(Outcome o) noexcept;

struct JudgeParams {
  double window_s = 0.2;  // grasp must start within this of the target first being visible
  double hold_s = 0.1;    // held between the tips this long counts as grasped
};

// What the world saw in one step.
struct StepEvents {
  double t = 0.0;
  bool target_visible = false;  // the grain's disc is inside the camera image
  bool held = false;            // the grain is held between the tips
  bool flipped = false;         // a closing tip struck the grain and knocked it away
  bool released = false;        // a held grain fell out of the tips
  bool closed_empty = false;    // the tips closed fully with nothing between them
  bool out_of_reach = false;    // the grain left the workspace for good
  bool servo_failed = false;    // servo/status reported GRASP_FAILED for this trial
};

class TrialJudge {
 public:
  explicit TrialJudge(JudgeParams params) noexcept : params_(params) {}

  // Folds one step in; returns the outcome, which does not change once decided.
  Outcome update(const StepEvents& e) noexcept;

  Outcome outcome() const noexcept { return outcome_; }
  double first_visible_time() const noexcept { return first_visible_; }  // -1 until seen
  double outcome_time() const noexcept { return outcome_time_; }         // -1 while running
  double held_since() const noexcept { return held_since_; }             // -1 unless held

 private:
  void decide(Outcome o, double t) noexcept;
  JudgeParams params_;
  Outcome outcome_ = Outcome::kRunning;
  double first_visible_ = -1.0;
  double outcome_time_ = -1.0;
  double held_since_ = -1.0;
};

}  // namespace tweezers::sim
