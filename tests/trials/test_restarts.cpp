// The launcher's lines in pipeline.log read into restart counts and outages, the trials
// that met an outage marked, and both in the report.
#include <gtest/gtest.h>

#include <sstream>

#include "services/trials/report.hpp"
#include "services/trials/restarts.hpp"

namespace tweezers::trials {
namespace {

// As tweezers-launch writes them, node lines ("name | ...") between.
const char* kLog =
    "[info] launch: started sim (pid 100) at t=10.000000 s: /bin/tweezers-sim\n"
    "[info] launch: started tracker (pid 101) at t=10.500000 s: /bin/tweezers-tracker\n"
    "tracker | [info] tracker: started tracker (pid 5) at t=1.0 s: not the launcher\n"
    "[warn] launch: tracker killed by signal 9 (Killed) after 9.50 s at t=20.000000 s; restart "
    "1 of 5 in 0.50 s\n"
    "[info] launch: started tracker (pid 102) at t=20.500000 s: /bin/tweezers-tracker\n"
    "[warn] launch: tracker exited with status 3 after 2.00 s at t=22.500000 s; restart 2 of 5 "
    "in 1.00 s\n"
    "[info] launch: started tracker (pid 103) at t=23.500000 s: /bin/tweezers-tracker\n"
    "[error] launch: servo killed by signal 11 (Segmentation fault) after 30.00 s at "
    "t=40.000000 s (no restarts left)\n"
    "[info] launch: sim exited with status 0 after 50.00 s\n";

RestartReport parsed() {
  std::istringstream in(kLog);
  return parse_launch_log(in);
}

TEST(Restarts, CountsAndOutagesPerProcess) {
  const RestartReport r = parsed();
  ASSERT_EQ(r.processes.size(), 3U);
  EXPECT_EQ(r.processes[0].name, "sim");
  EXPECT_EQ(r.processes[0].restarts, 0);
  EXPECT_TRUE(r.processes[0].outages.empty());  // a clean exit is no outage
  const ProcessRestarts& tracker = r.processes[1];
  EXPECT_EQ(tracker.starts, 3);
  EXPECT_EQ(tracker.restarts, 2);
  ASSERT_EQ(tracker.outages.size(), 2U);
  EXPECT_DOUBLE_EQ(tracker.outages[0].down_s, 20.0);
  EXPECT_DOUBLE_EQ(tracker.outages[0].up_s, 20.5);
  EXPECT_EQ(tracker.outages[0].status, "killed by signal 9 (Killed)");
  EXPECT_DOUBLE_EQ(tracker.outages[1].up_s, 23.5);
  const ProcessRestarts& servo = r.processes[2];
  EXPECT_EQ(servo.restarts, 0);
  ASSERT_EQ(servo.outages.size(), 1U);
  EXPECT_DOUBLE_EQ(servo.outages[0].down_s, 40.0);
  EXPECT_LT(servo.outages[0].up_s, 0.0);
  EXPECT_EQ(r.total_restarts(), 2);
}

TEST(Restarts, TrialsThatMetAnOutageAreMarked) {
  RestartReport r = parsed();
  std::vector<std::pair<std::string, std::vector<TrialRecord>>> trials(1);
  auto trial = [](double start_s, double wall_s) {
    TrialRecord t;
    t.started_ns = static_cast<std::uint64_t>(start_s * 1e9);
    t.wall_s = wall_s;
    return t;
  };
  trials[0].first = "plane_slide";
  trials[0].second = {trial(18.0, 1.0),   // before the kill
                      trial(19.5, 1.0),   // the kill during it
                      trial(20.2, 0.1),   // while the tracker was down
                      trial(21.0, 1.0),   // after it was back
                      trial(23.0, 0.2),   // the second outage
                      trial(45.0, 1.0)};  // the servo never came back
  mark_restart_overlaps(r, trials);
  const auto& t = trials[0].second;
  EXPECT_FALSE(t[0].restart_overlap);
  EXPECT_TRUE(t[1].restart_overlap);
  EXPECT_TRUE(t[2].restart_overlap);
  EXPECT_FALSE(t[3].restart_overlap);
  EXPECT_TRUE(t[4].restart_overlap);
  EXPECT_TRUE(t[5].restart_overlap);
  EXPECT_EQ(r.trials_overlapped, 4U);

  const std::string json = format_json({}, {}, trials, {}, &r, 10.0);
  EXPECT_NE(json.find(R"("restart_overlap":true)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("restarts":{"total":2,"trials_overlapped":4)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"({"name":"tracker","starts":3,"restarts":2,"outages":[{"down_s":10)"),
            std::string::npos)
      << json;
  const std::string table = format_restarts(r, 10.0);
  EXPECT_NE(table.find("restarts: tracker 2 (killed by signal 9 (Killed) at 10.000 s, back at "
                       "10.500 s;"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("servo 0 (killed by signal 11 (Segmentation fault) at 30.000 s, not back)"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("trials overlapping a restart: 4"), std::string::npos) << table;
  std::istringstream quiet("[info] launch: started sim (pid 1) at t=1.000000 s: /bin/x\n");
  EXPECT_EQ(format_restarts(parse_launch_log(quiet), 0.0), "restarts: none\n");
}

// The current pipeline.log (tweezers-launch's lines from a real run): every line led by its
// ISO 8601 wall-clock stamp, a node's own stamp moved in front of its name.
TEST(Restarts, ReadsTheTimestampedLogFormat) {
  std::istringstream in(
      "2026-12-20T13:14:20.022582Z [info] launch: started monitor (pid 18407) at "
      "t=7806.816235 s: /opt/tweezers/build/bin/tweezers-monitor --config "
      "/opt/tweezers/config/services/monitor.yaml --domain 31 --qos "
      "/opt/tweezers/config/qos/tweezers.xml\n"
      "2026-12-20T13:14:20.030126Z [info] launch: started sim (pid 18409) at t=7806.823746 s: "
      "/opt/tweezers/build/bin/tweezers-sim --config "
      "/opt/tweezers/config/services/sim.yaml --domain 31 --qos "
      "/opt/tweezers/config/qos/tweezers.xml\n"
      "2026-12-20T13:14:20.423667Z tracker | [info] tracker: tracking camera/frame -> "
      "vision/features (domain 31)\n"
      "2026-12-20T13:14:20.500000Z tracker | [info] launch: started tracker (pid 5) at t=1.0 s: "
      "not the launcher\n"
      "2026-12-20T13:14:21.394478Z servo   | [info] servo: trial 0 stop (): reset\n"
      "2026-12-20T13:14:21.535502Z [warn] launch: monitor killed by signal 9 (Killed) after "
      "1.51 s at t=7808.329078 s; restart 1 of 3 in 0.50 s\n"
      "2026-12-20T13:14:22.040934Z [info] launch: started monitor (pid 18466) at "
      "t=7808.834497 s: /opt/tweezers/build/bin/tweezers-monitor --config "
      "/opt/tweezers/config/services/monitor.yaml --domain 31 --qos "
      "/opt/tweezers/config/qos/tweezers.xml\n"
      "2026-12-20T13:14:22.582153Z [info] launch: stopping: received Terminated\n"
      "2026-12-20T13:14:22.732562Z [info] launch: sim exited with status 0\n");
  const RestartReport r = parse_launch_log(in);
  ASSERT_EQ(r.processes.size(), 2U);
  const ProcessRestarts& monitor = r.processes[0];
  EXPECT_EQ(monitor.name, "monitor");
  EXPECT_EQ(monitor.starts, 2);
  EXPECT_EQ(monitor.restarts, 1);
  ASSERT_EQ(monitor.outages.size(), 1U);
  EXPECT_DOUBLE_EQ(monitor.outages[0].down_s, 7808.329078);
  EXPECT_DOUBLE_EQ(monitor.outages[0].up_s, 7808.834497);
  EXPECT_EQ(monitor.outages[0].status, "killed by signal 9 (Killed)");
  EXPECT_EQ(r.processes[1].name, "sim");
  EXPECT_EQ(r.processes[1].starts, 1);
  EXPECT_TRUE(r.processes[1].outages.empty());
  EXPECT_EQ(r.total_restarts(), 1);  // the tracker's "launch:" text is a node line
  EXPECT_DOUBLE_EQ(monitor.outages[0].restart_in_s, 0.5);
  EXPECT_LT(pending_restart_s(r), 0.0);  // the monitor is back
}

TEST(Restarts, ARestartStillInBackoffIsPending) {
  std::istringstream in(
      "2026-12-20T13:14:20.022582Z [info] launch: started monitor (pid 18407) at "
      "t=7806.816235 s: /bin/tweezers-monitor\n"
      "2026-12-20T13:14:21.535502Z [warn] launch: monitor killed by signal 9 (Killed) after "
      "1.51 s at t=7808.329078 s; restart 1 of 3 in 0.50 s\n");
  const RestartReport r = parse_launch_log(in);
  EXPECT_DOUBLE_EQ(pending_restart_s(r), 0.5);
  // No restart left, or none asked for: nothing to wait for.
  EXPECT_LT(pending_restart_s(parsed()), 0.0);
}

TEST(Restarts, NoLogReadsAsNoRestarts) {
  const RestartReport r = read_launch_log("/nonexistent/pipeline.log");
  EXPECT_TRUE(r.processes.empty());
  EXPECT_EQ(format_restarts(r, 0.0), "");
}

}  // namespace
}  // namespace tweezers::trials
