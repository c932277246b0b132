#include "services/launch/summary.hpp"

#include <cstdio>

#include "common/json.hpp"

namespace tweezers::launch {

namespace {

// " [SCHED_FIFO 80] [cpus 1 0]", or "" for normal scheduling on any CPU.
std::string scheduling(const ProcessSpec& p) {
  std::string sched;
  if (p.rt_priority > 0) {
    sched += " [SCHED_FIFO ";
    sched += std::to_string(p.rt_priority);
    sched += ']';
  }
  if (!p.cpus.empty()) {
    sched += " [cpus";
    for (const int c : p.cpus) {
      sched += ' ';
      sched += std::to_string(c);
    }
    sched += ']';
  }
  return sched;
}

}  // namespace

void print_commands(const LaunchSpec& spec, const std::vector<std::string>& executables,
                    bool json) {
  common::JsonWriter j;
  j.begin_object().key("file").value(spec.file).key("domain").value(spec.domain);
  j.key("qos").value(spec.qos).key("processes").begin_array();
  for (std::size_t i = 0; i < spec.processes.size(); ++i) {
    const auto& p = spec.processes[i];
    if (!p.enabled) continue;
    const auto argv = command_line(spec, p, executables[i]);
    j.begin_object().key("name").value(p.name).key("argv").array(argv);
    j.key("restart").value(p.restart == RestartPolicy::kOnFailure ? "on-failure" : "never");
    j.key("required").value(p.required).key("rt_priority").value(p.rt_priority);
    j.key("cpus").begin_array();
    for (const int c : p.cpus) j.value(c);
    j.end_array().end_object();
    if (!json) {
      std::string cmd;
      for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
      std::printf("%s: %s%s\n", p.name.c_str(), cmd.c_str(), scheduling(p).c_str());
    }
  }
  j.end_array().end_object();
  if (json) std::puts(j.str().c_str());
}

void log_result(const LaunchResult& result, const common::Logger& log) {
  for (const auto& p : result.processes) {
    log.info("%s: %s (started %d, restarted %d)", p.name.c_str(), p.last_status.c_str(), p.starts,
             p.restarts);
  }
  if (result.exit_code == 0) return;
  std::string failed;
  for (const auto& p : result.processes) {
    if (p.failed) failed += (failed.empty() ? "" : ", ") + p.name;
  }
  log.error("exit 1: %s%s", result.reason.c_str(),
            failed.empty() ? "" : ("; failed: " + failed).c_str());
}

void print_result_json(const LaunchResult& result) {
  common::JsonWriter j;
  j.begin_object().key("exit_code").value(result.exit_code).key("reason").value(result.reason);
  j.key("processes").begin_array();
  for (const auto& p : result.processes) {
    j.begin_object().key("name").value(p.name).key("starts").value(p.starts);
    j.key("restarts").value(p.restarts).key("failed").value(p.failed);
    j.key("status").value(p.last_status).end_object();
  }
  j.end_array().end_object();
  std::puts(j.str().c_str());
}

}  // namespace tweezers::launch
