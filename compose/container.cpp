#include "compose/container.hpp"

#include <pthread.h>
#include <sched.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "compose/registry.hpp"
#include "runtime/node.hpp"

namespace tweezers::compose {

namespace {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

// The value of --qos in a component's argv ("" when not given: the environment's).
std::string qos_argument(const std::vector<std::string>& args) {
  std::string qos;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--qos" && i + 1 < args.size()) qos = args[i + 1];
    if (args[i].rfind("--qos=", 0) == 0) qos = args[i].substr(6);
  }
  return qos;
}

// What the launcher does between fork and exec for a process, for this thread: every
// thread the component starts (Fast DDS's included) inherits it. Refused: a warning, and
// the component runs with normal scheduling, as a refused process does.
void apply_scheduling(const common::ComponentRun& run, const common::Logger& log) {
  if (!run.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (const int c : run.cpus) CPU_SET(c, &set);
    if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set); rc != 0) {
      log.warn("%s: CPU affinity refused (%s); it runs on any CPU", run.component.c_str(),
               std::strerror(rc));
    }
  }
  if (run.rt_priority > 0) {
    sched_param param{};
    param.sched_priority = run.rt_priority;
    if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); rc != 0) {
      log.warn("%s: SCHED_FIFO priority %d refused (%s); it runs with normal scheduling",
               run.component.c_str(), run.rt_priority, std::strerror(rc));
    }
  }
}

}  // namespace

void preload_profiles(const std::vector<common::ComponentRun>& runs, const common::Logger& log) {
  auto* factory = DomainParticipantFactory::get_instance();
  // The default profiles ($FASTRTPS_DEFAULT_PROFILES_FILE) load on first use: here, once.
  factory->load_profiles();
  std::set<std::string> files;
  for (const auto& r : runs) files.insert(runtime::resolve_qos_file(qos_argument(r.args)));
  for (const auto& f : files) {
    if (factory->load_XML_profiles_file(f) != ReturnCode_t::RETCODE_OK) {
      throw runtime::RuntimeError("QoS profiles file '" + f +
                                  "' could not be parsed (see the Fast DDS error above)");
    }
    log.debug("QoS profiles %s loaded for every component", f.c_str());
  }
}

int run_components(const std::vector<common::ComponentRun>& runs, runtime::ShutdownSignal& shutdown,
                   const common::Logger& log) {
  std::mutex mutex;
  int exit_code = 0;
  std::vector<std::thread> threads;
  threads.reserve(runs.size());
  for (const auto& run : runs) {
    const Component* component = find_component(run.component);
    threads.emplace_back([&, component] {
      apply_scheduling(run, log);
      std::vector<std::string> strings{run.component};
      strings.insert(strings.end(), run.args.begin(), run.args.end());
      std::vector<char*> argv;
      for (auto& s : strings) argv.push_back(s.data());
      argv.push_back(nullptr);
      const int rc = component->entry(static_cast<int>(strings.size()), argv.data(), shutdown);
      {
        std::lock_guard lock(mutex);
        if (exit_code == 0) exit_code = rc;
      }
      if (rc != 0 || !shutdown.requested()) {
        log.info("%s ended with status %d: stopping the other components", run.component.c_str(),
                 rc);
      }
      shutdown.request();
    });
  }
  for (auto& t : threads) t.join();
  return exit_code;
}

}  // namespace tweezers::compose
