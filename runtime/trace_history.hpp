#pragma once
// History depth of the writers whose every sample goes into a trial's trace
// (sim/ground_truth, servo/status): a whole trial's frames (0.8 s at 500 fps is 400).
// Their profile's 64 is a reliable KEEP_LAST history, so a trial runner more than 64
// frames behind (a loaded machine: lockstep does not wait for the runner) lost rows of
// its trace, and a seed's trace metrics differed between runs.
namespace tweezers::runtime {

inline constexpr int kTrialHistoryDepth = 1024;

}  // namespace tweezers::runtime
