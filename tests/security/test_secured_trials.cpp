// The secured pipeline completes trials: tweezers-trials --security DIR, which every
// process it starts (launcher, sim, tracker, servo, monitor) inherits as
// $TWEEZERS_SECURITY_DIR, each loading the certificate of its own node name.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../pipeline/run_tool.hpp"
#include "security_dirs.hpp"

TEST(SecuredPipeline, CompletesLockstepTrials) {
  const std::string dir = security_test::fresh_dir("trials_dir");
  security_test::make_security(dir);
  const std::string out = security_test::fresh_dir("trials_out");
  const std::string cmd = bin("tweezers-trials") + " --security " + dir +
                          " --scenario plane_slide --json --trials 4 --seed 7 --domain " +
                          std::to_string(test_domain()) + " --out " + out + " --launch " +
                          source("config/launch/sim.yaml") + " --qos " +
                          source("config/qos/tweezers.xml");
  const ToolResult r = run_tool(cmd);
  std::ifstream log_file(out + "/pipeline.log");
  std::stringstream log;
  log << log_file.rdbuf();
  ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << log.str();
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["trials"].size(), 4u);
  int grasped = 0;
  for (const auto& t : report["trials"]) {
    EXPECT_NE(t["outcome"], "no_result") << t.dump();
    grasped += t["outcome"] == "grasped" ? 1 : 0;
  }
  // Every process of the pipeline ran secured, under its own identity.
  for (const char* id : {"sim", "tracker", "servo", "monitor"}) {
    EXPECT_NE(log.str().find("DDS Security on: identity '" + std::string(id) + "'"),
              std::string::npos)
        << id << " did not run secured:\n"
        << log.str();
  }
  std::printf("security figures: secured lockstep plane_slide: %d of 4 grasped, wall %.1f s\n",
              grasped, report.value("wall_s", -1.0));
}
