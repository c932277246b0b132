// tweezers-launch with real processes (/bin/sh scripts): prefixed output with no line
// lost, stop on SIGTERM leaving no process behind, SIGKILL after the grace period,
// restarts per policy, failures to start, bad launch files, and children dying with a
// launcher that was killed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

// Alive and not a zombie (a reparented child may wait unreaped in a container).
bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

bool wait_until(const std::function<bool()>& cond, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!cond()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// The CPUs this test may run on (a container's cpuset need not hold CPU 0); none if
// the kernel will not say.
cpu_set_t allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) CPU_ZERO(&set);
  return set;
}

pid_t read_pid(const fs::path& p) {
  std::ifstream in(p);
  long pid = 0;
  in >> pid;
  return static_cast<pid_t>(pid);
}

class LaunchProcesses : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* bin = std::getenv("TWEEZERS_BIN_DIR");
    ASSERT_NE(bin, nullptr) << "TWEEZERS_BIN_DIR is not set (run through ctest)";
    launcher_ = (fs::path(bin) / "tweezers-launch").string();
    ASSERT_TRUE(fs::exists(launcher_)) << launcher_;
    dir_ = fs::temp_directory_path() /
           ("launch_it_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    fs::remove_all(dir_);
  }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  fs::path write_script(const std::string& name, const std::string& text) {
    const fs::path p = write(name, text);
    chmod(p.c_str(), 0755);
    return p;
  }

  // Starts the launcher with stdout/stderr into files.
  void start(const std::vector<std::string>& args) {
    std::vector<std::string> all{launcher_};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, (dir_ / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&fa, 2, (dir_ / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    ASSERT_EQ(posix_spawn(&pid_, launcher_.c_str(), &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
  }

  // Waits for the launcher to exit; returns its exit code (-1 on timeout, -2 killed).
  int finish(std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    int status = 0;
    const bool done = wait_until([&] { return waitpid(pid_, &status, WNOHANG) == pid_; }, timeout);
    if (!done) return -1;
    pid_ = -1;
    out_ = read_file(dir_ / "out");
    err_ = read_file(dir_ / "err");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
  }

  int run(const std::vector<std::string>& args) {
    start(args);
    return finish();
  }

  std::string launcher_;
  fs::path dir_;
  pid_t pid_ = -1;
  std::string out_, err_;
};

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

TEST_F(LaunchProcesses, ChildrenDieWithAKilledLauncher) {
  const auto file = write("l.yaml",
                          "processes:\n  - name: orphan\n    executable: /bin/sh\n"
                          "    dds: false\n    args: [\"-c\", \"echo $$ > " +
                              (dir_ / "o").string() + "; exec sleep 60\"]\n");
  start({file.string()});
  ASSERT_TRUE(wait_until([&] { return read_pid(dir_ / "o") > 0; }, std::chrono::seconds(10)));
  const pid_t child = read_pid(dir_ / "o");
  ASSERT_TRUE(alive(child));
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
  EXPECT_TRUE(wait_until([&] { return !alive(child); }, std::chrono::seconds(5)));
}

TEST_F(LaunchProcesses, ExitWithParentStopsEverythingWhenTheParentDies) {
  const auto file = write("l.yaml",
                          "processes:\n  - name: child\n    executable: /bin/sh\n"
                          "    dds: false\n    args: [\"-c\", \"echo $$ > " +
                              (dir_ / "c").string() + "; exec sleep 60\"]\n");
  // The launcher's parent is a shell that waits, standing in for a trial runner.
  const std::string script = "'" + launcher_ + "' '" + file.string() + "' --exit-with-parent 2> '" +
                             (dir_ / "launch.err").string() + "' & echo $! > '" +
                             (dir_ / "l").string() + "'; wait";
  std::vector<std::string> args{"/bin/sh", "-c", script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t parent = -1;
  ASSERT_EQ(posix_spawn(&parent, "/bin/sh", nullptr, nullptr, argv.data(), environ), 0);
  ASSERT_TRUE(wait_until([&] { return read_pid(dir_ / "c") > 0 && read_pid(dir_ / "l") > 0; },
                         std::chrono::seconds(10)));
  const pid_t child = read_pid(dir_ / "c"), launcher = read_pid(dir_ / "l");
  kill(parent, SIGKILL);
  waitpid(parent, nullptr, 0);
  EXPECT_TRUE(
      wait_until([&] { return !alive(launcher) && !alive(child); }, std::chrono::seconds(10)));
  EXPECT_NE(read_file(dir_ / "launch.err").find("stopping: received Terminated"), std::string::npos)
      << read_file(dir_ / "launch.err");
}

TEST_F(LaunchProcesses, CheckPrintsTheCommandLines) {
  const auto cfg = write("svc.yaml", "k: 1\n");
  const auto file = write("l.yaml",
                          "domain: 3\nprocesses:\n  - name: node\n    executable: /bin/true\n"
                          "    config: svc.yaml\n    args: [\"--x\"]\n");
  ASSERT_EQ(run({file.string(), "--check", "--domain", "9"}), 0) << err_;
  EXPECT_EQ(out_, "node: /bin/true --config " + cfg.string() + " --domain 9 --x\n");
}

// Whether this process may make a thread SCHED_FIFO (root, CAP_SYS_NICE, an RT budget):
// tried in a child, so the test itself keeps its scheduling.
bool fifo_permitted() {
  const pid_t pid = fork();
  if (pid == 0) {
    sched_param param{};
    param.sched_priority = 1;
    _exit(sched_setscheduler(0, SCHED_FIFO, &param) == 0 ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST_F(LaunchProcesses, RunsAProcessSchedFifoOnItsCpusOrWarnsWhereRefused) {
  // The child reports its own policy and priority (/proc/PID/stat fields 41 and 40) and
  // the CPUs it may run on, as the kernel sees them after exec.
  const auto script =
      write_script("report.sh",
                   "#!/bin/sh\n"
                   "awk '{print \"policy\", $41, \"priority\", $40}' /proc/$$/stat\n"
                   "grep Cpus_allowed_list /proc/$$/status\n");
  const cpu_set_t mine = allowed_cpus();
  int cpu = 0;
  while (cpu < CPU_SETSIZE && !CPU_ISSET(cpu, &mine)) ++cpu;
  ASSERT_LT(cpu, CPU_SETSIZE);
  const std::string cpu_text = std::to_string(cpu);
  const auto file =
      write("l.yaml", "processes:\n  - name: rt\n    executable: " + script.string() +
                          "\n    dds: false\n    rt_priority: 7\n    cpus: [" + cpu_text + "]\n");
  ASSERT_EQ(run({file.string()}), 0) << err_;
  if (fifo_permitted()) {
    EXPECT_NE(out_.find("rt | policy 1 priority 7"), std::string::npos) << out_;  // SCHED_FIFO
    EXPECT_NE(out_.find("Cpus_allowed_list:\t" + cpu_text + "\n"), std::string::npos) << out_;
    EXPECT_EQ(err_.find("refused"), std::string::npos) << err_;
  } else {
    EXPECT_NE(out_.find("rt | policy 0"), std::string::npos) << out_;
    EXPECT_NE(err_.find("rt: SCHED_FIFO priority 7 refused"), std::string::npos) << err_;
  }
}

TEST_F(LaunchProcesses, IdlePollRunsASchedIdleSpinnerPerCpuInTheLauncherOnly) {
  // The child counts its parent's (the launcher's) SCHED_IDLE threads (policy 5 in
  // /proc/PID/task/TID/stat field 41) and reports its own policy.
  const auto script =
      write_script("idle.sh",
                   "#!/bin/sh\n"
                   "sleep 0.5\n"
                   "n=0; for t in /proc/$PPID/task/*/stat; do\n"
                   "  p=$(awk '{print $41}' $t); [ \"$p\" = 5 ] && n=$((n+1)); done\n"
                   "echo idle-threads $n\n"
                   "awk '{print \"own-policy\", $41}' /proc/$$/stat\n");
  cpu_set_t mine = allowed_cpus();
  ASSERT_GT(CPU_COUNT(&mine), 0);
  const auto file =
      write("l.yaml", "processes:\n  - name: probe\n    executable: " + script.string() +
                          "\n    dds: false\n");
  ASSERT_EQ(run({file.string(), "--idle-poll"}), 0) << err_;
  EXPECT_NE(out_.find("probe | idle-threads " + std::to_string(CPU_COUNT(&mine)) + "\n"),
            std::string::npos)
      << out_;
  EXPECT_NE(out_.find("probe | own-policy 0\n"), std::string::npos) << out_;
  // Without the flag there is none.
  ASSERT_EQ(run({file.string()}), 0) << err_;
  EXPECT_NE(out_.find("probe | idle-threads 0\n"), std::string::npos) << out_;
}

}  // namespace

// The parent-death signal arrives once per thread of a dying parent: the thread that
// started the launcher ends (the first SIGTERM), and the parent's pid signals again
// within the grace period. Neither cuts the grace short: the child, which takes a
// second to stop on SIGTERM, ends by itself and is not SIGKILLed.
TEST_F(LaunchProcesses, ARepeatedParentDeathSignalIsNotASecondInterrupt) {
  const auto file =
      write("l.yaml",
            "grace_period_s: 5\nprocesses:\n"
            "  - name: slow\n    executable: /bin/sh\n    dds: false\n"
            "    args: [\"-c\", \"trap 'sleep 1; echo stopped; exit 0' TERM; echo $$ > " +
                (dir_ / "s").string() + "; while true; do sleep 0.05; done\"]\n");
  std::thread starter([&] {
    start({file.string(), "--exit-with-parent", "--log-level", "debug"});
    // The launcher must have asked for the signal before this thread ends.
    wait_until([&] { return read_pid(dir_ / "s") > 0; }, std::chrono::seconds(10));
  });
  starter.join();
  const pid_t s = read_pid(dir_ / "s");
  ASSERT_GT(s, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(pid_, SIGTERM);  // the parent's pid again, as from its next dying thread
  EXPECT_EQ(finish(), 0) << err_;
  EXPECT_NE(out_.find("slow | stopped"), std::string::npos) << out_ << err_;
  EXPECT_EQ(err_.find("second interrupt"), std::string::npos) << err_;
  EXPECT_EQ(err_.find("killing it"), std::string::npos) << err_;
  EXPECT_NE(err_.find("slow exited with status 0"), std::string::npos) << err_;
  // Both signals came: the thread's end, then the pid's.
  EXPECT_NE(err_.find("again from the parent"), std::string::npos) << err_;
  EXPECT_FALSE(alive(s));
}

// Any other sender's second signal still kills at once.
TEST_F(LaunchProcesses, ASecondInterruptFromElsewhereKillsAtOnce) {
  const auto file = write("l.yaml",
                          "grace_period_s: 5\nprocesses:\n"
                          "  - name: slow\n    executable: /bin/sh\n    dds: false\n"
                          "    args: [\"-c\", \"trap 'sleep 3; exit 0' TERM; echo $$ > " +
                              (dir_ / "s").string() + "; while true; do sleep 0.05; done\"]\n");
  start({file.string(), "--exit-with-parent"});
  ASSERT_TRUE(wait_until([&] { return read_pid(dir_ / "s") > 0; }, std::chrono::seconds(10)));
  kill(pid_, SIGTERM);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // From another process: a shell's kill.
  ASSERT_EQ(std::system(("kill -INT " + std::to_string(pid_)).c_str()), 0);
  EXPECT_EQ(finish(), 0) << err_;
  EXPECT_NE(err_.find("second interrupt"), std::string::npos) << err_;
}
