#pragma once
// Progress of a trial run on stderr: done / total trials (--trials) or elapsed / planned
// wall time (--duration), the running success rate and an ETA. On a terminal one line is
// redrawn in place; elsewhere (a pipe, a log file) plain lines are printed now and then.
// The text is built by a pure function so it can be tested without a terminal.
#include <cstddef>
#include <cstdio>
#include <string>

namespace tweezers::trials {

// What the run was asked to do: a trial count or a wall-clock duration (> 0 wins).
struct ProgressPlan {
  std::size_t total_trials = 0;
  double duration_s = 0.0;
};

struct ProgressSnapshot {
  std::size_t done = 0;
  std::size_t grasped = 0;
  double elapsed_s = 0.0;
  std::string what;  // the last trial's scenario and outcome
};

// How far along the plan is, in [0, 1] (never beyond, whatever the counts say).
double progress_fraction(const ProgressPlan& plan, const ProgressSnapshot& s);
// Seconds still to go, or a negative number when nothing can be said yet.
double progress_eta_s(const ProgressPlan& plan, const ProgressSnapshot& s);
// "1m05s", "42s", "?" (negative).
std::string format_duration(double seconds);
// One progress line (no newline, no carriage return). bar_width > 0 draws a bar of that
// many characters first; 0 draws none.
std::string format_progress(const ProgressPlan& plan, const ProgressSnapshot& s, int bar_width);

class Progress {
 public:
  // tty: redraw one line in place (stderr is a terminal); otherwise plain lines.
  Progress(ProgressPlan plan, bool tty, std::FILE* out = stderr);
  // After each trial.
  void update(const ProgressSnapshot& s);
  // Once, after the last trial: the final line (and, on a terminal, its newline).
  void finish(const ProgressSnapshot& s);

 private:
  ProgressPlan plan_;
  bool tty_;
  std::FILE* out_;
  double last_plain_s_ = 0.0;
  bool finished_ = false;
};

}  // namespace tweezers::trials
