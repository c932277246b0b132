// config/launch/sim-composed.yaml: the sim, the tracker and the servo in one process
// (tweezers-container), the monitor apart, driven by tweezers-trials in lockstep and in
// real time. Lockstep outcomes and times are those of separate processes (the golden
// file), and the monitor, in another process, still sees every topic.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_tool.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped file, its paths made absolute, with the monitor writing its reports to
// monitor_out (what a test can read of what the monitor saw) and sim_args, a YAML list's
// items, given to the sim when not empty.
std::string composed_launch_file(const tweezers::test::TempDir& dir, const std::string& monitor_out,
                                 const std::string& sim_args = "") {
  std::string text = read_text(source_path("config/launch/sim-composed.yaml"));
  EXPECT_FALSE(text.empty()) << "no config/launch/sim-composed.yaml";
  for (std::size_t at = 0; (at = text.find("../", at)) != std::string::npos;) {
    text.replace(at, 3, source_path("config/"));
  }
  const std::string monitor = "executable: tweezers-monitor\n";
  const auto at = text.find(monitor);
  EXPECT_NE(at, std::string::npos);
  text.insert(at + monitor.size(), "    args: [\"--json-out\", \"" + monitor_out + "\"]\n");
  if (!sim_args.empty()) {
    const std::string sim = "executable: tweezers-sim\n";
    const auto sim_at = text.find(sim);
    EXPECT_NE(sim_at, std::string::npos);
    text.insert(sim_at + sim.size(), "    args: [" + sim_args + "]\n");
  }
  return dir.write("sim-composed.yaml", text);
}

nlohmann::json run_trials(const std::string& launch, const std::string& out_dir,
                          const std::string& options) {
  const std::string cmd = bin_path("tweezers-trials") + " --json --domain " +
                          std::to_string(test_domain()) + " --out " + out_dir + " --launch " +
                          launch + " --qos " + source_path("config/qos/tweezers.xml") + " " +
                          options;
  const ToolResult r = run_tool(cmd);
  EXPECT_EQ(r.exit_code, 0) << cmd;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "tweezers-trials printed no JSON report: " << e.what() << "\n" << r.out;
    return {};
  }
}

// One process for the three nodes, stopped by its SIGTERM (none killed).
void expect_composed_and_clean(const std::string& out_dir) {
  const std::string log = read_text(out_dir + "/pipeline.log");
  EXPECT_NE(log.find("launch: started pipeline"), std::string::npos) << log;
  for (const char* alone : {"started sim ", "started tracker ", "started servo "}) {
    EXPECT_EQ(log.find(alone), std::string::npos) << alone << "\n" << log;
  }
  EXPECT_EQ(log.find("killing it"), std::string::npos) << log;
  EXPECT_NE(log.find("launch: pipeline: exited with status 0"), std::string::npos) << log;
}

// The monitor's last report counts samples on every topic of the pipeline.
void expect_monitor_saw_every_topic(const std::string& monitor_out) {
  std::istringstream lines(read_text(monitor_out));
  nlohmann::json last;
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) last = nlohmann::json::parse(line);
  }
  ASSERT_TRUE(last.contains("topics")) << "no monitor report in " << monitor_out;
  for (const char* topic : {"camera/frame", "vision/features", "hand/joint_state",
                            "hand/joint_command", "servo/status"}) {
    long long samples = -1;
    for (const auto& t : last["topics"]) {
      if (t["topic"] == topic) samples = t["samples"].get<long long>();
    }
    EXPECT_GT(samples, 0) << topic << " in " << last["topics"].dump();
  }
}

// Lockstep repeats per seed, bit for bit: composed, the same outcomes and times as
// separate processes (the golden file).
void expect_golden_lockstep(const std::string& launch, const std::string& out_dir) {
  const auto golden =
      nlohmann::json::parse(read_text(source_path("tests/pipeline/data/lockstep_seed7.json")));
  const auto report = run_trials(launch, out_dir, "--scenario all --trials 3 --seed 7");
  ASSERT_TRUE(report.contains("trials"));
  const auto& trials = report["trials"];
  ASSERT_EQ(trials.size(), golden.size());
  for (std::size_t i = 0; i < golden.size(); ++i) {
    for (const char* key : {"scenario", "seed", "outcome", "time_to_grasp_ms"}) {
      EXPECT_EQ(trials[i][key], golden[i][key]) << "trial " << i << ": " << key;
    }
  }
}

}  // namespace

TEST(Composed, LockstepTrialsMatchTheGoldenFileAndTheMonitorSeesEveryTopic) {
  const tweezers::test::TempDir dir("composed_lockstep");
  const std::string monitor_out = dir.file("monitor.jsonl");
  const std::string launch = composed_launch_file(dir, monitor_out);
  expect_golden_lockstep(launch, dir.file("out"));
  expect_composed_and_clean(dir.file("out"));
  expect_monitor_saw_every_topic(monitor_out);
}

// The tracker takes each frame in the writer's own payload (--frame-data-sharing off): the
// frame it tracks is still the one written, trial by trial, and the monitor in its own
// process still gets every topic, the frames by the shared-memory transport.
TEST(Composed, FramesInPlaceGiveTheSameLockstepTrials) {
  const tweezers::test::TempDir dir("composed_in_place");
  const std::string monitor_out = dir.file("monitor.jsonl");
  const std::string launch =
      composed_launch_file(dir, monitor_out, "\"--frame-data-sharing\", \"off\"");
  expect_golden_lockstep(launch, dir.file("out"));
  expect_composed_and_clean(dir.file("out"));
  expect_monitor_saw_every_topic(monitor_out);
}

TEST(Composed, RealTimeTrialsEachHaveAnOutcome) {
  const tweezers::test::TempDir dir("composed_realtime");
  const std::string monitor_out = dir.file("monitor.jsonl");
  const std::string launch = composed_launch_file(dir, monitor_out);
  const auto report =
      run_trials(launch, dir.file("out"), "--realtime --scenario plane_slide --trials 3 --seed 7");
  ASSERT_TRUE(report.contains("scenarios"));
  const auto& s = report["scenarios"][0];
  EXPECT_EQ(s["trials"].get<int>(), 3);
  EXPECT_EQ(s["outcomes"]["no_result"].get<int>(), 0) << s.dump();
  // Frame to command applied was measured on the trials' frames.
  EXPECT_GT(s["e2e_latency_us"]["count"].get<long long>(), 0) << s.dump();
  EXPECT_EQ(report["mode"], "realtime");
  expect_composed_and_clean(dir.file("out"));
  expect_monitor_saw_every_topic(monitor_out);
}
