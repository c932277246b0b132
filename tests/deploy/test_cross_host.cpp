// The sim pipeline on three hosts (network namespaces joined by veths through a bridge,
// each process tree with its own /dev/shm): camera_pc runs sim, tracker and monitor
// (config/launch/sim_hosts/camera_pc.yaml), control_pc the servo (control_pc.yaml), and
// a third host the trial runner attached to them. Features and joint state must cross
// to the servo and commands back, so trials complete only if DDS works over UDP between
// the hosts: once with the default multicast discovery, once with multicast blocked and
// a Fast DDS Discovery Server (`fastdds discovery`) on the control PC.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "virtual_cell.hpp"

namespace {

using tweezers::test::bin_path;
using tweezers::test::HostProcess;
using tweezers::test::LinkStats;
using tweezers::test::slurp;
using tweezers::test::source_path;
using tweezers::test::VirtualCell;
namespace fs = std::filesystem;

constexpr int kDomain = 0;  // inside the test's own namespaces: nothing else is there
constexpr int kTrials = 3;
// Each host's CLOCK_MONOTONIC 1000 s apart, as machines booted at different times: in
// lockstep nothing compares stamps taken on different hosts, so this must not matter.
const std::vector<std::string> kHosts = {"camera_pc", "control_pc@1000", "runner@2000"};

std::vector<std::string> host_launch(const std::string& layout) {
  // --camera-rate 0: lockstep, as tweezers-trials asks of a pipeline it launches.
  return tweezers::test::host_launch_argv(layout, kDomain, {"--camera-rate", "0"});
}

std::vector<std::string> trials_cmd(const std::string& out, int trials, int ready_timeout_s) {
  return {bin_path("tweezers-trials"),
          "--attach",
          "--domain",
          std::to_string(kDomain),
          "--scenario",
          "upward",
          "--trials",
          std::to_string(trials),
          "--seed",
          "1",
          "--json",
          "--out",
          out,
          "--ready-timeout",
          std::to_string(ready_timeout_s),
          "--trial-timeout",
          "15",
          "--qos",
          source_path("config/qos/tweezers.xml")};
}

// The pipeline on camera_pc and control_pc, stopped (and its logs kept) at destruction.
struct Pipeline {
  Pipeline(const VirtualCell& cell, const std::string& dir, const std::vector<std::string>& env)
      : camera(cell.prefix(), "camera_pc", host_launch("camera_pc.yaml"), dir + "/camera_pc.log",
               env),
        control(cell.prefix(), "control_pc", host_launch("control_pc.yaml"),
                dir + "/control_pc.log", env) {}
  std::string logs() const {
    return "---- camera_pc\n" + slurp(camera.log()) + "---- control_pc\n" + slurp(control.log());
  }
  HostProcess camera;
  HostProcess control;
};

struct TrialsRun {
  int status = -1;
  nlohmann::json report;
  std::string log;
};

TrialsRun run_trials(const VirtualCell& cell, const std::string& out, int trials,
                     int ready_timeout_s, const std::vector<std::string>& env) {
  TrialsRun r;
  {
    HostProcess p(cell.prefix(), "runner", trials_cmd(out, trials, ready_timeout_s), out + ".log",
                  env);
    r.status = p.wait_for(std::chrono::seconds(ready_timeout_s + 15 * trials + 20));
    p.stop();
  }
  r.log = slurp(out + ".log");
  try {
    r.report = nlohmann::json::parse(slurp(out + "/report.json"));
  } catch (const std::exception&) {
    // No report: the runner failed before its trials (checked by the caller).
  }
  return r;
}

void expect_trials_crossed_hosts(const TrialsRun& run, const LinkStats& camera,
                                 const LinkStats& control, const LinkStats& runner,
                                 const std::string& logs) {
  EXPECT_EQ(run.status, 0) << run.log << logs;
  ASSERT_TRUE(run.report.contains("scenarios")) << run.log << logs;
  const auto& s = run.report["scenarios"][0];
  EXPECT_EQ(s["trials"].get<int>(), kTrials);
  // 3 of 3 on one host with seed 1; a best-effort sample lost on the wire costs a
  // lockstep timeout, which may change one trial, not the point of the test.
  EXPECT_GE(s["grasped"].get<int>(), kTrials - 1) << s.dump() << "\n" << logs;
  std::printf("control_pc eth0: %llu B in, %llu B out over %d frames\n",
              static_cast<unsigned long long>(control.rx_bytes),
              static_cast<unsigned long long>(control.tx_bytes), s["frames"].get<int>());
  // The servo's host saw the traffic on its veth both ways: a trial is ~130 frames of
  // features and joint state in and commands and status out, about a kB or two per frame
  // each way (docs/deployment.md); discovery alone is a few kB.
  EXPECT_GT(control.rx_bytes, 100'000u * kTrials);
  EXPECT_GT(control.tx_bytes, 100'000u * kTrials);
  EXPECT_GT(camera.tx_bytes, 100'000u * kTrials);
  EXPECT_GT(runner.rx_bytes, 20'000u);
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CrossHost, MulticastDiscoveryTrialsOverTheVeths) {
  const std::string dir = fresh_dir("cross_host_multicast");
  VirtualCell cell(kHosts, true, dir + "/cell.log");
  if (!cell.error().empty()) GTEST_SKIP() << cell.error();
  Pipeline pipeline(cell, dir, {});
  const TrialsRun run = run_trials(cell, dir + "/trials", kTrials, 30, {});
  expect_trials_crossed_hosts(run, cell.stats("camera_pc"), cell.stats("control_pc"),
                              cell.stats("runner"), pipeline.logs());
}

TEST(CrossHost, DiscoveryServerWithMulticastBlocked) {
  const std::string dir = fresh_dir("cross_host_discovery_server");
  VirtualCell cell(kHosts, false, dir + "/cell.log");
  if (!cell.error().empty()) GTEST_SKIP() << cell.error();
  // Every participant a client of the server on the control PC.
  const std::vector<std::string> env = {"ROS_DISCOVERY_SERVER=" + cell.address("control_pc") +
                                        ":11811"};
  Pipeline pipeline(cell, dir, env);
  // Without the server nothing finds anything: multicast does not cross this switch.
  const TrialsRun alone = run_trials(cell, dir + "/no_server", 1, 6, env);
  EXPECT_NE(alone.status, 0) << alone.log;
  EXPECT_NE(alone.log.find("did not come up"), std::string::npos) << alone.log;
  // With the server (started after its clients, as after a server restart) they do.
  HostProcess server(
      cell.prefix(), "control_pc",
      {"/usr/bin/fastdds", "discovery", "-i", "0", "-l", cell.address("control_pc"), "-p", "11811"},
      dir + "/discovery_server.log");
  const TrialsRun run = run_trials(cell, dir + "/trials", kTrials, 30, env);
  expect_trials_crossed_hosts(run, cell.stats("camera_pc"), cell.stats("control_pc"),
                              cell.stats("runner"),
                              pipeline.logs() + "---- server\n" + slurp(server.log()));
}

}  // namespace
