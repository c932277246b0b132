// tweezers-launch with real processes (/bin/sh scripts) and what lies around them: the
// children dying with a killed launcher or a dead parent, the parent-death signal that
// comes once per dying thread, a second interrupt, and the scheduling the launcher gives
// (SCHED_FIFO on pinned CPUs, the idle-poll spinners).
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "tests/launch/launch_fixture.hpp"

namespace tweezers::launch_test {
namespace {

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

}  // namespace
}  // namespace tweezers::launch_test
