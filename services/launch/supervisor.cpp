#include "services/launch/supervisor.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/clock.hpp"
#include "services/launch/spawn.hpp"

namespace tweezers::launch {

namespace {

using common::monotonic_ns;

std::uint64_t seconds_ns(double s) {
  return static_cast<std::uint64_t>(s * 1e9);
}

void write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;  // the reader went away (EPIPE): nothing useful left to do with the line
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string describe_status(int wait_status) {
  if (WIFEXITED(wait_status))
    return "exited with status " + std::to_string(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    const char* name = strsignal(sig);
    return "killed by signal " + std::to_string(sig) + " (" + (name ? name : "?") + ")";
  }
  return "ended with wait status " + std::to_string(wait_status);
}

Supervisor::Supervisor(LaunchSpec spec, std::vector<std::string> executables, int signal_fd,
                       common::Logger& log)
    : spec_(std::move(spec)), signal_fd_(signal_fd), log_(log) {
  instances_.resize(spec_.processes.size());
  for (std::size_t i = 0; i < spec_.processes.size(); ++i) {
    instances_[i].spec = &spec_.processes[i];
    instances_[i].executable = i < executables.size() ? executables[i] : "";
    if (!spec_.processes[i].enabled) {
      instances_[i].state = State::kDone;
      instances_[i].last_status = "disabled";
    }
    name_width_ = std::max(name_width_, spec_.processes[i].name.size());
  }
}

Supervisor::~Supervisor() {
  for (auto& s : streams_) {
    if (s.fd >= 0) ::close(s.fd);
  }
}

bool Supervisor::spawn(Instance& inst) {
  const ProcessSpec& p = *inst.spec;
  SpawnRequest request{command_line(spec_, p, inst.executable),
                       make_environment(child_environment(spec_, p)), p.rt_priority, p.cpus};
  const SpawnResult r = spawn_child(request);
  for (const auto& w : r.warnings) log_.warn("%s: %s", p.name.c_str(), w.c_str());
  if (!r.error.empty()) {
    request_stop(r.error + " for '" + p.name + "': " + std::strerror(r.error_code), 1);
    return false;
  }
  if (r.exec_errno != 0) {
    inst.state = State::kDone;
    inst.failed = true;
    inst.last_status = std::string("cannot execute: ") + std::strerror(r.exec_errno);
    request_stop("process '" + p.name + "' failed to start: cannot execute '" + inst.executable +
                     "': " + std::strerror(r.exec_errno),
                 1);
    return false;
  }
  const std::size_t index = static_cast<std::size_t>(&inst - instances_.data());
  streams_.push_back(Stream{r.out_fd, index, false, LineBuffer()});
  streams_.push_back(Stream{r.err_fd, index, true, LineBuffer()});
  inst.pid = r.pid;
  inst.started_ns = monotonic_ns();
  inst.state = State::kRunning;
  inst.ready = p.ready_pattern.empty();
  inst.last_status = "running";
  ++inst.starts;
  std::string cmd;
  for (const auto& a : request.argv) cmd += (cmd.empty() ? "" : " ") + a;
  // t= is CLOCK_MONOTONIC, which a trial runner on this host compares with its own.
  log_.info("started %s (pid %d) at t=%.6f s: %s", p.name.c_str(), static_cast<int>(r.pid),
            static_cast<double>(inst.started_ns) / 1e9, cmd.c_str());
  return true;
}

void Supervisor::write_line(const Stream& s, std::string_view line) {
  const std::string& name = instances_[s.process].spec->name;
  // Every line of the combined log starts with its wall-clock time: a child's Logger line
  // brings its own (ISO 8601, moved to the front), any other line (Fast DDS's, a tool's
  // table) gets the time it reached the launcher.
  std::string_view rest = line;
  std::string text;
  if (line.size() > 28 && line[4] == '-' && line[10] == 'T' && line[26] == 'Z' && line[27] == ' ') {
    text.assign(line.substr(0, 27));
    rest = line.substr(28);
  } else {
    char now[64];
    const int n = common::format_log_time(now, sizeof now);
    if (n > 0) text.assign(now, static_cast<std::size_t>(n));
  }
  text += ' ';
  text += name;
  text.append(name_width_ - name.size(), ' ');
  text += " | ";
  text += rest;
  text += '\n';
  write_all(s.is_stderr ? 2 : 1, text);
  Instance& inst = instances_[s.process];
  if (!inst.ready && line.find(inst.spec->ready_pattern) != std::string_view::npos) {
    inst.ready = true;
  }
}

void Supervisor::read_stream(Stream& s) {
  char buf[65536];
  for (int i = 0; i < 16; ++i) {  // bounded: one chatty child must not starve the others
    const ssize_t n = ::read(s.fd, buf, sizeof buf);
    if (n > 0) {
      s.lines.feed(std::string_view(buf, static_cast<std::size_t>(n)),
                   [&](std::string_view line) { write_line(s, line); });
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n < 0 && errno == EINTR) continue;
    close_stream(s);  // end of stream (every writer closed it) or a read error
    return;
  }
}

void Supervisor::close_stream(Stream& s) {
  s.lines.flush([&](std::string_view line) { write_line(s, line); });
  ::close(s.fd);
  s.fd = -1;
}

void Supervisor::pump(std::uint64_t until_ns) {
  const std::uint64_t now = monotonic_ns();
  std::uint64_t wake = until_ns;
  if (const std::uint64_t r = next_restart_ns(); r != 0) wake = std::min(wake, r);
  const int timeout_ms =
      wake <= now ? 0
                  : static_cast<int>(std::min<std::uint64_t>((wake - now) / 1'000'000 + 1, 1000));
  std::vector<pollfd> fds;
  fds.push_back({signal_fd_, POLLIN, 0});
  for (const auto& s : streams_) fds.push_back({s.fd, POLLIN, 0});
  const int rc = ::poll(fds.data(), fds.size(), timeout_ms);
  if (rc > 0) {
    // Output first, so the lines a process printed before exiting come before its exit.
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (fds[i].revents != 0) read_stream(streams_[i - 1]);
    }
    if (fds[0].revents & POLLIN) handle_signals();
  }
  streams_.erase(
      std::remove_if(streams_.begin(), streams_.end(), [](const Stream& s) { return s.fd < 0; }),
      streams_.end());
  if (!stopping_) start_due_restarts();
}

void Supervisor::handle_signals() {
  signalfd_siginfo info{};
  while (::read(signal_fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
    const int sig = static_cast<int>(info.ssi_signo);
    if (sig == SIGCHLD) {
      reap();
    } else if (!stopping_) {
      request_stop(std::string("received ") + strsignal(sig), 0);
    } else if (parent_ > 0 && static_cast<pid_t>(info.ssi_pid) == parent_) {
      log_.debug("%s again from the parent (pid %d): still stopping within the grace period",
                 strsignal(sig), static_cast<int>(parent_));
    } else {
      kill_now_ = true;  // a second interrupt: do not wait out the grace period
    }
  }
  reap();  // SIGCHLD coalesces; a reap after every wake-up costs one waitpid
}

void Supervisor::reap() {
  while (true) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) return;
    for (auto& inst : instances_) {
      if (inst.pid == pid) on_exit(inst, status);
    }
  }
}

