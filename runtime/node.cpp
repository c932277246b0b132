#include "runtime/node.hpp"

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <pthread.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <type_traits>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/housekeeping.hpp"
#include "runtime/loop.hpp"
#include "runtime/receive_threads.hpp"
#include "runtime/shared_memory.hpp"
#include "runtime/shm_first_udp.hpp"

namespace tweezers::runtime {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Fast DDS's own log goes to stdout by default: a security handshake's error printed
// there broke `tweezers-trials --json`, whose stdout is the report. Every level goes to
// stderr, where the node's own log is. Fast DDS's log is one per process, so once.
void fastdds_log_to_stderr() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto consumer = std::make_unique<StdoutErrConsumer>();
    consumer->stderr_threshold(Log::Kind::Info);
    Log::ClearConsumers();
    Log::RegisterConsumer(std::move(consumer));
  });
}

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds ns) {
  const auto secs = std::chrono::duration_cast<std::chrono::seconds>(ns);
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(secs.count()),
                                        static_cast<uint32_t>((ns - secs).count()));
}

// The same overrides on writer and reader QoS (both have deadline, data_sharing, history,
// reliability).
template <class Qos>
void apply_overrides(Qos& qos, const EntityOverrides& o) {
  if (o.deadline && o.deadline->count() > 0) qos.deadline().period = to_duration(*o.deadline);
  if (o.data_sharing) {
    if (*o.data_sharing) {
      qos.data_sharing().automatic();
    } else {
      qos.data_sharing().off();
    }
  }
  if (o.depth) qos.history().depth = *o.depth;
  if (o.reliable) {
    qos.reliability().kind = *o.reliable ? eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS
                                         : eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  }
}

template <std::size_t N>
void copy_string(eprosima::fastrtps::fixed_string<N>& out, const std::string& in) {
  out = in.substr(0, N).c_str();
}

}  // namespace

std::string resolve_qos_file(const std::string& explicit_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!explicit_path.empty()) {
    if (!fs::is_regular_file(explicit_path, ec)) {
      throw RuntimeError("QoS profiles file '" + explicit_path + "' does not exist");
    }
    return explicit_path;
  }
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env) {
    if (!fs::is_regular_file(env, ec)) {
      throw RuntimeError(std::string("FASTRTPS_DEFAULT_PROFILES_FILE='") + env +
                         "' does not exist");
    }
    return env;
  }
  for (const char* candidate : {"config/qos/tweezers.xml", "../config/qos/tweezers.xml",
                                "/usr/local/share/tweezers/config/qos/tweezers.xml"}) {
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  throw RuntimeError(
      "no QoS profiles file: pass --qos FILE or set FASTRTPS_DEFAULT_PROFILES_FILE "
      "(the project's is config/qos/tweezers.xml)");
}

struct Node::Diag {
  std::optional<Writer<msgs::DiagnosticsPubSubType>> writer;
  const LoopStats* loop = nullptr;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable cv;
  bool stop = false;
};

