#include "runtime/polled_reader.hpp"

#include <pthread.h>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace tweezers::runtime {

namespace {

void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

bool may_run_on(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return false;
  return cpu >= 0 && cpu < CPU_SETSIZE && CPU_ISSET(cpu, &set);
}

int parse_cpu(const std::string& text, const std::string& item, const std::string& where) {
  std::size_t used = 0;
  int cpu = -1;
  try {
    cpu = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) {
    throw std::invalid_argument(where + " '" + item + "': CPU '" + text + "' is not a number");
  }
  if (!may_run_on(cpu)) {
    throw std::invalid_argument(where + " '" + item + "': CPU " + text +
                                " is not one this process may run on (allowed: " + allowed_cpus() +
                                ")");
  }
  return cpu;
}

}  // namespace

std::string allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return "unknown";
  std::ostringstream out;
  const char* sep = "";
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (!CPU_ISSET(c, &set)) continue;
    int last = c;
    while (last + 1 < CPU_SETSIZE && CPU_ISSET(last + 1, &set)) ++last;
    out << sep << c;
    if (last > c) out << '-' << last;
    sep = ",";
    c = last;
  }
  return out.str();
}

std::map<std::string, int> parse_poll_readers(const std::vector<std::string>& items,
                                              const std::string& where) {
  std::map<std::string, int> out;
  std::map<int, std::string> by_cpu;
  for (const std::string& item : items) {
    const auto at = item.rfind('@');
    if (at == std::string::npos || at == 0) {
      throw std::invalid_argument(where + " '" + item +
                                  "' is not TOPIC@CPU (e.g. vision/features@1)");
    }
    const std::string topic = item.substr(0, at);
    const int cpu = parse_cpu(item.substr(at + 1), item, where);
    if (out.count(topic)) {
      throw std::invalid_argument(where + " '" + item + "': topic '" + topic + "' is polled twice");
    }
    if (auto it = by_cpu.find(cpu); it != by_cpu.end()) {
      throw std::invalid_argument(where + " '" + item + "': CPU " + std::to_string(cpu) +
                                  " already spins for '" + it->second +
                                  "' (one polled reader per core)");
    }
    out[topic] = cpu;
    by_cpu[cpu] = topic;
  }
  return out;
}

PolledDelivery::PolledDelivery(eprosima::fastdds::dds::DataReader& reader, int cpu,
                               std::function<void()> fn)
    : fn_(std::move(fn)) {
  int policy = SCHED_OTHER;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &policy, &param);
  if ((policy == SCHED_FIFO || policy == SCHED_RR) && param.sched_priority > 1) {
    --param.sched_priority;
  }
  thread_ = std::thread([this, &reader, cpu, policy, param] { run(reader, cpu, policy, param); });
  while (!ready_.load(std::memory_order_acquire)) std::this_thread::yield();
}

PolledDelivery::~PolledDelivery() {
  stop_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

void PolledDelivery::run(eprosima::fastdds::dds::DataReader& reader, int cpu, int policy,
                         sched_param param) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (const int e = pthread_setaffinity_np(pthread_self(), sizeof(set), &set); e != 0) {
    setup_error_ = "cannot pin to CPU " + std::to_string(cpu) + ": " + std::strerror(e);
  } else if (const int e2 = pthread_setschedparam(pthread_self(), policy, &param); e2 != 0) {
    setup_error_ =
        "cannot set priority " + std::to_string(param.sched_priority) + ": " + std::strerror(e2);
  }
  ready_.store(true, std::memory_order_release);
  auto& condition = reader.get_statuscondition();
  while (!stop_.load(std::memory_order_relaxed)) {
    if (condition.get_trigger_value()) {
      fn_();
      continue;
    }
    for (int i = 0; i < 8; ++i) cpu_relax();
  }
}

}  // namespace tweezers::runtime
