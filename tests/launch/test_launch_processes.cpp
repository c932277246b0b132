// tweezers-launch with real processes (/bin/sh scripts): prefixed output with no line
// lost, stop on SIGTERM leaving no process behind, SIGKILL after the grace period,
// restarts per policy, failures to start, bad launch files and --check.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "tests/launch/launch_fixture.hpp"

namespace tweezers::launch_test {
namespace {

TEST_F(LaunchProcesses, PrefixesEveryLineOfEveryProcess) {
  const auto file = write("l.yaml", R"(startup_s: 0
processes:
  - name: counter
    executable: /bin/sh
    dds: false
    args: ["-c", "i=0; while [ $i -lt 3000 ]; do echo line$i; i=$((i+1)); done; echo to-stderr >&2; printf no-newline"]
  - name: env
    executable: /bin/sh
    dds: false
    required: true
    args: ["-c", "sleep 0.5; echo domain=$TWEEZERS_DOMAIN qos=$FASTRTPS_DEFAULT_PROFILES_FILE node=$TWEEZERS_NODE_NAME"]
)");
  const auto qos = write("q.xml", "<dds/>");
  ASSERT_EQ(run({file.string(), "--domain", "17", "--qos", qos.string()}), 0) << err_;
  for (int i : {0, 1, 1500, 2999}) {
    EXPECT_NE(out_.find("counter | line" + std::to_string(i) + "\n"), std::string::npos) << i;
  }
  EXPECT_EQ(count_of(out_, "counter | line"), 3000);
  EXPECT_NE(out_.find("counter | no-newline\n"), std::string::npos);
  EXPECT_NE(err_.find("counter | to-stderr\n"), std::string::npos);
  EXPECT_EQ(out_.find("to-stderr"), std::string::npos);
  EXPECT_NE(out_.find("env     | domain=17 qos=" + qos.string() + " node=env\n"), std::string::npos)
      << out_;
}

TEST_F(LaunchProcesses, SigtermStopsEveryProcessAndTheirChildren) {
  const auto file = write("l.yaml",
                          "grace_period_s: 5\nprocesses:\n"
                          "  - name: a\n    executable: /bin/sh\n    dds: false\n"
                          "    args: [\"-c\", \"sleep 60 & echo $! > " +
                              (dir_ / "a_child").string() + "; echo $$ > " + (dir_ / "a").string() +
                              "; wait\"]\n"
                              "  - name: b\n    executable: /bin/sh\n    dds: false\n"
                              "    args: [\"-c\", \"echo $$ > " +
                              (dir_ / "b").string() + "; exec sleep 60\"]\n");
  start({file.string()});
  ASSERT_TRUE(wait_until([&] { return read_pid(dir_ / "a_child") > 0 && read_pid(dir_ / "b") > 0; },
                         std::chrono::seconds(10)));
  const pid_t a = read_pid(dir_ / "a"), a_child = read_pid(dir_ / "a_child"),
              b = read_pid(dir_ / "b");
  EXPECT_TRUE(alive(a) && alive(a_child) && alive(b));
  kill(pid_, SIGTERM);
  EXPECT_EQ(finish(), 0) << err_;
  EXPECT_NE(err_.find("stopping: received"), std::string::npos) << err_;
  EXPECT_FALSE(alive(a));
  EXPECT_FALSE(alive(a_child));  // the grandchild was in a's process group
  EXPECT_FALSE(alive(b));
}

TEST_F(LaunchProcesses, KillsAProcessThatIgnoresSigtermAfterTheGracePeriod) {
  const auto file = write("l.yaml",
                          "grace_period_s: 0.3\nprocesses:\n"
                          "  - name: stubborn\n    executable: /bin/sh\n    dds: false\n"
                          "    args: [\"-c\", \"trap '' TERM; echo $$ > " +
                              (dir_ / "s").string() + "; while true; do sleep 0.05; done\"]\n");
  start({file.string()});
  ASSERT_TRUE(wait_until([&] { return read_pid(dir_ / "s") > 0; }, std::chrono::seconds(10)));
  const pid_t s = read_pid(dir_ / "s");
  kill(pid_, SIGINT);
  EXPECT_EQ(finish(), 0) << err_;
  EXPECT_NE(err_.find("did not stop within 0.3 s"), std::string::npos) << err_;
  EXPECT_FALSE(alive(s));
}

TEST_F(LaunchProcesses, RestartsACrashedProcessPerItsPolicy) {
  const auto file = write("l.yaml", R"(startup_s: 0.1
processes:
  - name: crasher
    executable: /bin/sh
    dds: false
    restart: on-failure
    max_restarts: 2
    restart_backoff_s: 0.05
    args: ["-c", "echo run; sleep 0.2; kill -SEGV $$"]
  - name: once
    executable: /bin/sh
    dds: false
    restart: never
    args: ["-c", "echo run; sleep 0.2; exit 4"]
  - name: clean
    executable: /bin/sh
    dds: false
    restart: on-failure
    args: ["-c", "echo run; sleep 0.2; exit 0"]
)");
  EXPECT_EQ(run({file.string(), "--json"}), 1) << err_;
  EXPECT_EQ(count_of(out_, "crasher | run"), 3);  // 1 start + 2 restarts
  EXPECT_EQ(count_of(out_, "once    | run"), 1);
  EXPECT_EQ(count_of(out_, "clean   | run"), 1);  // a clean exit is not a failure
  EXPECT_NE(err_.find("restart 2 of 2"), std::string::npos) << err_;
  EXPECT_NE(err_.find("crasher killed by signal 11"), std::string::npos) << err_;
  EXPECT_NE(out_.find(R"({"name":"crasher","starts":3,"restarts":2,"failed":true)"),
            std::string::npos)
      << out_;
  EXPECT_NE(out_.find(R"({"name":"clean","starts":1,"restarts":0,"failed":false)"),
            std::string::npos)
      << out_;
}

TEST_F(LaunchProcesses, RequiredProcessEndingStopsTheOthers) {
  const auto file = write("l.yaml",
                          "processes:\n"
                          "  - name: long\n    executable: /bin/sh\n    dds: false\n"
                          "    args: [\"-c\", \"echo $$ > " +
                              (dir_ / "long").string() +
                              "; exec sleep 60\"]\n"
                              "  - name: runner\n    executable: /bin/sh\n    dds: false\n"
                              "    required: true\n    args: [\"-c\", \"sleep 1.2\"]\n");
  EXPECT_EQ(run({file.string()}), 0) << err_;
  EXPECT_NE(err_.find("required process 'runner' exited with status 0"), std::string::npos) << err_;
  EXPECT_FALSE(alive(read_pid(dir_ / "long")));
}

TEST_F(LaunchProcesses, MissingExecutableIsRefusedBeforeAnythingStarts) {
  const auto file = write("l.yaml",
                          "processes:\n"
                          "  - name: first\n    executable: /bin/sh\n    dds: false\n"
                          "    args: [\"-c\", \"touch " +
                              (dir_ / "started").string() +
                              "\"]\n"
                              "  - name: ghost\n    executable: tweezers-no-such-tool\n");
  EXPECT_EQ(run({file.string()}), 1);
  EXPECT_NE(err_.find("process 'ghost'"), std::string::npos) << err_;
  EXPECT_NE(err_.find("l.yaml:6"), std::string::npos) << err_;
  EXPECT_NE(err_.find("'tweezers-no-such-tool' not found"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "started"));
}

TEST_F(LaunchProcesses, ExecFailureIsReported) {
  const auto script = write_script("bad-interpreter", "#!/no/such/interpreter\n");
  const auto file =
      write("l.yaml",
            "processes:\n  - name: bad\n    executable: " + script.string() + "\n    dds: false\n");
  EXPECT_EQ(run({file.string()}), 1);
  EXPECT_NE(err_.find("process 'bad' failed to start: cannot execute"), std::string::npos) << err_;
}

TEST_F(LaunchProcesses, AProcessFailingWithinStartupStopsEverything) {
  const auto file = write("l.yaml",
                          "processes:\n"
                          "  - name: long\n    executable: /bin/sh\n    dds: false\n"
                          "    args: [\"-c\", \"echo $$ > " +
                              (dir_ / "long").string() +
                              "; exec sleep 60\"]\n"
                              "  - name: broken\n    executable: /bin/sh\n    dds: false\n"
                              "    restart: on-failure\n"
                              "    args: [\"-c\", \"echo bad config >&2; exit 2\"]\n");
  EXPECT_EQ(run({file.string()}), 1);
  EXPECT_NE(err_.find("broken | bad config"), std::string::npos) << err_;
  EXPECT_NE(err_.find("process 'broken' failed to start: exited with status 2"), std::string::npos)
      << err_;
  EXPECT_FALSE(alive(read_pid(dir_ / "long")));
}

TEST_F(LaunchProcesses, ReadinessTimeoutIsAFailureToStart) {
  const auto file = write("l.yaml", R"(processes:
  - name: slow
    executable: /bin/sh
    dds: false
    ready_pattern: "ready"
    ready_timeout_s: 0.3
    args: ["-c", "echo warming up; exec sleep 60"]
  - name: next
    executable: /bin/sh
    dds: false
    args: ["-c", "echo should not start"]
)");
  EXPECT_EQ(run({file.string()}), 1);
  EXPECT_NE(err_.find("process 'slow' failed to start: it did not print 'ready' within 0.3 s"),
            std::string::npos)
      << err_;
  EXPECT_EQ(out_.find("should not start"), std::string::npos);
}

TEST_F(LaunchProcesses, BadLaunchFilesAreRefusedWithFileLineAndKey) {
  const auto file = write("bad.yaml",
                          "domain: 1\nprocesses:\n  - name: a\n    executable: x\n"
                          "    restart: sometimes\n");
  EXPECT_EQ(run({file.string()}), 2);
  EXPECT_NE(err_.find("bad.yaml:5: key 'processes[0].restart'"), std::string::npos) << err_;
  const auto typo =
      write("typo.yaml", "processes:\n  - name: a\n    executable: x\n    argz: []\n");
  EXPECT_EQ(run({typo.string()}), 2);
  EXPECT_NE(err_.find("typo.yaml:4: key 'processes[0].argz': unknown key"), std::string::npos)
      << err_;
  EXPECT_EQ(run({(dir_ / "absent.yaml").string()}), 2);
  EXPECT_NE(err_.find("absent.yaml"), std::string::npos) << err_;
  const auto good = write("good.yaml", "processes:\n  - name: a\n    executable: /bin/true\n");
  EXPECT_EQ(run({good.string(), "--set", "a.wat=1"}), 2);
  EXPECT_NE(err_.find("unknown key 'wat'"), std::string::npos) << err_;
  EXPECT_EQ(run({good.string(), "--domain", "999"}), 2);
  EXPECT_NE(err_.find("out of range"), std::string::npos) << err_;
}

TEST_F(LaunchProcesses, CheckPrintsTheCommandLines) {
  const auto cfg = write("svc.yaml", "k: 1\n");
  const auto file = write("l.yaml",
                          "domain: 3\nprocesses:\n  - name: node\n    executable: /bin/true\n"
                          "    config: svc.yaml\n    args: [\"--x\"]\n");
  ASSERT_EQ(run({file.string(), "--check", "--domain", "9"}), 0) << err_;
  EXPECT_EQ(out_, "node: /bin/true --config " + cfg.string() + " --domain 9 --x\n");
}

}  // namespace
}  // namespace tweezers::launch_test
