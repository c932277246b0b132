#include "services/launch/spawn.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

extern char** environ;

namespace tweezers::launch {

namespace {

// What a child writes to the launcher between fork and exec (the pipe closes at exec).
struct ChildReport {
  enum What : int { kExec, kScheduler, kAffinity };
  What what;
  int error;
};

std::string cpu_list(const std::vector<int>& cpus) {
  std::string out;
  for (const int c : cpus) {
    if (!out.empty()) out += ',';
    out += std::to_string(c);
  }
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

void report(int fd, ChildReport::What what) {
  const ChildReport r{what, errno};
  [[maybe_unused]] const ssize_t n = ::write(fd, &r, sizeof r);
}

// Child: only async-signal-safe calls from here to exec. It dies with the launcher
// (PDEATHSIG), leads its own process group (so a stop reaches its children too) and
// starts with default signal handling (blocked and ignored signals survive exec).
[[noreturn]] void exec_child(const SpawnRequest& r, pid_t parent, char* const* argv,
                             char* const* envp, const int out[2], const int err[2],
                             const int reports[2]) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  setpgid(0, 0);
  const int devnull = ::open("/dev/null", O_RDONLY);
  if (devnull >= 0) dup2(devnull, 0);
  dup2(out[1], 1);
  dup2(err[1], 2);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  signal(SIGPIPE, SIG_DFL);
  // Scheduling before exec, so every thread the process starts inherits it. Refused
  // (no CAP_SYS_NICE, RT throttled cgroup): the parent is told and warns; it still runs.
  if (!r.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (const int c : r.cpus) CPU_SET(c, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) report(reports[1], ChildReport::kAffinity);
  }
  if (r.rt_priority > 0) {
    sched_param param{};
    param.sched_priority = r.rt_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      report(reports[1], ChildReport::kScheduler);
    }
  }
  execve(argv[0], argv, envp);
  report(reports[1], ChildReport::kExec);
  _exit(127);
}

// Reports until exec closes the pipe (CLOEXEC): warnings, or the exec failure's errno.
int read_reports(int fd, const SpawnRequest& r, std::vector<std::string>& warnings) {
  int exec_errno = 0;
  for (;;) {
    ChildReport c{};
    ssize_t n = 0;
    do {
      n = ::read(fd, &c, sizeof c);
    } while (n < 0 && errno == EINTR);
    if (n != static_cast<ssize_t>(sizeof c)) return exec_errno;
    if (c.what == ChildReport::kExec) {
      exec_errno = c.error;
    } else if (c.what == ChildReport::kScheduler) {
      warnings.push_back("SCHED_FIFO priority " + std::to_string(r.rt_priority) + " refused (" +
                         std::strerror(c.error) + "); it runs with normal scheduling");
    } else {
      warnings.push_back("CPU affinity " + cpu_list(r.cpus) + " refused (" +
                         std::strerror(c.error) + "); it runs on any CPU");
    }
  }
}

}  // namespace

std::vector<std::string> make_environment(
    const std::vector<std::pair<std::string, std::string>>& additions) {
  std::map<std::string, std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string entry = *e;
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  for (const auto& [k, v] : additions) env[k] = v;
  std::vector<std::string> out;
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

SpawnResult spawn_child(const SpawnRequest& request) {
  SpawnResult result;
  auto argv_strings = request.argv;
  auto env_strings = request.env;
  auto argv = pointers(argv_strings);
  auto envp = pointers(env_strings);
  int out[2] = {-1, -1}, err[2] = {-1, -1}, reports[2] = {-1, -1};
  const auto close_all = [&] {
    for (int fd : {out[0], out[1], err[0], err[1], reports[0], reports[1]}) {
      if (fd >= 0) ::close(fd);
    }
  };
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0 || pipe2(reports, O_CLOEXEC) != 0) {
    result.error = "cannot create pipes";
    result.error_code = errno;
    close_all();
    return result;
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    result.error = "cannot fork";
    result.error_code = errno;
    close_all();
    return result;
  }
  if (pid == 0) exec_child(request, parent, argv.data(), envp.data(), out, err, reports);
  setpgid(pid, pid);  // also from here, so the group exists before we ever signal it
  for (int* fd : {&out[1], &err[1], &reports[1]}) {
    ::close(*fd);
    *fd = -1;
  }
  result.exec_errno = read_reports(reports[0], request, result.warnings);
  if (result.exec_errno != 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    close_all();
    return result;
  }
  ::close(reports[0]);
  for (int fd : {out[0], err[0]}) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  result.pid = pid;
  result.out_fd = out[0];
  result.err_fd = err[0];
  return result;
}

}  // namespace tweezers::launch
