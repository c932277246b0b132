#pragma once
// The sim's messages into the runner's plain data: a trial's outcome (outcome_stats.hpp)
// and a frame of ground truth into the trajectory the figures are drawn from
// (figures.hpp).
#include "msgs/tweezersPubSubTypes.h"
#include "services/trials/figures.hpp"
#include "services/trials/outcome_stats.hpp"

namespace tweezers::trials {

// The sim's outcome; "running" and anything unknown are no result.
Outcome outcome_of(msgs::TrialOutcome o);

// One frame of ground truth appended to the trajectory; the target's image position is
// NaN while it is hidden.
void add_frame(Trajectory& t, const msgs::GroundTruth& g);

// A trial's record once the sim decided it: its outcome and, for a grasp, the time from
// the target's first sight to the grasp (left at -1 when the target was never seen).
void decide(TrialRecord& r, const msgs::GroundTruth& g);

}  // namespace tweezers::trials
