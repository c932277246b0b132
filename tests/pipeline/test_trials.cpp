// The sim pipeline as separate processes (sim, tracker, servo, monitor under
// tweezers-launch), driven by tweezers-trials in lockstep.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_tool.hpp"

namespace {

nlohmann::json run_trials(const std::string& scenario, int domain, const std::string& out_dir,
                          int trials, int seed) {
  const std::string cmd = bin_path("tweezers-trials") + " --scenario " + scenario +
                          " --json --trials " + std::to_string(trials) + " --seed " +
                          std::to_string(seed) + " --domain " + std::to_string(domain) + " --out " +
                          out_dir + " --launch " + source_path("config/launch/sim.yaml") +
                          " --qos " + source_path("config/qos/tweezers.xml");
  const ToolResult r = run_tool(cmd);
  EXPECT_EQ(r.exit_code, 0) << cmd;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "tweezers-trials printed no JSON report: " << e.what() << "\n" << r.out;
    return {};
  }
}

// The scenario under test comes from the environment, so ctest can run (and, for a case
// that does not pass yet, disable) each scenario on its own.
std::string scenario_under_test() {
  const char* s = std::getenv("TWEEZERS_TRIAL_SCENARIO");
  return s ? s : "plane_slide";
}

}  // namespace

TEST(Pipeline, TenLockstepTrialsGraspAtLeastEight) {
  const std::string scenario = scenario_under_test();
  const auto report =
      run_trials(scenario, test_domain(), ::testing::TempDir() + "trials_" + scenario, 10, 7);
  ASSERT_TRUE(report.contains("scenarios"));
  ASSERT_EQ(report["scenarios"].size(), 1u);
  const auto& s = report["scenarios"][0];
  EXPECT_EQ(s["scenario"], scenario);
  EXPECT_EQ(s["trials"].get<int>(), 10);
  EXPECT_GE(s["grasped"].get<int>(), 8) << s.dump();
  EXPECT_EQ(report["mode"], "lockstep");
  for (const auto& p : report["plots"]) {
    EXPECT_EQ(std::system(("test -s " + p.get<std::string>()).c_str()), 0) << p;
  }
  // The runner stops the pipeline with one SIGTERM and every node exits on it: none is
  // SIGKILLed (which leaves its shared-memory segments behind).
  std::ifstream log(::testing::TempDir() + "trials_" + scenario + "/pipeline.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_EQ(text.str().find("killing it"), std::string::npos) << text.str();
  for (const char* node : {"monitor", "sim", "tracker", "servo"}) {
    EXPECT_NE(text.str().find(std::string("launch: ") + node + ": exited with status 0"),
              std::string::npos)
        << node << " did not exit cleanly:\n"
        << text.str();
  }
}

TEST(Pipeline, SameSeedSameOutcomesAndTimesInLockstep) {
  if (std::getenv("TWEEZERS_TRIAL_SCENARIO") != nullptr)
    GTEST_SKIP() << "run once, in test_pipeline_determinism";
  const auto a = run_trials("all", test_domain(), ::testing::TempDir() + "trials_det_a", 3, 11);
  const auto b = run_trials("all", test_domain() + 1, ::testing::TempDir() + "trials_det_b", 3, 11);
  ASSERT_TRUE(a.contains("trials") && b.contains("trials"));
  ASSERT_EQ(a["trials"].size(), b["trials"].size());
  for (std::size_t i = 0; i < a["trials"].size(); ++i) {
    EXPECT_EQ(a["trials"][i]["seed"], b["trials"][i]["seed"]);
    EXPECT_EQ(a["trials"][i]["outcome"], b["trials"][i]["outcome"]) << i;
    // Lockstep runs on the image clock: the same frames, hence the same time to the frame.
    EXPECT_EQ(a["trials"][i]["time_to_grasp_ms"], b["trials"][i]["time_to_grasp_ms"]) << i;
  }
}

// Lockstep outcomes and times for a fixed seed, held to a golden file written by the
// same command: a change that is meant to leave the pipeline's behaviour alone (a
// refactoring of the servo, the sim or the tracker) must leave every trial's outcome and
// time to the frame as they were. A change that is meant to alter them rewrites the file
// (tests/pipeline/data/README.md has the command) and says why in its commit.
TEST(Pipeline, LockstepSeedSevenMatchesTheGoldenFile) {
  if (std::getenv("TWEEZERS_TRIAL_SCENARIO") != nullptr)
    GTEST_SKIP() << "run once, in test_pipeline_golden";
  std::ifstream in(source_path("tests/pipeline/data/lockstep_seed7.json"));
  ASSERT_TRUE(in) << "no tests/pipeline/data/lockstep_seed7.json";
  const nlohmann::json golden = nlohmann::json::parse(in);
  const auto report =
      run_trials("all", test_domain(), ::testing::TempDir() + "trials_golden", 3, 7);
  ASSERT_TRUE(report.contains("trials"));
  const auto& trials = report["trials"];
  ASSERT_EQ(trials.size(), golden.size());
  // Outcomes and times exactly: lockstep runs repeat per seed, bit for bit.
  for (std::size_t i = 0; i < golden.size(); ++i) {
    const std::string which = "trial " + std::to_string(i) + " " + golden[i].dump();
    for (const char* key : {"scenario", "seed", "outcome", "time_to_grasp_ms"}) {
      EXPECT_EQ(trials[i][key], golden[i][key]) << which << ": " << key;
    }
  }
}
