// The sim pipeline as separate processes (sim, tracker, servo, monitor under
// tweezers-launch), driven by tweezers-trials in lockstep.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "run_tool.hpp"

namespace {

nlohmann::json run_trials(int domain, const std::string& out_dir, int trials, int seed) {
  const std::string cmd = bin("tweezers-trials") + " --scenario all --json --trials " +
                          std::to_string(trials) + " --seed " + std::to_string(seed) +
                          " --domain " + std::to_string(domain) + " --out " + out_dir +
                          " --launch " + source("config/launch/sim.yaml") + " --qos " +
                          source("config/qos/tweezers.xml");
  const ToolResult r = run_tool(cmd);
  EXPECT_EQ(r.exit_code, 0) << cmd;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "tweezers-trials printed no JSON report: " << e.what() << "\n" << r.out;
    return {};
  }
}

}  // namespace

TEST(Pipeline, TenLockstepTrialsPerScenarioGraspAtLeastEight) {
  const auto report = run_trials(test_domain(), ::testing::TempDir() + "trials_a", 10, 7);
  ASSERT_TRUE(report.contains("scenarios"));
  ASSERT_EQ(report["scenarios"].size(), 3u);
  for (const auto& s : report["scenarios"]) {
    EXPECT_EQ(s["trials"].get<int>(), 10) << s["scenario"];
    EXPECT_GE(s["grasped"].get<int>(), 8) << s.dump();
  }
  EXPECT_EQ(report["mode"], "lockstep");
  // The report's plots exist.
  for (const auto& p : report["plots"]) {
    EXPECT_EQ(std::system(("test -s " + p.get<std::string>()).c_str()), 0) << p;
  }
}

TEST(Pipeline, SameSeedSameOutcomesInLockstep) {
  const auto a = run_trials(test_domain() + 1, ::testing::TempDir() + "trials_b", 3, 11);
  const auto b = run_trials(test_domain() + 2, ::testing::TempDir() + "trials_c", 3, 11);
  ASSERT_TRUE(a.contains("trials") && b.contains("trials"));
  ASSERT_EQ(a["trials"].size(), b["trials"].size());
  for (std::size_t i = 0; i < a["trials"].size(); ++i) {
    EXPECT_EQ(a["trials"][i]["seed"], b["trials"][i]["seed"]);
    EXPECT_EQ(a["trials"][i]["outcome"], b["trials"][i]["outcome"]) << i;
    EXPECT_EQ(a["trials"][i]["time_to_grasp_ms"], b["trials"][i]["time_to_grasp_ms"]) << i;
  }
}
