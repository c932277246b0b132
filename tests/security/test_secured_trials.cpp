// The secured pipeline completes trials: tweezers-trials --security DIR, which every
// process it starts (launcher, sim, tracker, servo, monitor) inherits as
// $TWEEZERS_SECURITY_DIR, each loading the certificate of its own node name.
//
// Debian's Fast DDS 2.9.1 now and then leaves two secured participants unmatched for
// good (the sim never hears the servo; no security error is logged), so the trials get
// no outcome. That is a library fault, not a permission: the test says so and runs the
// pipeline a second time; both runs failing fails the test (docs/design/security-model.md).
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
                          " --scenario plane_slide --json --trials 4 --seed 7 --trial-timeout 10" +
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

TEST(SecuredPipeline, CompletesLockstepTrials) {
  const std::string dir = security_test::fresh_dir("trials_dir");
  security_test::make_security(dir);
  TrialsRun run = run_secured(dir, security_test::fresh_dir("trials_out"));
  if (run.exit_code != 0) {
    std::printf(
        "security figures: first secured run got no outcome (sim heard no servo/status %d "
        "times): running again\n",
        count(run.log, "no servo/status"));
    run = run_secured(dir, security_test::fresh_dir("trials_out_2"));
  }
  ASSERT_EQ(run.exit_code, 0) << run.log;
  ASSERT_TRUE(run.report.contains("trials"));
  ASSERT_EQ(run.report["trials"].size(), 4u);
  int grasped = 0;
  for (const auto& t : run.report["trials"]) {
    EXPECT_NE(t["outcome"], "no_result") << t.dump();
    grasped += t["outcome"] == "grasped" ? 1 : 0;
  }
  // Every process of the pipeline ran secured, under its own identity.
  for (const char* id : {"sim", "tracker", "servo", "monitor"}) {
    EXPECT_NE(run.log.find("DDS Security on: identity '" + std::string(id) + "'"),
              std::string::npos)
        << id << " did not run secured:\n"
        << run.log;
  }
  // Also a Fast DDS 2.9.1 fault: secured participants often hang in their destructor;
  // the launcher kills them after its grace period. Reported, not failed on.
  std::printf(
      "security figures: secured lockstep plane_slide: %d of 4 grasped, %d of 4 "
      "processes killed at exit after the grace period\n",
      grasped, count(run.log, "did not stop within"));
}
