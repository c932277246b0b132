// tweezers-trials with a pipeline process SIGKILLed mid-run (the monitor, whose loss does
// not change the trials' outcomes): the launcher restarts it, and report.json gives the
// restart count and times, and marks the trials that overlapped the outage.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "common/child_process.hpp"
#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "run_tool.hpp"
#include "runtime/node.hpp"

namespace fs = std::filesystem;
namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

// The first start of a process: its pid and CLOCK_MONOTONIC start time (the launcher's t=).
std::pair<pid_t, double> first_start(const std::string& log, const std::string& name) {
  const std::regex re("launch: started " + name + " \\(pid ([0-9]+)\\) at t=([0-9.]+) s");
  std::ifstream in(log);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, re)) {
      return {static_cast<pid_t>(std::stol(m[1])), std::stod(m[2])};
    }
  }
  return {-1, 0.0};
}

}  // namespace

TEST(Pipeline, ReportGivesRestartCountsTimesAndTheTrialsThatOverlapped) {
  const int domain = test_domain();
  const std::string out = ::testing::TempDir() + "report_restarts_" + std::to_string(getpid());
  fs::create_directories(out);
  const int runner_out = ::open((out + "/runner.json").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t runner = tweezers::common::spawn_process(
      {bin_path("tweezers-trials"), "--scenario", "plane_slide", "--trials", "40", "--domain",
       std::to_string(domain), "--qos", source_path("config/qos/tweezers.xml"), "--launch",
       source_path("config/launch/sim.yaml"), "--out", out, "--json"},
      {.stdout_fd = runner_out, .stdin_null = true});
  ::close(runner_out);
  ASSERT_GT(runner, 0);

  tweezers::common::Logger log("test_report_restarts", tweezers::common::LogLevel::kWarn);
  tr::Node node({.name = "restart-report-test",
                 .domain_id = domain,
                 .qos_file = source_path("config/qos/tweezers.xml")},
                log);
  auto trials =
      node.make_reader<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents);
  msgs::TrialControl t;
  bool started = false;
  for (int i = 0; i < 600 && !started; ++i) {
    if (trials.wait(100ms)) {
      while (trials.take(t)) started = started || t.command() == msgs::TRIAL_START;
    }
  }
  ASSERT_TRUE(started) << "no trial started; see " << out << "/pipeline.log";
  const auto [monitor, started_at] = first_start(out + "/pipeline.log", "monitor");
  ASSERT_GT(monitor, 0);
  // A death within startup_s (1 s in sim.yaml) would be a failed start, stopping everything.
  // The kill comes 1.5 s after the monitor's start: the run must outlast it by far (a
  // plane_slide trial is short in lockstep, so 12 trials could end before the kill; 40
  // last seconds, and the restart 0.5 s after the kill comes well within them).
  while (static_cast<double>(tweezers::common::monotonic_ns()) / 1e9 < started_at + 1.5) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(kill(monitor, SIGKILL), 0);

  int status = 0;
  pid_t done = 0;
  for (int i = 0; i < 3000 && done == 0; ++i) {
    done = waitpid(runner, &status, WNOHANG);
    if (done == 0) std::this_thread::sleep_for(100ms);
  }
  ASSERT_EQ(done, runner) << "the runner did not finish";
  std::ifstream in(out + "/report.json");
  const auto report = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "no report.json in " << out;
  ASSERT_TRUE(report.contains("restarts")) << report.dump();
  const auto& r = report["restarts"];
  EXPECT_EQ(r["total"].get<int>(), 1) << r.dump();
  bool monitor_seen = false;
  for (const auto& p : r["processes"]) {
    if (p["name"] != "monitor") {
      EXPECT_EQ(p["restarts"].get<int>(), 0) << p.dump();
      continue;
    }
    monitor_seen = true;
    EXPECT_EQ(p["starts"].get<int>(), 2) << p.dump();
    EXPECT_EQ(p["restarts"].get<int>(), 1) << p.dump();
    ASSERT_EQ(p["outages"].size(), 1U) << p.dump();
    const auto& o = p["outages"][0];
    EXPECT_NE(o["status"].get<std::string>().find("signal 9"), std::string::npos) << o.dump();
    EXPECT_GE(o["down_s"].get<double>(), 0.0) << "killed after the first trial started";
    EXPECT_GT(o["up_s"].get<double>(), o["down_s"].get<double>()) << o.dump();
  }
  EXPECT_TRUE(monitor_seen) << r.dump();
  std::size_t marked = 0;
  for (const auto& trial : report["trials"]) marked += trial["restart_overlap"].get<bool>();
  EXPECT_GE(marked, 1U) << "the kill came during a trial; none is marked";
  EXPECT_EQ(marked, r["trials_overlapped"].get<std::size_t>());
  std::system("fastdds shm clean >/dev/null 2>&1");
}
