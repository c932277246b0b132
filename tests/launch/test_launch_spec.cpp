// The launch file parser, overrides, restart backoff, executable lookup and the line
// splitter, on plain data.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/launch_spec.hpp"
#include "parse_text.hpp"
#include "services/launch/line_buffer.hpp"

namespace launch = tweezers::launch;
using tweezers::common::ConfigError;
using tweezers::common::ConfigMap;

namespace {

using launch::testing::parse;
using launch::testing::parse_error;

const char* kGood = R"(domain: 5
camera_rate_hz: 500
grace_period_s: 2
processes:
  - name: sim
    executable: tweezers-sim
    args: ["--realtime", "--seed", "3"]
    required: true
  - name: tracker
    executable: tweezers-tracker
    config: ../services/tracker.yaml
    restart: on-failure
    max_restarts: 4
    restart_backoff_s: 0.25
    rt_priority: 80
    cpus: [1, 0]
    env:
      OMP_NUM_THREADS: "1"
  - name: tool
    executable: /bin/sh
    dds: false
    enabled: false
)";

}  // namespace

TEST(LaunchSpec, ParsesEveryField) {
  const auto spec = parse(kGood);
  EXPECT_EQ(spec.domain, 5);
  EXPECT_DOUBLE_EQ(spec.grace_period_s, 2.0);
  ASSERT_EQ(spec.processes.size(), 3u);
  const auto& sim = spec.processes[0];
  EXPECT_EQ(sim.name, "sim");
  EXPECT_TRUE(sim.required);
  EXPECT_EQ(sim.restart, launch::RestartPolicy::kNever);
  EXPECT_EQ(sim.args, (std::vector<std::string>{"--realtime", "--seed", "3"}));
  const auto& tracker = spec.processes[1];
  EXPECT_EQ(tracker.restart, launch::RestartPolicy::kOnFailure);
  EXPECT_EQ(tracker.max_restarts, 4);
  EXPECT_DOUBLE_EQ(tracker.restart_backoff_s, 0.25);
  EXPECT_EQ(tracker.rt_priority, 80);
  EXPECT_EQ(tracker.cpus, (std::vector<int>{1, 0}));
  EXPECT_EQ(sim.rt_priority, 0);  // normal scheduling unless asked
  EXPECT_TRUE(sim.cpus.empty());
  // Relative to the launch file's folder ("" for a string-loaded file).
  EXPECT_EQ(tracker.config, "../services/tracker.yaml");
  ASSERT_EQ(tracker.env.size(), 1u);
  EXPECT_EQ(tracker.env[0].first, "OMP_NUM_THREADS");
  EXPECT_FALSE(spec.processes[2].dds);
  EXPECT_FALSE(spec.processes[2].enabled);
}

