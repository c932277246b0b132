#pragma once
// The fixture of the tests that run the real tweezers-launch on /bin/sh scripts: a
// scratch directory per test, the launcher started with its stdout and stderr in files,
// and waits with a timeout.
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
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace tweezers::launch_test {

namespace fs = std::filesystem;

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

// Alive and not a zombie (a reparented child may wait unreaped in a container).
inline bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

inline bool wait_until(const std::function<bool()>& cond, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!cond()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// The CPUs this test may run on (a container's cpuset need not hold CPU 0); none if
// the kernel will not say.
inline cpu_set_t allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) CPU_ZERO(&set);
  return set;
}

inline pid_t read_pid(const fs::path& p) {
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

}  // namespace tweezers::launch_test
