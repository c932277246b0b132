// Composition in a launch file: the `composed:` groups, their errors (file, line and key),
// what the launcher runs for them, and the container's command line both ways.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "common/component_argv.hpp"
#include "common/config.hpp"
#include "common/launch_compose.hpp"
#include "common/launch_spec.hpp"
#include "parse_text.hpp"

namespace launch = tweezers::launch;
using tweezers::common::ComponentRun;
using tweezers::common::ConfigError;
using tweezers::common::ConfigMap;

namespace {

using launch::testing::parse;
using launch::testing::parse_error;

const char* kProcesses = R"(processes:
  - name: monitor
    executable: tweezers-monitor
    restart: on-failure
  - name: sim
    executable: tweezers-sim
    config: sim.yaml
    rt_priority: 90
    required: true
    env: {A: "1"}
  - name: tracker
    executable: /opt/bin/tweezers-tracker
    cpus: [1, 0]
    args: ["--log-level", "warn"]
    env: {A: "1", B: "2"}
  - name: servo
    executable: tweezers-servo
)";

std::string with_group(const std::string& group) {
  return "domain: 7\nqos: \"\"\ncomposed:\n" + group + kProcesses;
}

const std::string kGroup = R"(  - name: pipeline
    nodes: [sim, tracker, servo]
    restart: on-failure
    max_restarts: 2
)";

}  // namespace

TEST(LaunchCompose, ParsesAGroup) {
  const auto spec = parse(with_group(kGroup));
  ASSERT_EQ(spec.composed.size(), 1u);
  const auto& g = spec.composed[0];
  EXPECT_EQ(g.process.name, "pipeline");
  EXPECT_EQ(g.process.executable, "tweezers-container");  // the default
  EXPECT_EQ(g.nodes, (std::vector<std::string>{"sim", "tracker", "servo"}));
  EXPECT_EQ(g.process.restart, launch::RestartPolicy::kOnFailure);
  EXPECT_EQ(g.process.max_restarts, 2);
  EXPECT_EQ(g.process.where, "test.yaml:4");
  EXPECT_EQ(spec.processes.size(), 4u);  // the nodes keep their own entries
  EXPECT_TRUE(parse(std::string("domain: 1\n") + kProcesses).composed.empty());
}

TEST(LaunchCompose, RefusesBadGroupsWithFileLineAndKey) {
  const auto error = [](const std::string& group) { return parse_error(with_group(group)); };
  EXPECT_EQ(error("  - name: pipeline\n    nodes: [sim, camera]\n"),
            "test.yaml:5: key 'composed[0].nodes': no process named 'camera' (processes: "
            "monitor, sim, tracker, servo)");
  EXPECT_EQ(error("  - name: pipeline\n    nodes: []\n"),
            "test.yaml:5: key 'composed[0].nodes': lists no node");
  EXPECT_EQ(error("  - name: sim\n    nodes: [tracker]\n"),
            "test.yaml:4: key 'composed[0].name': 'sim' is also a process's name");
  EXPECT_EQ(error("  - name: a\n    nodes: [sim, tracker]\n  - name: b\n    nodes: [tracker]\n"),
            "test.yaml:7: key 'composed[1].nodes': 'tracker' is already in group 'a'");
  EXPECT_EQ(error("  - name: a\n    nodes: [sim]\n  - name: a\n    nodes: [servo]\n"),
            "test.yaml:6: key 'composed[1].name': group name 'a' is used twice");
  // A node that says how it restarts: its group restarts it, so the key is refused there.
  EXPECT_EQ(error("  - name: pipeline\n    nodes: [monitor, sim]\n"),
            "test.yaml:9: key 'processes[0].restart': 'monitor' runs in composed group "
            "'pipeline' (test.yaml:4), which starts, restarts and stops as one process: give "
            "'restart' to the group");
  EXPECT_NE(error("  - name: pipeline\n    nodes: [sim]\n    restrat: never\n")
                .find("test.yaml:6: key 'composed[0].restrat'"),
            std::string::npos);
  EXPECT_NE(error("  - name: pipeline\n").find("key 'composed[0].nodes'"), std::string::npos);
  EXPECT_NE(parse_error("domain: 1\ncomposed: []\n" + std::string(kProcesses))
                .find("key 'composed': lists no group"),
            std::string::npos);
  const std::string tool =
      std::string(kProcesses) + "  - name: script\n    executable: /bin/sh\n    dds: false\n";
  EXPECT_NE(parse_error("composed:\n  - name: p\n    nodes: [script]\n" + tool)
                .find("key 'processes[4].dds': 'script' runs in composed group 'p' (test.yaml:2): "
                      "only DDS nodes compose"),
            std::string::npos);
}

