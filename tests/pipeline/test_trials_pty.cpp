// tweezers-trials as a user runs it from the README: in a terminal. The tests run through
// pipes, where the progress prints plain lines; here stderr and stdout are a pseudo-
// terminal, so the redrawn progress bar is what runs. --duration with a trial count
// smaller than the trials the duration holds is the case whose bar once went negative.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/test_env.hpp"

namespace {

struct PtyResult {
  int status = -1;
  std::string out;
};

// Runs argv on a new pseudo-terminal (its stdin, stdout and stderr) and reads all it writes.
PtyResult run_on_pty(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  winsize ws{};
  ws.ws_col = 100;
  ws.ws_row = 30;
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, &ws);
  if (pid < 0) return {};
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  PtyResult r;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) {
      r.out.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO: the child side closed
    }
  }
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.status = status;
  return r;
}

}  // namespace

TEST(TrialsOnATerminal, DurationRunOutlastingTheTrialCountExitsCleanlyWithAReport) {
  using tweezers::test::bin_path;
  using tweezers::test::source_path;
  const std::string out_dir = ::testing::TempDir() + "trials_pty";
  std::filesystem::remove_all(out_dir);
  const PtyResult r = run_on_pty(
      {bin_path("tweezers-trials"), "--scenario", "plane_slide", "--trials", "1", "--duration", "6",
       "--domain", std::to_string(tweezers::test::test_domain()), "--out", out_dir, "--launch",
       source_path("config/launch/sim.yaml"), "--qos", source_path("config/qos/tweezers.xml")});
  ASSERT_TRUE(WIFEXITED(r.status))
      << "killed by signal " << (WIFSIGNALED(r.status) ? WTERMSIG(r.status) : 0) << "\n"
      << r.out;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.out;
  // The terminal got the redrawn bar, and it ended on elapsed / duration.
  EXPECT_NE(r.out.find("\r["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/6s, "), std::string::npos) << r.out;

  std::ifstream f(out_dir + "/report.json");
  ASSERT_TRUE(f.good()) << "no report.json in " << out_dir << "\n" << r.out;
  const auto report = nlohmann::json::parse(f);
  ASSERT_EQ(report["scenarios"].size(), 1u);
  // More trials than --trials: the duration, not the count, bounded the run.
  EXPECT_GT(report["scenarios"][0]["trials"].get<int>(), 1) << report.dump();
  EXPECT_EQ(report["trials"].size(), report["scenarios"][0]["trials"].get<std::size_t>());
}