void Supervisor::on_exit(Instance& inst, int status) {
  const ProcessSpec& p = *inst.spec;
  const std::uint64_t now_ns = monotonic_ns();
  const double uptime = static_cast<double>(now_ns - inst.started_ns) / 1e9;
  const double t = static_cast<double>(now_ns) / 1e9;
  // Whatever it left behind in its group goes with it.
  kill(-inst.pid, SIGTERM);
  inst.pid = -1;
  inst.last_status = describe_status(status);
  const bool failed = !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  if (stopping_) {
    inst.state = State::kDone;
    log_.info("%s %s", p.name.c_str(), inst.last_status.c_str());
    return;
  }
  if (failed && uptime < spec_.startup_s) {
    inst.state = State::kDone;
    inst.failed = true;
    char when[32];
    std::snprintf(when, sizeof when, "%.2f", uptime);
    request_stop(
        "process '" + p.name + "' failed to start: " + inst.last_status + " after " + when + " s",
        1);
    return;
  }
  if (failed && p.restart == RestartPolicy::kOnFailure && inst.restarts < p.max_restarts) {
    const double delay = restart_delay_s(p, inst.restarts, spec_.max_backoff_s);
    inst.state = State::kWaitRestart;
    inst.restart_at_ns = monotonic_ns() + seconds_ns(delay);
    log_.warn("%s %s after %.2f s at t=%.6f s; restart %d of %d in %.2f s", p.name.c_str(),
              inst.last_status.c_str(), uptime, t, inst.restarts + 1, p.max_restarts, delay);
    return;
  }
  inst.state = State::kDone;
  inst.failed = failed;
  if (failed) {
    exit_code_ = 1;
    log_.error("%s %s after %.2f s at t=%.6f s%s", p.name.c_str(), inst.last_status.c_str(), uptime,
               t, p.restart == RestartPolicy::kOnFailure ? " (no restarts left)" : "");
  } else {
    log_.info("%s %s after %.2f s", p.name.c_str(), inst.last_status.c_str(), uptime);
  }
  if (p.required) {
    request_stop("required process '" + p.name + "' " + inst.last_status, failed ? 1 : 0);
  } else if (all_done()) {
    request_stop("every process has ended", exit_code_);
  }
}

