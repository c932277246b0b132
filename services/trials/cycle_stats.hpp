#pragma once
// Where a lockstep frame's wall time goes. In lockstep the sim waits for the command
// answering each frame, so trials per second are set by the cycle frame -> features ->
// command -> applied -> next frame; the stamps every message carries (msgs::Trace, read
// back from hand/joint_state.last_applied) split it into stages, by the monitor's rule
// (common/trace_stamps.hpp). Plain data, no DDS.
#include <cstdint>
#include <vector>

#include "common/stats.hpp"
#include "common/trace_stamps.hpp"

namespace tweezers::trials {

// One frame's trace, as hand/joint_state.last_applied carries it back.
using CycleStamps = common::TraceStamps;

struct CycleBreakdown {
  common::Summary tracker_us;  // frame written -> features written (transport + tracking)
  common::Summary servo_us;    // features written -> command written (transport + control)
  common::Summary command_us;  // command written -> applied by the sim (transport)
  common::Summary sim_us;      // applied -> next frame written (physics + rendering)
  common::Summary cycle_us;    // frame written -> next frame written
};

class CycleStats {
 public:
  // Stamps of consecutive frames, in order. A frame that starts a trial is not chained
  // to the one before it (the gap between trials is the runner's, not the pipeline's).
  void add(const CycleStamps& s, bool starts_trial);
  CycleBreakdown summarize() const;
  bool empty() const { return cycle_us_.empty() && tracker_us_.empty(); }

 private:
  std::vector<double> tracker_us_, servo_us_, command_us_, sim_us_, cycle_us_;
  CycleStamps prev_;
  bool have_prev_ = false;
};

}  // namespace tweezers::trials
