// The secured pipeline starts and completes trials, start after start: tweezers-trials
// --security DIR, which every process it starts (launcher, sim, tracker, servo, monitor)
// inherits as $TWEEZERS_SECURITY_DIR, each loading the certificate of its own node name.
// Each start must give every trial an outcome: the runner starts the first trial only
// once every link of the lockstep loop has matched on both of its sides
// (docs/design/security-model.md, "Start-up").
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../pipeline/run_tool.hpp"
#include "security_dirs.hpp"

namespace {

struct TrialsRun {
  int exit_code = -1;
  nlohmann::json report;
  std::string log;
};

TrialsRun run_secured(const std::string& dir, const std::string& out) {
  const std::string cmd = bin_path("tweezers-trials") + " --security " + dir +
                          " --scenario plane_slide --json --trials 2 --seed 7 --trial-timeout 20" +
                          " --domain " + std::to_string(test_domain()) + " --out " + out +
                          " --launch " + source_path("config/launch/sim.yaml") + " --qos " +
                          source_path("config/qos/tweezers.xml");
  const ToolResult r = run_tool(cmd);
  TrialsRun run;
  run.exit_code = r.exit_code;
  std::ifstream log_file(out + "/pipeline.log");
  std::stringstream log;
  log << log_file.rdbuf();
  run.log = log.str();
  try {
    run.report = nlohmann::json::parse(r.out);
  } catch (const std::exception&) {
  }
  return run;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(SecuredPipeline, StartsAndCompletesLockstepTrialsFiveTimes) {
  const std::string dir = security_test::fresh_dir("trials_dir");
  security_test::make_security(dir);
  constexpr int kStarts = 5;
  int grasped = 0;
  int killed = 0;
  for (int start = 1; start <= kStarts; ++start) {
    const TrialsRun run =
        run_secured(dir, security_test::fresh_dir("trials_out_" + std::to_string(start)));
    ASSERT_EQ(run.exit_code, 0) << "start " << start << " of " << kStarts << ":\n" << run.log;
    ASSERT_TRUE(run.report.contains("trials"));
    ASSERT_EQ(run.report["trials"].size(), 2u);
    for (const auto& t : run.report["trials"]) {
      EXPECT_NE(t["outcome"], "no_result") << "start " << start << ": " << t.dump();
      grasped += t["outcome"] == "grasped" ? 1 : 0;
    }
    // Every process of the pipeline ran secured, under its own identity.
    for (const char* id : {"sim", "tracker", "servo", "monitor"}) {
      EXPECT_NE(run.log.find("DDS Security on: identity '" + std::string(id) + "'"),
                std::string::npos)
          << id << " did not run secured:\n"
          << run.log;
    }
    // A Fast DDS 2.9.1 fault: secured participants often hang in their destructor; the
    // launcher kills them after its grace period. Reported, not failed on.
    killed += count(run.log, "did not stop within");
  }
  std::printf(
      "security figures: secured lockstep plane_slide, %d starts: %d of %d trials grasped, "
      "%d processes killed at exit after the grace period\n",
      kStarts, grasped, 2 * kStarts, killed);
}
