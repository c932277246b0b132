// What a finished run leaves: the footer under the table, the restarts once settled, and
// the budget of trials per scenario.
#include "services/trials/run_output.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/temp_dir.hpp"

namespace tweezers::trials {
namespace {

TEST(RunOutput, FooterNamesTheModeSeedReportAndFigures) {
  RunInfo info;
  info.base_seed = 7;
  EXPECT_EQ(format_run_footer(info, "out/x", {"a.svg", "b.png"}),
            "mode: lockstep, seed 7; report out/x/report.json; plots: a.svg b.png\n");
  info.realtime = true;
  EXPECT_EQ(format_run_footer(info, "o", {}),
            "mode: realtime, seed 7; report o/report.json; plots:\n");
}

TEST(RunOutput, TextIsTheTableTheFloorTheRestartsAndTheFooter) {
  RunInfo info;
  RunResults r;
  r.summaries.push_back(summarize_trials("upward", {}, 0, {}, 1.0));
  const std::string text = format_run_text(info, r, nullptr, "o", {});
  EXPECT_EQ(text, format_table(r.summaries) + format_timer_floor(info) +
                      format_run_footer(info, "o", {}));
  RestartReport restarts;
  EXPECT_EQ(format_run_text(info, r, &restarts, "o", {}),
            format_table(r.summaries) + format_timer_floor(info) + format_restarts(restarts, 0.0) +
                format_run_footer(info, "o", {}));
}

TEST(RunOutput, ARestartDueIsWaitedForUntilStopSaysSo) {
  test::TempDir dir("run_output");
  const std::string log = dir.str() + "/pipeline.log";
  std::ofstream(log) << "[info] launch: started sim (pid 10) at t=1.000 s\n"
                     << "[warn] launch: sim killed by signal 9 (Killed) after 1.0 s at t=2.000 s; "
                        "restart 1 of 3 in 0.2 s\n";
  int looks = 0;
  const RestartReport pending = settled_restarts(log, [&] { return ++looks > 2; });
  EXPECT_GE(pending_restart_s(pending), 0.0) << "the restart never came";
  EXPECT_EQ(looks, 3) << "stopped when told";
  // Once the launcher's log says it came back, nothing is waited for.
  std::ofstream(log, std::ios::app) << "[info] launch: started sim (pid 11) at t=2.300 s\n";
  looks = 0;
  const RestartReport back = settled_restarts(log, [&] { return ++looks > 2; });
  EXPECT_LT(pending_restart_s(back), 0.0);
  EXPECT_EQ(looks, 0);
  ASSERT_EQ(back.processes.size(), 1U);
}

TEST(RunOutput, AReportThatCannotBeWrittenNamesItsFile) {
  RunInfo info;
  RunResults r;
  common::Logger log("run-output-test", common::LogLevel::kOff);
  try {
    write_report("/nonexistent/dir", info, r, nullptr, "/nonexistent/plot.py", log);
    FAIL() << "wrote into a directory that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/report.json"), std::string::npos)
        << e.what();
  }
}

TEST(RunResults, TrialsRunToTheCountOrTheScenariosShareOfTheDuration) {
  EXPECT_TRUE(wants_trial(3, 0.0, 3, 2, 1e9));
  EXPECT_FALSE(wants_trial(3, 0.0, 3, 3, 0.0));
  // 30 s over three scenarios: 10 s each, whatever the count.
  EXPECT_TRUE(wants_trial(3, 30.0, 3, 50, 9.9));
  EXPECT_FALSE(wants_trial(3, 30.0, 3, 0, 10.0));
}

}  // namespace
}  // namespace tweezers::trials
