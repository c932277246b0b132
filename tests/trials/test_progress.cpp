#include "services/trials/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace tweezers::trials {
namespace {

TEST(Progress, CountsTrialsAgainstTheTrialTotal) {
  const ProgressPlan plan{.total_trials = 30};
  const ProgressSnapshot s{.done = 10, .grasped = 9, .elapsed_s = 20.0, .what = "upward: grasped"};
  EXPECT_DOUBLE_EQ(progress_fraction(plan, s), 10.0 / 30.0);
  EXPECT_DOUBLE_EQ(progress_eta_s(plan, s), 40.0);
  EXPECT_EQ(format_progress(plan, s, 0), "10/30 trials, 90% grasped, ETA 40s (upward: grasped)");
}

TEST(Progress, DurationRunsAgainstTheClockNotTheTrialCount) {
  // The crash: a --duration run past the --trials default drew a bar of negative width.
  const ProgressPlan plan{.total_trials = 30, .duration_s = 30.0};
  const ProgressSnapshot s{.done = 40, .grasped = 20, .elapsed_s = 12.0};
  EXPECT_DOUBLE_EQ(progress_fraction(plan, s), 0.4);
  EXPECT_DOUBLE_EQ(progress_eta_s(plan, s), 18.0);
  EXPECT_EQ(format_progress(plan, s, 0), "12s/30s, 40 trials, 50% grasped, ETA 18s");
}

TEST(Progress, BarStaysWithinItsWidthWhateverTheCounts) {
  for (const ProgressPlan& plan :
       {ProgressPlan{.total_trials = 3}, ProgressPlan{.duration_s = 1.0}, ProgressPlan{}}) {
    for (const ProgressSnapshot& s :
         {ProgressSnapshot{.done = 100, .elapsed_s = 100.0}, ProgressSnapshot{},
          ProgressSnapshot{.done = 1, .elapsed_s = -5.0}}) {
      const std::string line = format_progress(plan, s, 20);
      ASSERT_GE(line.size(), 22u) << line;
      EXPECT_EQ(line.front(), '[');
      EXPECT_EQ(line[21], ']') << line;
      EXPECT_GE(progress_fraction(plan, s), 0.0);
      EXPECT_LE(progress_fraction(plan, s), 1.0);
    }
  }
}

TEST(Progress, EtaIsUnknownBeforeTheFirstTrialAndZeroAfterTheLast) {
  const ProgressPlan plan{.total_trials = 5};
  EXPECT_LT(progress_eta_s(plan, {.done = 0, .elapsed_s = 3.0}), 0.0);
  EXPECT_EQ(format_progress(plan, {.done = 0, .elapsed_s = 3.0}, 0), "0/5 trials, ETA ?");
  EXPECT_DOUBLE_EQ(progress_eta_s(plan, {.done = 7, .elapsed_s = 3.0}), 0.0);
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(65.0), "1m05s");
  EXPECT_EQ(format_duration(3725.0), "1h02m");
  EXPECT_EQ(format_duration(-1.0), "?");
}

std::string captured(bool tty, int trials, bool finish) {
  char* buf = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&buf, &size);
  {
    Progress p({.total_trials = static_cast<std::size_t>(trials)}, tty, f);
    for (int i = 1; i <= trials; ++i) {
      p.update({.done = static_cast<std::size_t>(i), .grasped = 0, .elapsed_s = i * 0.1});
    }
    if (finish) p.finish({.done = static_cast<std::size_t>(trials), .elapsed_s = trials * 0.1});
  }
  std::fclose(f);
  std::string out(buf, size);
  std::free(buf);
  return out;
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  const std::string out = captured(false, 25, true);
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  EXPECT_EQ(out.find('\033'), std::string::npos) << out;
  // Every tenth trial, then the final line.
  EXPECT_NE(out.find("trials: 10/25 trials"), std::string::npos) << out;
  EXPECT_NE(out.find("trials: 20/25 trials"), std::string::npos) << out;
  EXPECT_NE(out.find("trials: 25/25 trials"), std::string::npos) << out;
  EXPECT_EQ(out.find("trials: 11/25"), std::string::npos) << out;
}

TEST(Progress, RedrawsOneLineOnATerminalAndEndsIt) {
  const std::string out = captured(true, 3, true);
  EXPECT_EQ(out.front(), '\r');
  EXPECT_EQ(out.back(), '\n');
  EXPECT_NE(out.find("3/3 trials"), std::string::npos) << out;
}

}  // namespace
}  // namespace tweezers::trials
