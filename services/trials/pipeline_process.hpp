#pragma once
// The pipeline under tweezers-launch, as a child process of the runner whose output goes
// to a log file. Stopped (SIGTERM to its process group, then SIGKILL) on destruction.
#include <sys/types.h>

#include <string>
#include <vector>

namespace tweezers::trials {

class PipelineProcess {
 public:
  PipelineProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~PipelineProcess();
  PipelineProcess(const PipelineProcess&) = delete;
  PipelineProcess& operator=(const PipelineProcess&) = delete;

  // False once the launcher has exited; exit_status() then tells how.
  bool running();
  int exit_status() const { return status_; }
  // The last lines of the log, to explain a failure.
  std::string log_tail(std::size_t lines = 20) const;
  void stop();

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  std::string log_path_;
};

}  // namespace tweezers::trials
