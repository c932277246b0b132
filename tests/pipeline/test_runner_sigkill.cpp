// tweezers-trials SIGKILLed mid-run: its launcher (--exit-with-parent) gets one
// parent-death signal per thread of the dying runner, which must not count as a second
// interrupt. Every node is stopped by SIGTERM within the grace period (none is SIGKILLed),
// and every Fast DDS file the nodes had open in /dev/shm is gone afterwards.
//
// Which files are the nodes' is read from /proc/PID/maps and /proc/PID/fd of the node
// processes while they run (segments, data-sharing pools, port and lock files), so files
// of other users of /dev/shm, whatever their names, are never looked at.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <thread>

#include "common/child_process.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const std::vector<std::string> kNodes = {"sim", "tracker", "servo", "monitor"};

// The first PID the launcher logged for each process.
std::map<std::string, pid_t> pids_in(const std::string& log) {
  std::map<std::string, pid_t> out;
  const std::regex re(R"(launch: started (\S+) \(pid ([0-9]+)\))");
  std::ifstream in(log);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, re) && !out.count(m[1])) {
      out[m[1]] = static_cast<pid_t>(std::stol(m[2]));
    }
  }
  return out;
}

// /dev/shm files a process has mapped or open now.
std::set<std::string> shm_files_of(pid_t pid) {
  std::set<std::string> out;
  const std::string proc = "/proc/" + std::to_string(pid);
  std::ifstream maps(proc + "/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto at = line.find("/dev/shm/");
    if (at == std::string::npos) continue;
    std::string path = line.substr(at);
    if (const auto del = path.find(" (deleted)"); del != std::string::npos) continue;
    out.insert(path);
  }
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator(proc + "/fd", ec)) {
    std::error_code lec;
    const std::string target = fs::read_symlink(fd.path(), lec).string();
    if (!lec && target.rfind("/dev/shm/", 0) == 0 && target.find(" (deleted)") == std::string::npos)
      out.insert(target);
  }
  return out;
}

pid_t parent_of(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("PPid:", 0) == 0) return static_cast<pid_t>(std::stol(line.substr(5)));
  }
  return -1;
}

int count_lines(const std::string& log, const std::string& text) {
  std::ifstream in(log);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.find(text) != std::string::npos;
  return n;
}

bool alive(pid_t pid) {
  return kill(pid, 0) == 0;
}

}  // namespace

TEST(Pipeline, SigkilledRunnerStopsEveryNodeBySigtermAndLeavesNoShmFile) {
  // The launcher is re-parented to this test when the runner dies, so it can be waited for.
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const std::string out = ::testing::TempDir() + "runner_sigkill_" + std::to_string(getpid());
  fs::create_directories(out);
  const std::string log = out + "/pipeline.log";
  const int runner_out = ::open((out + "/runner.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t runner = tweezers::common::spawn_process(
      {bin_path("tweezers-trials"), "--scenario", "plane_slide", "--trials", "100000", "--domain",
       std::to_string(test_domain()), "--qos", source_path("config/qos/tweezers.xml"), "--launch",
       source_path("config/launch/sim.yaml"), "--out", out, "--json"},
      {.stdout_fd = runner_out, .stderr_fd = runner_out, .stdin_null = true});
  ::close(runner_out);
  ASSERT_GT(runner, 0);

  std::map<std::string, pid_t> pids;
  for (int i = 0; i < 600 && pids.size() < kNodes.size(); ++i) {
    std::this_thread::sleep_for(100ms);
    pids = pids_in(log);
  }
  ASSERT_EQ(pids.size(), kNodes.size()) << "the pipeline did not start; see " << log;
  const pid_t launcher = parent_of(pids["sim"]);
  ASSERT_GT(launcher, 1);

  // The nodes' files, gathered while trials run (each node makes its writers' pools at
  // start, the transports' segments and ports on first use).
  // The runner's own too: the launcher removes them once its parent is dead.
  std::map<std::string, std::set<std::string>> files;
  const auto end = std::chrono::steady_clock::now() + 4s;
  while (std::chrono::steady_clock::now() < end) {
    for (const auto& [name, pid] : pids) {
      const auto f = shm_files_of(pid);
      files[name].insert(f.begin(), f.end());
    }
    const auto r = shm_files_of(runner);
    files["runner"].insert(r.begin(), r.end());
    std::this_thread::sleep_for(200ms);
  }
  for (const auto& name : kNodes) {
    ASSERT_TRUE(alive(pids[name])) << name << " died before the runner was killed; see " << log;
  }
  std::size_t total = 0;
  for (const auto& [name, f] : files) total += name == "runner" ? 0 : f.size();
  ASSERT_GT(total, 0U) << "no node had a file in /dev/shm: nothing to check";

  ASSERT_EQ(kill(runner, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(runner, &status, 0), runner);
  // Grace period 3 s (sim.yaml), then the drain.
  int launcher_status = 0;
  pid_t reaped = 0;
  for (int i = 0; i < 200 && reaped == 0; ++i) {
    reaped = waitpid(launcher, &launcher_status, WNOHANG);
    if (reaped == 0) std::this_thread::sleep_for(100ms);
  }
  ASSERT_EQ(reaped, launcher) << "the launcher did not stop after its parent died";
  for (const auto& [name, pid] : pids) EXPECT_FALSE(alive(pid)) << name << " still runs";

  EXPECT_EQ(count_lines(log, "second interrupt"), 0) << log;
  EXPECT_EQ(count_lines(log, "killing it"), 0) << log;
  EXPECT_EQ(count_lines(log, "killed by signal 9"), 0) << log;
  for (const auto& name : kNodes) {
    EXPECT_EQ(count_lines(log, "launch: " + name + " exited with status 0"), 1)
        << name << " did not stop cleanly on SIGTERM; see " << log;
  }
  for (const auto& [name, f] : files) {
    for (const auto& path : f) {
      std::error_code ec;
      EXPECT_FALSE(fs::exists(path, ec)) << name << " left " << path;
    }
  }
  std::system("fastdds shm clean >/dev/null 2>&1");
}