TEST(LaunchCompose, OneProcessWhereTheFirstNodeStood) {
  auto spec = parse(with_group(kGroup));
  launch::apply_override(spec, "tracker.arg=--mlock");  // --set still reaches a node
  const auto run = launch::compose(spec);
  ASSERT_EQ(run.processes.size(), 2u);
  EXPECT_TRUE(run.composed.empty());
  EXPECT_EQ(run.processes[0].name, "monitor");
  const auto& c = run.processes[1];
  EXPECT_EQ(c.name, "pipeline");
  EXPECT_EQ(c.executable, "tweezers-container");
  EXPECT_TRUE(c.required);  // the sim is
  EXPECT_EQ(c.restart, launch::RestartPolicy::kOnFailure);
  EXPECT_FALSE(c.dds);          // each node's own arguments carry --domain
  EXPECT_EQ(c.rt_priority, 0);  // the threads' own, below
  EXPECT_TRUE(c.cpus.empty());
  EXPECT_EQ(c.env, (std::vector<std::pair<std::string, std::string>>{{"A", "1"}, {"B", "2"}}));
  const auto runs = tweezers::common::parse_component_argv(c.args);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].component, "tweezers-sim");
  EXPECT_EQ(runs[0].rt_priority, 90);
  EXPECT_EQ(runs[0].args, (std::vector<std::string>{"--config", "sim.yaml", "--domain", "7"}));
  EXPECT_EQ(runs[1].component, "tweezers-tracker");  // by its executable's file name
  EXPECT_EQ(runs[1].cpus, (std::vector<int>{1, 0}));
  EXPECT_EQ(runs[1].args,
            (std::vector<std::string>{"--domain", "7", "--log-level", "warn", "--mlock"}));
  EXPECT_EQ(runs[2].component, "tweezers-servo");
  EXPECT_EQ(run.processes[1].where, "test.yaml:4");
}

TEST(LaunchCompose, DisabledGroupsAndNodes) {
  auto spec = parse(with_group(kGroup + "    enabled: false\n"));
  auto run = launch::compose(spec);
  ASSERT_EQ(run.processes.size(), 4u);  // composition off: every node a process
  EXPECT_EQ(run.processes[1].name, "sim");

  spec = parse(with_group(kGroup));
  launch::apply_override(spec, "tracker.enabled=false");
  run = launch::compose(spec);
  ASSERT_EQ(run.processes.size(), 2u);
  EXPECT_EQ(tweezers::common::parse_component_argv(run.processes[1].args).size(), 2u);

  for (const char* n : {"sim", "tracker", "servo"}) {
    launch::apply_override(spec, std::string(n) + ".enabled=false");
  }
  EXPECT_FALSE(launch::compose(spec).processes[1].enabled);
}

TEST(LaunchCompose, RefusesWhatOneProcessCannotBe) {
  auto spec = parse(with_group(kGroup));
  launch::apply_override(spec, "servo.env.A=2");
  try {
    launch::compose(spec);
    FAIL() << "two values of $A composed";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "group 'pipeline' (test.yaml:4): its nodes set $A to '1' and to '2', one "
                 "process has one environment");
  }
  spec = parse(with_group(kGroup));
  launch::apply_override(spec, "servo.dds=false");
  EXPECT_THROW(launch::compose(spec), std::invalid_argument);
  spec = parse(with_group(kGroup));
  launch::apply_override(spec, "servo.arg=--component");
  EXPECT_THROW(launch::compose(spec), std::invalid_argument);
}

TEST(ComponentArgv, RoundTripsAndRefusesBadLines) {
  const std::vector<ComponentRun> runs{{"tweezers-sim", 90, {1}, {"--config", "a b.yaml", "--"}},
                                       {"tweezers-servo", 0, {}, {}}};
  const auto argv = tweezers::common::component_argv(runs);
  EXPECT_EQ(argv, (std::vector<std::string>{"--component", "tweezers-sim", "--rt-priority", "90",
                                            "--cpus", "1", "--", "--config", "a b.yaml", "--",
                                            "--component", "tweezers-servo", "--"}));
  const auto back = tweezers::common::parse_component_argv(argv);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].args, runs[0].args);
  EXPECT_EQ(back[0].cpus, runs[0].cpus);
  EXPECT_EQ(back[0].rt_priority, 90);
  EXPECT_TRUE(back[1].args.empty());

  const auto error = [](const std::vector<std::string>& a) {
    try {
      tweezers::common::parse_component_argv(a);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({"--config", "x"}), "expected --component NAME, got '--config'");
  EXPECT_EQ(error({"--component"}), "--component needs a value");
  EXPECT_EQ(error({"--component", "tweezers-sim"}), "tweezers-sim: no '--' before its arguments");
  EXPECT_EQ(error({"--component", "tweezers-sim", "--rt-priority", "100", "--"}),
            "tweezers-sim: --rt-priority 100 is not in [0, 99]");
  EXPECT_EQ(error({"--component", "tweezers-sim", "--cpus", "1,x", "--"}),
            "tweezers-sim: --cpus item 'x' is not a whole number");
  EXPECT_EQ(error({"--component", "tweezers-sim", "--nice", "3", "--"}),
            "tweezers-sim: '--nice' is not --rt-priority, --cpus or -- (before its arguments)");
  EXPECT_THROW(tweezers::common::component_argv({{"-x", 0, {}, {}}}), std::invalid_argument);
}
