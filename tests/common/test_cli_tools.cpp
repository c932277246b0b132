// Every executable as a user meets it: a stray argument is refused with exit 2 (none is
// silently ignored), --version names the version, the commit and Fast DDS, -h works, and
// a subcommand refuses another command's options.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "tests/support/test_env.hpp"

namespace {

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr
};

Result run(const std::string& tool, const std::string& args) {
  const std::string cmd = "cd '" + tweezers::test::source_dir() + "' && '" +
                          tweezers::test::bin_path(tool) + "' " + args + " 2>&1 </dev/null";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

const char* const kTools[] = {
    "tweezers-trials",      "tweezers-servo",         "tweezers-monitor", "tweezers-hw-bridge",
    "tweezers-hw-emulator", "tweezers-roundtrip",     "tweezers-sim",     "tweezers-tracker",
    "tweezers-finger",      "tweezers-frame-grabber", "tweezers-launch",  "tweezers-model"};

TEST(CliTools, EveryToolRefusesAStrayArgument) {
  for (const char* tool : kTools) {
    // The launcher and the model take one positional, a file or a command: give two.
    const std::string args = std::string(tool) == "tweezers-launch"
                                 ? "config/launch/sim.yaml upward"
                             : std::string(tool) == "tweezers-model" ? "joints upward"
                                                                     : "upward";
    const Result r = run(tool, args);
    EXPECT_EQ(r.status, 2) << tool << " " << args << ":\n" << r.out;
    EXPECT_NE(r.out.find("upward"), std::string::npos) << tool << ":\n" << r.out;
  }
}

TEST(CliTools, EveryToolPrintsItsVersionAndShortHelp) {
  for (const char* tool : kTools) {
    const Result v = run(tool, "--version");
    EXPECT_EQ(v.status, 0) << tool << ":\n" << v.out;
    EXPECT_EQ(v.out.rfind(std::string(tool) + " ", 0), 0u) << v.out;
    EXPECT_NE(v.out.find("(commit "), std::string::npos) << v.out;
    EXPECT_NE(v.out.find("Fast DDS 2."), std::string::npos) << v.out;
    const Result h = run(tool, "-h");
    EXPECT_EQ(h.status, 0) << tool << ":\n" << h.out;
    EXPECT_NE(h.out.find("--version"), std::string::npos) << tool << ":\n" << h.out;
  }
}

TEST(CliTools, SubcommandsRefuseOtherCommandsOptions) {
  EXPECT_EQ(run("tweezers-sim", "render --realtime").status, 2);
  EXPECT_EQ(run("tweezers-model", "joints --link tweezers_tip").status, 2);
  const Result fk = run("tweezers-model", "fk --link tweezers_tip --json");
  EXPECT_EQ(fk.status, 0) << fk.out;
  const Result help = run("tweezers-sim", "render --help");
  EXPECT_EQ(help.status, 0) << help.out;
  EXPECT_NE(help.out.find("--scenario"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("--realtime"), std::string::npos) << help.out;
}

TEST(CliTools, HelpShowsTheEnvironmentFallbacks) {
  const Result r = run("tweezers-servo", "--help");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* var : {"TWEEZERS_DOMAIN", "FASTRTPS_DEFAULT_PROFILES_FILE", "TWEEZERS_CLOCK"}) {
    EXPECT_NE(r.out.find(var), std::string::npos) << var << "\n" << r.out;
  }
}

}  // namespace
