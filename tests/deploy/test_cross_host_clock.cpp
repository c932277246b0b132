// Real time across hosts whose CLOCK_MONOTONIC differ (the camera host's is 1000 s ahead,
// a time namespace, as machines booted at different times): stamps taken on the camera
// PC (exposure) are judged on the control PC (the servo's feature freshness) and compared
// by the monitor (features_to_command). With the default time base every feature is
// stale; with TWEEZERS_CLOCK=tai on every host (CLOCK_TAI is one clock for all the
// namespaces, as PTP makes it for machines) they are fresh and the trials complete.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "virtual_cell.hpp"

namespace {

using tweezers::test::bin_path;
using tweezers::test::host_launch_argv;
using tweezers::test::HostProcess;
using tweezers::test::slurp;
using tweezers::test::source_path;
using tweezers::test::VirtualCell;
namespace fs = std::filesystem;

constexpr int kDomain = 0;  // inside the test's own namespaces: nothing else is there
constexpr int kTrials = 2;
const std::vector<std::string> kHosts = {"camera_pc@1000", "control_pc", "runner"};

struct RunResult {
  int trials_status = -1;
  nlohmann::json trials;   // the runner's report.json
  nlohmann::json monitor;  // the monitor's last report
  std::string logs;
};

// One real-time run of kTrials upward trials; env goes to every process on every host.
RunResult run_real_time(const std::string& dir, const std::vector<std::string>& env) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunResult r;
  VirtualCell cell(kHosts, true, dir + "/cell.log");
  if (!cell.error().empty()) {
    r.logs = cell.error();
    return r;
  }
  const std::string monitor_json = dir + "/monitor.jsonl";
  {
    HostProcess camera(
        cell.prefix(), "camera_pc",
        host_launch_argv("camera_pc.yaml", kDomain,
                         {"--set", "sim.arg=--realtime", "--set", "monitor.arg=--json-out", "--set",
                          "monitor.arg=" + monitor_json}),
        dir + "/camera_pc.log", env);
    HostProcess control(cell.prefix(), "control_pc", host_launch_argv("control_pc.yaml", kDomain),
                        dir + "/control_pc.log", env);
    {
      HostProcess trials(
          cell.prefix(), "runner",
          {bin_path("tweezers-trials"), "--attach", "--realtime", "--domain",
           std::to_string(kDomain), "--scenario", "upward", "--trials", std::to_string(kTrials),
           "--seed", "1", "--out", dir + "/trials", "--ready-timeout", "20", "--trial-timeout", "6",
           "--qos", source_path("config/qos/tweezers.xml")},
          dir + "/trials.log", env);
      r.trials_status = trials.wait_for(std::chrono::seconds(20 + 6 * kTrials + 15));
    }
    // The monitor writes its final report when the launcher stops it.
    camera.stop();
    control.stop();
    r.logs = "---- trials\n" + slurp(dir + "/trials.log") + "---- camera_pc\n" +
             slurp(camera.log()) + "---- control_pc\n" + slurp(control.log());
  }
  try {
    r.trials = nlohmann::json::parse(slurp(dir + "/trials/report.json"));
  } catch (const std::exception&) {
    // No report: the runner failed before its trials (the caller's assertions say so).
  }
  std::istringstream lines(slurp(monitor_json));
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) r.monitor = nlohmann::json::parse(line, nullptr, false);
  }
  return r;
}

struct ServoCounts {
  long long features = -1;  // samples its features reader took
  long long stale = -1;     // steps it judged stale (features or joint state)
};

ServoCounts servo_counts(const nlohmann::json& monitor) {
  ServoCounts c;
  if (!monitor.is_object() || !monitor.contains("nodes")) return c;
  for (const auto& n : monitor["nodes"]) {
    if (n.value("node", "") != "servo") continue;
    c.stale = n["counters"].value("stale_features", -1LL);
    for (const auto& t : n["topics"]) {
      if (t.value("topic", "") == "vision/features" && t.value("endpoint", "") == "reader") {
        c.features = t.value("samples", -1LL);
      }
    }
  }
  return c;
}

nlohmann::json stage(const nlohmann::json& monitor, const std::string& name) {
  if (monitor.is_object() && monitor.contains("stages")) {
    for (const auto& s : monitor["stages"]) {
      if (s.value("stage", "") == name) return s;
    }
  }
  return nlohmann::json::object();
}

TEST(CrossHostClock, TaiKeepsFeaturesFreshAcrossHostsWhereMonotonicDoesNot) {
  const std::string base = ::testing::TempDir() + "cross_host_clock";
  {
    // The environment first: what the test needs and cannot make is a skip that says so.
    fs::create_directories(base);
    VirtualCell probe(kHosts, true, base + "/probe.log");
    if (!probe.error().empty()) GTEST_SKIP() << probe.error();
  }

  const RunResult mono = run_real_time(base + "/monotonic", {});
  const RunResult tai = run_real_time(base + "/tai", {"TWEEZERS_CLOCK=tai"});
  const ServoCounts m = servo_counts(mono.monitor);
  const ServoCounts t = servo_counts(tai.monitor);
  const auto m_stage = stage(mono.monitor, "features_to_command");
  const auto t_stage = stage(tai.monitor, "features_to_command");
  std::printf("monotonic: servo %lld stale of %lld features; features_to_command invalid %lld\n",
              m.stale, m.features, m_stage.value("invalid", -1LL));
  std::printf(
      "tai:       servo %lld stale of %lld features; features_to_command invalid %lld, "
      "p50 %.0f us\n",
      t.stale, t.features, t_stage.value("invalid", -1LL),
      t_stage.contains("total") ? t_stage["total"].value("p50_us", -1.0) : -1.0);

  // The default: the camera host's exposure stamps are 1000 s in the control host's
  // future, so every step is stale and every features_to_command
  // stamp pair runs backwards. Shows the offset is real in this cell, so the tai run
  // proves a fix. Half, not all: the servo may skip to the latest of several samples.
  ASSERT_GT(m.features, 50) << mono.logs;
  EXPECT_GT(m.stale * 2, m.features) << mono.logs;
  EXPECT_GT(m_stage.value("invalid", 0LL) * 2, m.features) << mono.monitor.dump();

  // TAI on every host: fresh; loose bounds, as a loaded 2-core machine in real time
  // misses some 2 ms frames anyway, with equal clocks too. The trials must be decided by
  // the sim (exit 0); on a small machine they may end as "timeout" (no grasp within the
  // window) with either clock: three hosts' pipelines on two loaded cores miss most 2 ms
  // deadlines. Grasp rates are not this test's business.
  EXPECT_EQ(tai.trials_status, 0) << tai.logs;
  ASSERT_GT(t.features, 50) << tai.logs;
  EXPECT_LT(t.stale * 2, t.features) << tai.logs;
  EXPECT_LT(t_stage.value("invalid", 0LL) * 2, t.features) << tai.monitor.dump();
  ASSERT_TRUE(tai.trials.contains("scenarios")) << tai.logs;
  EXPECT_EQ(tai.trials["scenarios"][0]["trials"].get<int>(), kTrials);
  EXPECT_EQ(tai.monitor.value("time_base", ""), "tai");
  EXPECT_EQ(mono.monitor.value("time_base", ""), "monotonic");
}

}  // namespace
