#include "services/trials/pipeline_process.hpp"

#include "common/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace tweezers::trials {

PipelineProcess::PipelineProcess(const std::vector<std::string>& argv, const std::string& log_path)
    : log_path_(log_path) {
  const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write the pipeline log '" + log_path + "'");
  try {
    // Its own process group, so stopping it reaches every process it started.
    pid_ = common::spawn_process(
        argv, {.stdout_fd = fd, .stderr_fd = fd, .stdin_null = true, .own_process_group = true});
  } catch (...) {
    ::close(fd);
    pid_ = -1;
    throw;
  }
  ::close(fd);
}

PipelineProcess::~PipelineProcess() {
  stop();
}

bool PipelineProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    status_ = status;
    pid_ = -1;
    return false;
  }
  return true;
}

void PipelineProcess::stop() {
  if (pid_ <= 0) return;
  // Once, to the launcher's group (it leads it; the nodes have groups of their own): a
  // second SIGTERM is the launcher's "kill at once", which SIGKILLed every node and
  // left their shared-memory segments behind whenever the two did not coalesce.
  kill(-pid_, SIGTERM);
  for (int i = 0; i < 100; ++i) {  // the launcher's own grace period is a few seconds
    if (!running()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(-pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  status_ = status;
  pid_ = -1;
}

std::string PipelineProcess::log_tail(std::size_t lines) const {
  std::ifstream in(log_path_);
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    tail.push_back(line);
    if (tail.size() > lines) tail.pop_front();
  }
  std::string out;
  for (const auto& l : tail) out += "    " + l + "\n";
  return out;
}

}  // namespace tweezers::trials