void Supervisor::start_due_restarts() {
  const std::uint64_t now = monotonic_ns();
  for (auto& inst : instances_) {
    if (inst.state == State::kWaitRestart && inst.restart_at_ns <= now) {
      ++inst.restarts;
      if (!spawn(inst)) return;
    }
  }
}

std::uint64_t Supervisor::next_restart_ns() const {
  std::uint64_t next = 0;
  for (const auto& inst : instances_) {
    if (inst.state == State::kWaitRestart && (next == 0 || inst.restart_at_ns < next)) {
      next = inst.restart_at_ns;
    }
  }
  return next;
}

void Supervisor::request_stop(const std::string& reason, int exit_code) {
  if (stopping_) return;
  stopping_ = true;
  reason_ = reason;
  exit_code_ = std::max(exit_code_, exit_code);
  if (exit_code != 0) {
    log_.error("stopping: %s", reason.c_str());
  } else {
    log_.info("stopping: %s", reason.c_str());
  }
}

bool Supervisor::any_running() const {
  return std::any_of(instances_.begin(), instances_.end(),
                     [](const Instance& i) { return i.pid > 0; });
}

bool Supervisor::all_done() const {
  return std::all_of(instances_.begin(), instances_.end(),
                     [](const Instance& i) { return i.state == State::kDone; });
}

void Supervisor::stop_all() {
  for (auto& inst : instances_) {
    if (inst.state == State::kWaitRestart) inst.state = State::kDone;
    if (inst.pid > 0) kill(-inst.pid, SIGTERM);
  }
  const std::uint64_t deadline = monotonic_ns() + seconds_ns(spec_.grace_period_s);
  while (any_running() && !kill_now_ && monotonic_ns() < deadline) pump(deadline);
  for (auto& inst : instances_) {
    if (inst.pid <= 0) continue;
    if (kill_now_) {
      log_.warn("%s: killing it at once (a second interrupt)", inst.spec->name.c_str());
    } else {
      log_.warn("%s did not stop within %.1f s of SIGTERM: killing it", inst.spec->name.c_str(),
                spec_.grace_period_s);
    }
    kill(-inst.pid, SIGKILL);
  }
  const std::uint64_t reap_deadline = monotonic_ns() + 5'000'000'000ULL;
  while (any_running() && monotonic_ns() < reap_deadline) pump(reap_deadline);
  // Lines still in the pipes; a grandchild holding a pipe open must not keep us here.
  const std::uint64_t drain_deadline = monotonic_ns() + 500'000'000ULL;
  while (!streams_.empty() && monotonic_ns() < drain_deadline) pump(drain_deadline);
  for (auto& s : streams_) close_stream(s);
  streams_.clear();
}

LaunchResult Supervisor::run() {
  for (auto& inst : instances_) {
    if (stopping_) break;
    if (!inst.spec->enabled || inst.state == State::kDone) continue;
    const std::uint64_t start_at = monotonic_ns() + seconds_ns(inst.spec->start_delay_s);
    while (!stopping_ && monotonic_ns() < start_at) pump(start_at);
    if (stopping_ || !spawn(inst)) break;
    if (!inst.spec->ready_pattern.empty()) {
      const std::uint64_t ready_by = monotonic_ns() + seconds_ns(inst.spec->ready_timeout_s);
      while (!stopping_ && !inst.ready && inst.state == State::kRunning &&
             monotonic_ns() < ready_by) {
        pump(ready_by);
      }
      if (!stopping_ && !inst.ready && inst.state == State::kRunning) {
        char t[32];
        std::snprintf(t, sizeof t, "%.1f", inst.spec->ready_timeout_s);
        request_stop("process '" + inst.spec->name + "' failed to start: it did not print '" +
                         inst.spec->ready_pattern + "' within " + t + " s",
                     1);
      }
    }
  }
  if (!stopping_ && all_done()) request_stop("every process has ended", exit_code_);
  while (!stopping_) pump(monotonic_ns() + 1'000'000'000ULL);
  stop_all();

  LaunchResult result;
  result.exit_code = exit_code_;
  result.reason = reason_;
  for (const auto& inst : instances_) {
    result.processes.push_back(
        {inst.spec->name, inst.starts, inst.restarts, inst.failed, inst.last_status});
  }
  return result;
}

}  // namespace tweezers::launch