Node::Node(NodeOptions options, common::Logger& log)
    : options_(std::move(options)), log_(log), participant_log_(log) {
  fastdds_log_to_stderr();
  const std::string qos_file = resolve_qos_file(options_.qos_file);
  auto* factory = DomainParticipantFactory::get_instance();
  // Loading the same file twice (several nodes in one process) is harmless; a broken
  // file is not.
  if (factory->load_XML_profiles_file(qos_file) != ReturnCode_t::RETCODE_OK) {
    throw RuntimeError("QoS profiles file '" + qos_file +
                       "' could not be parsed (see the Fast DDS error above)");
  }
  if (options_.domain_id < 0 || options_.domain_id > 232) {
    throw RuntimeError("domain id " + std::to_string(options_.domain_id) +
                       " is out of range [0, 232]");
  }
  DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options_.participant_profile, pqos) !=
      ReturnCode_t::RETCODE_OK) {
    throw RuntimeError("QoS profiles file '" + qos_file + "' has no participant profile '" +
                       options_.participant_profile + "'");
  }
  pqos.name(options_.name);
  if (!options_.shared_memory) drop_shared_memory_transport(pqos);
  if (!options_.same_host_udp) prefer_shared_memory_over_udp(pqos);
  apply_fault_transport(options_.fault, options_.name, pqos, log_);
  apply_security(pqos, options_.security, options_.name, log_);
  const std::vector<pid_t> threads_before = thread_ids();
  bool dropped = false;
  {
    // The participant's own threads (timers, transport receive) at normal scheduling:
    // housekeeping.hpp says why.
    std::optional<NormalSchedulingScope> normal;
    if (!options_.realtime_dds_threads) dropped = normal.emplace().dropped();
    // No status goes to the participant's listener: only discovery and authentication.
    participant_ = factory->create_participant(options_.domain_id, pqos, &participant_log_,
                                               StatusMask::none());
  }
  if (participant_ == nullptr) {
    throw RuntimeError("cannot create a DDS participant on domain " +
                       std::to_string(options_.domain_id));
  }
  if (dropped && options_.realtime_receive_threads) raise_receive_threads(threads_before);
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw RuntimeError("cannot create the DDS publisher/subscriber");
  }
  // After the participant, so its pools are locked too (MCL_FUTURE covers what follows).
  if (options_.lock_memory) apply_realtime({.lock_memory = true}, log_);
  log_.debug("participant '%s' on domain %d with profiles %s", options_.name.c_str(),
             options_.domain_id, qos_file.c_str());
}

void Node::raise_receive_threads(const std::vector<pid_t>& before) {
  std::vector<pid_t> fresh;
  for (const pid_t t : thread_ids()) {
    if (!std::binary_search(before.begin(), before.end(), t)) fresh.push_back(t);
  }
  int policy = SCHED_OTHER;
  sched_param param{};
  pthread_getschedparam(pthread_self(), &policy, &param);
  const ReceiveThreadsResult r =
      promote_receive_threads(fresh, policy, param, std::chrono::milliseconds(500));
  if (!r.error.empty() || r.promoted == 0 || r.unsettled > 0) {
    log_.warn(
        "participant '%s': %d transport receive threads at priority %d, %d threads left "
        "normal, %d not settled in 500 ms%s%s; input by UDP or the SHM transport may wait "
        "behind normal work",
        options_.name.c_str(), r.promoted, param.sched_priority, r.others, r.unsettled,
        r.error.empty() ? "" : ": ", r.error.c_str());
    return;
  }
  log_.debug("participant '%s': %d transport receive threads at priority %d, %d threads normal",
             options_.name.c_str(), r.promoted, param.sched_priority, r.others);
}