TEST(LaunchSpec, RefusesUnknownKeysWithFileLineAndKey) {
  const std::string e =
      parse_error("processes:\n  - name: a\n    executable: x\n    restrat: on-failure\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("processes[0].restrat"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(LaunchSpec, RefusesBadValues) {
  EXPECT_NE(parse_error("processes:\n  - name: a\n    executable: x\n    restart: always\n")
                .find("test.yaml:4: key 'processes[0].restart'"),
            std::string::npos);
  EXPECT_NE(
      parse_error("domain: 300\nprocesses:\n  - name: a\n    executable: x\n").find("key 'domain'"),
      std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a b\n    executable: x\n").find("processes[0].name"),
            std::string::npos);
  EXPECT_NE(
      parse_error("processes:\n  - name: a\n    executable: x\n  - name: a\n    executable: y\n")
          .find("used twice"),
      std::string::npos);
  EXPECT_NE(parse_error("processes: []\n").find("lists no process"), std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a\n").find("processes[0].executable"),
            std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a\n    executable: x\n    max_restarts: -1\n")
                .find("max_restarts"),
            std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a\n    executable: x\n    rt_priority: 100\n")
                .find("test.yaml:4: key 'processes[0].rt_priority'"),
            std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a\n    executable: x\n    cpus: [1.5]\n")
                .find("whole numbers"),
            std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a\n    executable: x\n    cpus: [-1]\n")
                .find("processes[0].cpus"),
            std::string::npos);
  EXPECT_NE(parse_error("processes:\n  - name: a\n    executable: x\n    cpus: []\n")
                .find("lists no CPU"),
            std::string::npos);
}

TEST(LaunchSpec, ConfigPathsAreRelativeToTheLaunchFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("launch_spec_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "launch");
  std::ofstream(dir / "launch" / "x.yaml")
      << "qos: ../qos.xml\nprocesses:\n  - name: a\n    executable: x\n    config: ../a.yaml\n";
  std::ofstream(dir / "qos.xml") << "<dds/>";
  const auto spec = launch::load_launch_file((dir / "launch" / "x.yaml").string());
  EXPECT_EQ(spec.qos, (dir / "qos.xml").string());
  EXPECT_EQ(spec.processes[0].config, (dir / "a.yaml").string());
  // a.yaml does not exist: reported with where it was named, after overrides.
  auto problems = launch::missing_files(spec);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("x.yaml:5"), std::string::npos) << problems[0];
  std::ofstream(dir / "a.yaml") << "k: 1\n";
  EXPECT_TRUE(launch::missing_files(spec).empty());
  // A QoS file that does not exist is refused at once.
  std::filesystem::remove(dir / "qos.xml");
  EXPECT_THROW(launch::load_launch_file((dir / "launch" / "x.yaml").string()), ConfigError);
  std::filesystem::remove_all(dir);
}

TEST(LaunchSpec, OverridesApplyAndAreChecked) {
  auto spec = parse(kGood);
  launch::apply_override(spec, "sim.arg=--lockstep");
  launch::apply_override(spec, "tracker.restart=never");
  launch::apply_override(spec, "tracker.max_restarts=0");
  launch::apply_override(spec, "tool.enabled=true");
  launch::apply_override(spec, "tool.args=-c true");
  launch::apply_override(spec, "sim.env.SEED=9");
  launch::apply_override(spec, "sim.rt_priority=50");
  launch::apply_override(spec, "sim.cpus=1,0");
  launch::apply_override(spec, "tracker.rt_priority=0");
  EXPECT_EQ(spec.processes[0].rt_priority, 50);
  EXPECT_EQ(spec.processes[0].cpus, (std::vector<int>{1, 0}));
  EXPECT_EQ(spec.processes[1].rt_priority, 0);
  EXPECT_EQ(spec.processes[0].args.back(), "--lockstep");
  EXPECT_EQ(spec.processes[0].env.back().second, "9");
  EXPECT_EQ(spec.processes[1].restart, launch::RestartPolicy::kNever);
  EXPECT_EQ(spec.processes[1].max_restarts, 0);
  EXPECT_TRUE(spec.processes[2].enabled);
  EXPECT_EQ(spec.processes[2].args, (std::vector<std::string>{"-c", "true"}));

  const auto error_of = [&](const std::string& s) -> std::string {
    try {
      launch::apply_override(spec, s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of("nobody.arg=1").find("no process named 'nobody'"), std::string::npos);
  EXPECT_NE(error_of("sim.colour=red").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(error_of("sim.max_restarts=many").find("not an integer"), std::string::npos);
  EXPECT_NE(error_of("sim.required=maybe").find("not true or false"), std::string::npos);
  EXPECT_NE(error_of("sim").find("NAME.KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of("sim.rt_priority=120").find("[0, 99]"), std::string::npos);
  EXPECT_NE(error_of("sim.cpus=0,x").find("not a CPU number"), std::string::npos);
  EXPECT_THROW(launch::set_domain(spec, 233), std::invalid_argument);
  launch::set_domain(spec, 42);
  EXPECT_EQ(spec.domain, 42);
}

TEST(LaunchSpec, CommandLineAndEnvironment) {
  auto spec = parse(kGood);
  spec.qos = "/q.xml";
  const auto argv = launch::command_line(spec, spec.processes[1], "/bin/tweezers-tracker");
  EXPECT_EQ(argv, (std::vector<std::string>{"/bin/tweezers-tracker", "--config",
                                            "../services/tracker.yaml", "--domain", "5", "--qos",
                                            "/q.xml"}));
  // Not a DDS node: no --domain/--qos, only its own args.
  const auto tool = launch::command_line(spec, spec.processes[2], "/bin/sh");
  EXPECT_EQ(tool, (std::vector<std::string>{"/bin/sh"}));
  const auto env = launch::child_environment(spec, spec.processes[1]);
  const auto value_of = [&](const std::string& k) {
    for (const auto& [key, v] : env)
      if (key == k) return v;
    return std::string("<unset>");
  };
  EXPECT_EQ(value_of("TWEEZERS_DOMAIN"), "5");
  EXPECT_EQ(value_of("FASTRTPS_DEFAULT_PROFILES_FILE"), "/q.xml");
  EXPECT_EQ(value_of("OMP_NUM_THREADS"), "1");
  EXPECT_EQ(value_of("TWEEZERS_CAMERA_RATE_HZ"), "500");
  launch::set_camera_rate(spec, 0.0);                     // lockstep: no deadlines anywhere
  EXPECT_EQ(value_of("TWEEZERS_CAMERA_RATE_HZ"), "500");  // env was computed before
  const auto lockstep = launch::child_environment(spec, spec.processes[1]);
  bool found = false;
  for (const auto& [k, v] : lockstep) found = found || (k == "TWEEZERS_CAMERA_RATE_HZ" && v == "0");
  EXPECT_TRUE(found);
  EXPECT_THROW(launch::set_camera_rate(spec, -1.0), std::invalid_argument);
  // Without a rate in the file, the environment's is left alone.
  const auto plain = parse("processes:\n  - name: a\n    executable: x\n");
  for (const auto& [k, v] : launch::child_environment(plain, plain.processes[0])) {
    EXPECT_NE(k, "TWEEZERS_CAMERA_RATE_HZ");
  }
}

TEST(LaunchSpec, RestartDelayDoublesUpToTheCap) {
  launch::ProcessSpec p;
  p.restart_backoff_s = 0.5;
  EXPECT_DOUBLE_EQ(launch::restart_delay_s(p, 0, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(launch::restart_delay_s(p, 1, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(launch::restart_delay_s(p, 3, 10.0), 4.0);
  EXPECT_DOUBLE_EQ(launch::restart_delay_s(p, 5, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(launch::restart_delay_s(p, 1000, 10.0), 10.0);
}

TEST(LaunchSpec, ResolvesExecutablesInBinDirThenPath) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("launch_bin_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "bin");
  std::filesystem::create_directories(dir / "path");
  const auto make = [](const std::filesystem::path& p, bool executable) {
    std::ofstream(p) << "#!/bin/sh\n";
    chmod(p.c_str(), executable ? 0755 : 0644);
  };
  make(dir / "bin" / "tool", true);
  make(dir / "path" / "tool", true);
  make(dir / "path" / "other", true);
  make(dir / "path" / "plain", false);
  const std::string path = "/nonexistent:" + (dir / "path").string();
  EXPECT_EQ(launch::resolve_executable("tool", (dir / "bin").string(), path),
            (dir / "bin" / "tool").string());
  EXPECT_EQ(launch::resolve_executable("other", (dir / "bin").string(), path),
            (dir / "path" / "other").string());
  EXPECT_EQ(launch::resolve_executable("plain", (dir / "bin").string(), path), "");
  EXPECT_EQ(launch::resolve_executable("missing", (dir / "bin").string(), path), "");
  EXPECT_EQ(launch::resolve_executable("/bin/sh", "", ""), "/bin/sh");
  EXPECT_EQ(launch::resolve_executable("/no/such/file", "", ""), "");
  std::filesystem::remove_all(dir);
}

TEST(LineBuffer, SplitsChunksIntoWholeLines) {
  launch::LineBuffer buffer(16);
  std::vector<std::string> lines;
  const auto collect = [&](std::string_view l) { lines.emplace_back(l); };
  buffer.feed("one\ntw", collect);
  EXPECT_EQ(lines, (std::vector<std::string>{"one"}));
  EXPECT_EQ(buffer.pending(), 2u);
  buffer.feed("o\r\n\nthree", collect);
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "one",
                       "two",
                       "",
                   }));
  buffer.flush(collect);
  EXPECT_EQ(lines.back(), "three");
  EXPECT_EQ(buffer.pending(), 0u);
  buffer.flush(collect);  // nothing left: no empty line invented
  EXPECT_EQ(lines.size(), 4u);
  // A line without an end is cut at the limit instead of growing forever.
  lines.clear();
  buffer.feed(std::string(40, 'x'), collect);
  EXPECT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].size(), 16u);
  EXPECT_EQ(buffer.pending(), 8u);
}
