// tweezers-trials' command line: what each option sets, what it refuses and why, and the
// launcher's command line that follows from it.
#include "services/trials/options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "services/trials/outcome_stats.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::trials {
namespace {

// Options from a command line (the program's name first), as tweezers-trials reads them.
Options parse(const std::vector<std::string>& args) {
  common::Cli cli("tweezers-trials", "test");
  declare_options(cli);
  std::vector<const char*> argv{"tweezers-trials"};
  for (const auto& a : args) argv.push_back(a.c_str());
  cli.parse_or_throw(static_cast<int>(argv.size()), argv.data());
  return read_options(cli);
}

// The message of the CliError a command line raises ("" when none).
std::string refusal(const std::vector<std::string>& args) {
  try {
    parse(args);
  } catch (const common::CliError& e) {
    return e.what();
  }
  return "";
}

TEST(TrialsOptions, DefaultsAreTenLockstepTrialsOfEveryScenario) {
  const Options o = parse({});
  EXPECT_EQ(o.scenarios, kScenarios);
  EXPECT_EQ(o.trials, 10);
  EXPECT_EQ(o.seed, 1U);
  EXPECT_FALSE(o.realtime);
  EXPECT_EQ(o.floor_priority, 0) << "lockstep has no timer floor";
  EXPECT_EQ(o.launch_file, "config/launch/sim.yaml");
  EXPECT_EQ(o.out_dir, "out/trials");
  EXPECT_EQ(o.domain, 0);
  EXPECT_EQ(o.qos, "");
}

TEST(TrialsOptions, StartAttemptsAndTimeoutsAreBounded) {
  EXPECT_EQ(parse({}).start_attempts, 3);
  EXPECT_EQ(parse({"--start-attempts", "1"}).start_attempts, 1);
  EXPECT_NE(refusal({"--start-attempts", "0"}).find("--start-attempts must be 1..10"),
            std::string::npos);
  EXPECT_NE(refusal({"--start-attempts", "11"}).find("--start-attempts"), std::string::npos);
  EXPECT_NE(refusal({"--ready-timeout", "0"}).find("must be positive"), std::string::npos);
  EXPECT_NE(refusal({"--trial-timeout", "-1"}).find("must be positive"), std::string::npos);
}

TEST(TrialsOptions, OneScenarioOrAllAndNothingElse) {
  EXPECT_EQ(parse({"--scenario", "upward"}).scenarios, std::vector<std::string>{"upward"});
  EXPECT_EQ(parse_scenarios("all"), kScenarios);
  EXPECT_NE(refusal({"--scenario", "sideways"}).find("--scenario 'sideways'"), std::string::npos);
}

TEST(TrialsOptions, SeedsReplaceTheTrialCountAndExcludeDuration) {
  const Options o = parse({"--seeds", "17,4711,3"});
  EXPECT_EQ(o.trials, 3);
  EXPECT_EQ(seed_of(o, 0, 1), 4711U);
  EXPECT_EQ(seed_of(o, 2, 1), 4711U) << "every scenario runs the same seeds";
  EXPECT_EQ(refusal({"--seeds", "1", "--duration", "5"}), "--seeds and --duration exclude");
  // Without --seeds, each scenario's trials derive from --seed, and differ between scenarios.
  const Options d = parse({"--seed", "9"});
  EXPECT_EQ(seed_of(d, 1, 2), trial_seed(9, 1, 2));
  EXPECT_NE(seed_of(d, 0, 0), seed_of(d, 1, 0));
}

TEST(TrialsOptions, OutOfRangeValuesAreRefusedByName) {
  EXPECT_EQ(refusal({"--trials", "0"}), "--trials must be 1..100000");
  EXPECT_EQ(refusal({"--duration", "0"}), "--duration must be in (0, 86400] seconds");
  EXPECT_EQ(refusal({"--realtime", "--camera-rate", "0.5"}), "--camera-rate must be 1..10000 Hz");
  EXPECT_EQ(refusal({"--floor-priority", "100"}), "--floor-priority must be 0..99");
  EXPECT_NE(refusal({"--camera-rate", "500"}).find("--camera-rate needs --realtime"),
            std::string::npos);
}

TEST(TrialsOptions, RealTimeFloorDefaultsToTheLaunchFilesTopPriority) {
  const std::string launch = test::source_path("config/launch/sim.yaml");
  const Options o = parse({"--realtime", "--launch", launch});
  EXPECT_GT(o.floor_priority, 0) << "the sim runs SCHED_FIFO in " << launch;
  EXPECT_EQ(parse({"--realtime", "--launch", launch, "--floor-priority", "0"}).floor_priority, 0);
  // Attached to a pipeline whose launch file is not here: normal scheduling, no error.
  EXPECT_EQ(parse({"--realtime", "--attach", "--launch", "/nonexistent.yaml"}).floor_priority, 0);
}

TEST(TrialsOptions, LockstepLaunchesAtCameraRateZeroRealTimeAtTheGivenRate) {
  Options o = parse({"--domain", "42"});
  const std::vector<std::string> lockstep = launch_command(o, "/opt/bin", "/q.xml");
  const std::vector<std::string> head = {"/opt/bin/tweezers-launch",
                                         o.launch_file,
                                         "--exit-with-parent",
                                         "--domain",
                                         "42",
                                         "--qos",
                                         "/q.xml"};
  ASSERT_GE(lockstep.size(), head.size());
  EXPECT_TRUE(std::equal(head.begin(), head.end(), lockstep.begin()));
  EXPECT_EQ(std::vector<std::string>(lockstep.begin() + 7, lockstep.end()),
            (std::vector<std::string>{"--camera-rate", "0"}));
  o.realtime = true;
  o.camera_rate_hz = 250.0;
  const std::vector<std::string> rt = launch_command(o, "/opt/bin", "/q.xml");
  EXPECT_EQ(std::vector<std::string>(rt.begin() + 7, rt.end()),
            (std::vector<std::string>{"--set", "sim.arg=--realtime", "--camera-rate",
                                      std::to_string(250.0)}));
  o.camera_rate_hz = 0.0;
  EXPECT_EQ(launch_command(o, "/opt/bin", "/q.xml").size(), 9U) << "the launch file's rate";
}

}  // namespace
}  // namespace tweezers::trials