Node::~Node() {
  if (diag_) {
    {
      std::lock_guard lock(diag_->mutex);
      diag_->stop = true;
    }
    diag_->cv.notify_all();
    if (diag_->thread.joinable()) diag_->thread.join();
    publish_diagnostics();
    diag_->writer.reset();
  }
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

DataWriterQos Node::writer_qos(Role role, const EntityOverrides& o) {
  DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(writer_profile(role), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw RuntimeError("QoS profiles have no data_writer profile '" + writer_profile(role) + "'");
  }
  apply_overrides(qos, o);
  apply_fault_writer_qos(options_.fault, qos);
  if (!options_.shared_memory) qos.data_sharing().off();
  return qos;
}

DataReaderQos Node::reader_qos(Role role, const EntityOverrides& o) {
  DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(reader_profile(role), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw RuntimeError("QoS profiles have no data_reader profile '" + reader_profile(role) + "'");
  }
  apply_overrides(qos, o);
  if (!options_.shared_memory) qos.data_sharing().off();
  if (o.track_liveliness && !*o.track_liveliness) {
    qos.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
  }
  return qos;
}

void Node::warn_polled(const std::string& topic, int cpu) {
  log_.warn(
      "reader on '%s' is polled on CPU %d: a thread spins there at 100%% of the core whether "
      "samples come or not; give that core to this hop alone (isolcpus, the other processes' "
      "cpus:), or everything else scheduled on it waits behind the spinner",
      topic.c_str(), cpu);
}

void Node::check_poll_readers() const {
  std::string reads;
  for (const auto& t : health_.topics()) {
    if (t.is_writer) continue;
    reads += (reads.empty() ? "" : ", ") + t.topic;
  }
  for (const auto& [topic, cpu] : options_.poll_readers) {
    bool found = false;
    for (const auto& t : health_.topics()) found = found || (!t.is_writer && t.topic == topic);
    if (!found) {
      throw RuntimeError("node '" + options_.name + "': --poll-reader '" + topic + "@" +
                         std::to_string(cpu) + "': the node reads no topic '" + topic +
                         "' (it reads: " + (reads.empty() ? "none" : reads) + ")");
    }
  }
}

void Node::start_diagnostics(const LoopStats* loop, std::chrono::milliseconds period) {
  check_poll_readers();
  if (diag_) return;
  diag_ = std::make_unique<Diag>();
  diag_->loop = loop;
  diag_->writer.emplace(
      make_writer<msgs::DiagnosticsPubSubType>(topics::kDiagnostics, Role::kDiagnostics));
  diag_->thread = std::thread([this, period] { diagnostics_thread(period); });
}

void Node::diagnostics_thread(std::chrono::milliseconds period) {
  std::unique_lock lock(diag_->mutex);
  while (!diag_->stop) {
    diag_->cv.wait_for(lock, period, [this] { return diag_->stop; });
    if (diag_->stop) break;
    lock.unlock();
    publish_diagnostics();
    lock.lock();
  }
}

void Node::publish_diagnostics() {
  if (!diag_ || !diag_->writer) return;
  msgs::Diagnostics d;
  copy_string(d.node(), options_.name);
  d.stamp_ns(common::monotonic_ns());
  if (const LoopStats* s = diag_->loop) {
    d.loop_iterations(s->iterations());
    d.loop_overruns(s->overruns());
    d.loop_period_us(s->period_us());
    d.loop_lateness_p99_us(s->lateness_percentile_us(0.99));
    d.loop_lateness_max_us(s->max_lateness_us());
    static_assert(std::tuple_size_v<std::remove_reference_t<decltype(d.loop_lateness_buckets())>> ==
                  common::kLatencyBuckets);
    for (std::size_t i = 0; i < d.loop_lateness_buckets().size(); ++i) {
      d.loop_lateness_buckets()[i] = s->lateness_bucket(i);
    }
    d.loop_lateness_sum_s(s->lateness_sum_s());
  }
  for (const auto& t : health_.topics()) {
    if (d.topics().size() >= 16) break;
    if (t.topic == topics::kDiagnostics) continue;
    msgs::TopicHealth h;
    copy_string(h.topic(), std::string(t.is_writer ? "w:" : "r:") + t.topic);
    h.samples(static_cast<uint32_t>(t.samples));
    h.deadline_missed(static_cast<uint32_t>(t.deadline_missed));
    h.liveliness_lost(static_cast<uint32_t>(t.liveliness_lost));
    h.liveliness_changes(static_cast<uint32_t>(t.liveliness_changes));
    h.samples_lost(static_cast<uint32_t>(t.samples_lost));
    h.malformed(static_cast<uint32_t>(t.malformed));
    d.topics().push_back(h);
  }
  // How many remote endpoints each of the node's own has matched, before the named
  // counters so none is cut: with DDS Security one side of a link can be matched while the
  // other is not, and only both sides' counts tell that a link is up (the trial runner
  // waits for it, services/trials/readiness.hpp).
  for (const auto& t : health_.topics()) {
    if (d.counters().size() >= 32) break;
    if (t.topic == topics::kDiagnostics) continue;
    msgs::Counter c;
    copy_string(c.name(), std::string("matched ") + (t.is_writer ? "w:" : "r:") + t.topic);
    c.value(static_cast<std::uint64_t>(std::max(t.matched, 0)));
    d.counters().push_back(c);
  }
  for (const auto& [name, value] : health_.counters()) {
    if (d.counters().size() >= 32) break;
    msgs::Counter c;
    copy_string(c.name(), name);
    c.value(value);
    d.counters().push_back(c);
  }
  diag_->writer->write(d);
}

}  // namespace tweezers::runtime
