#pragma once
// The one way a tweezers service talks DDS: a participant made from the XML profiles,
// typed writers and readers whose QoS comes from their topic role's profile (with the
// deadline derived from the configured rate), health counters on every entity, and a
// system/diagnostics publisher.
//
//   runtime::Node node({.name = "tracker", .domain_id = 7, .qos_file = "config/qos/tweezers.xml"},
//   log); auto frames = node.make_reader<msgs::FramePubSubType>(topics::kFrame, Role::kFrames,
//                                                         {.deadline = 2ms});
//   auto features = node.make_writer<msgs::FeaturesPubSubType>(topics::kFeatures, Role::kFeatures);
//   node.start_diagnostics(&loop.stats());
#include <sys/types.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/log.hpp"
#include "runtime/deadlines.hpp"
#include "runtime/fault_transport.hpp"
#include "runtime/health.hpp"
#include "runtime/participant_log.hpp"
#include "runtime/reader.hpp"
#include "runtime/role.hpp"
#include "runtime/security.hpp"
#include "runtime/writer.hpp"

namespace tweezers::runtime {

class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeOptions {
  std::string name;  // node name: diagnostics, logs, participant name
  int domain_id = 0;
  std::string qos_file;  // "" = $FASTRTPS_DEFAULT_PROFILES_FILE, else config/qos/tweezers.xml
  std::string participant_profile = "tweezers_participant";
  // Deadlines of the periodic topics derive from this (deadlines.hpp); applied to
  // every writer and reader unless EntityOverrides::deadline says otherwise.
  DeadlinePolicy deadlines;
  SecurityOptions security;  // DDS Security (security.hpp); off unless a directory is given
  bool lock_memory = false;  // --mlock: mlockall once the participant exists (systemd units)
  // --dds-threads: false creates the participant with the thread at normal scheduling, so
  // Fast DDS's timer thread runs normally (housekeeping.hpp); true leaves every thread of
  // the participant the process's real-time policy.
  bool realtime_dds_threads = false;
  // --dds-threads receive (not the default: see docs/known-limits.md): with
  // realtime_dds_threads false, the transports'
  // receive threads (UDP, shared-memory transport) get the creating thread's real-time
  // policy back once the participant exists (receive_threads.hpp), so input that comes by
  // a transport (a `--shared-memory no` node, another host) is not queued behind normal
  // work; the timer thread stays normal. No effect in a thread at normal scheduling.
  bool realtime_receive_threads = false;
  FaultOptions fault;  // fault injection (tests only): fault_transport.hpp
  // --shared-memory no: the node shares no memory with other processes, so no peer's
  // death can stall or abort it (shared_memory.hpp); its samples go by loopback UDP.
  bool shared_memory = true;
  // --frame-data-sharing off: frame writers publish without data-sharing. Fast DDS 2.9.1
  // copies a data-sharing writer's frame into every reader of the same process; a writer
  // without data-sharing shares its payload pool with them (one pool per topic), so a
  // composed tracker takes the frame in place, and readers in other processes get it by
  // the shared-memory transport, copied once, after the in-process readers
  // (docs/design/composition.md).
  bool frame_data_sharing = true;
  // --same-host-udp no: readers that shared memory reaches on this host get no datagram
  // beside it (ShmFirstUdpTransport, shm_first_udp.hpp), which halves the wake-ups of the
  // observers' transport readers. Not the default: the datagram is also the path that
  // still works when a peer SIGKILLed inside a shared-memory port's lock has wedged that
  // port (docs/design/cpu-cost.md).
  bool same_host_udp = true;
  // --poll-reader TOPIC@CPU / $TWEEZERS_POLL_READERS: these topics' readers deliver by a
  // thread spinning on that CPU (polled_reader.hpp). Every topic must be one the node
  // reads, checked when it starts its diagnostics (check_poll_readers).
  std::map<std::string, int> poll_readers;
  // --sample-timers / $TWEEZERS_SAMPLE_TIMERS: false (off, the default) sets no DDS
  // deadline on any writer or reader: each counts its deadline misses from the gaps between
  // its samples instead (TopicHealth::count_gap, a silence still going on included in the
  // diagnostics), and readers track liveliness only when they ask
  // (EntityOverrides::track_liveliness, the monitor). True (dds) leaves deadlines and
  // liveliness to Fast DDS, whose timers restart on every sample written and taken and wake
  // the participant's timer thread several times a sample (docs/design/cpu-cost.md).
  // Every process of a cell must agree: a reader asking a deadline of a writer offering
  // none is refused (incompatible_qos).
  bool sample_timers = false;
};

// Per-entity changes on top of the role's XML profile.
struct EntityOverrides {
  // Default: deadline_for(topic, NodeOptions::deadlines). A zero duration means none.
  std::optional<std::chrono::nanoseconds> deadline;
  std::optional<bool> data_sharing;  // false: force the transports (fault tests)
  std::optional<int> depth;          // history depth
  // false: best effort whatever the role's profile says (an observer's reader, which
  // must not make the pipeline's reliable writers keep history or repair for it).
  std::optional<bool> reliable;
  // Reader: false requests an infinite liveliness lease, so the reader tracks no writer's
  // liveliness. Fast DDS restarts a liveliness timer on every sample it receives, which
  // wakes the participant's timer thread each time (1 000 a second on hand/joint_state):
  // a reader whose node does not report liveliness (the trial runner) should not pay it.
  std::optional<bool> track_liveliness;
};

class LoopStats;  // loop.hpp

class Node {
 public:
  Node(NodeOptions options, common::Logger& log);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  template <class PubSubType>
  Writer<PubSubType> make_writer(const std::string& topic, Role role, EntityOverrides o = {}) {
    auto* t = topic_for<PubSubType>(topic);
    if (!o.deadline) o.deadline = deadline_for(topic, options_.deadlines);
    if (role == Role::kFrames && !options_.frame_data_sharing && !o.data_sharing) {
      o.data_sharing = false;
    }
    TopicHealth& health = health_.add_topic(topic, true);
    if (!options_.sample_timers) {
      health.gap_deadline_ns = o.deadline->count();
      o.deadline = std::chrono::nanoseconds(0);
    }
    auto qos = writer_qos(role, o);
    auto listener = std::make_unique<WriterHealthListener>(health, log_);
    auto* w = publisher_->create_datawriter(t, qos, listener.get(),
                                            eprosima::fastdds::dds::StatusMask::all());
    if (w == nullptr) {
      throw RuntimeError("node '" + options_.name + "': cannot create writer on '" + topic +
                         "' with profile " + writer_profile(role) +
                         " (incompatible QoS or data-sharing unavailable)");
    }
    Writer<PubSubType> writer(publisher_, w, std::move(listener), health);
    // A frame writer's loan pool is touched once here, before its first frame
    // (Writer::prefault_loans), by every process that writes frames.
    if (role == Role::kFrames) {
      log_.info("'%s': %d loan pool samples touched before the first write", topic.c_str(),
                writer.prefault_loans());
    }
    return writer;
  }

  template <class PubSubType>
  Reader<PubSubType> make_reader(const std::string& topic, Role role, EntityOverrides o = {}) {
    auto* t = topic_for<PubSubType>(topic);
    if (!o.deadline) o.deadline = deadline_for(topic, options_.deadlines);
    TopicHealth& health = health_.add_topic(topic, false);
    if (!options_.sample_timers) {
      // As for writers: misses counted from the gaps (TopicHealth::count_gap), not by DDS.
      health.gap_deadline_ns = o.deadline->count();
      o.deadline = std::chrono::nanoseconds(0);
      if (!o.track_liveliness) o.track_liveliness = false;
    }
    auto qos = reader_qos(role, o);
    auto listener = std::make_unique<ReaderHealthListener>(health, log_);
    // data_available is left to the reader's WaitSet, not the listener.
    auto mask = eprosima::fastdds::dds::StatusMask::all() >>
                eprosima::fastdds::dds::StatusMask::data_available();
    auto* r = subscriber_->create_datareader(t, qos, listener.get(), mask);
    if (r == nullptr) {
      throw RuntimeError("node '" + options_.name + "': cannot create reader on '" + topic +
                         "' with profile " + reader_profile(role));
    }
    Reader<PubSubType> reader(subscriber_, r, std::move(listener), health);
    if (auto it = options_.poll_readers.find(topic); it != options_.poll_readers.end()) {
      reader.poll_on_cpu(it->second);
      warn_polled(topic, it->second);
    }
    return reader;
  }

  // Throws RuntimeError when a --poll-reader topic is not one this node has a reader on:
  // a typo or a topic the node writes would otherwise poll nothing, silently.
  // start_diagnostics calls it, since every node starts them once its entities exist.
  void check_poll_readers() const;

  // Publishes system/diagnostics every period from a background thread: per-topic
  // health, named counters and (if given) the main loop's timing.
  void start_diagnostics(const LoopStats* loop = nullptr,
                         std::chrono::milliseconds period = std::chrono::milliseconds(1000));
  // Publishes one diagnostics sample now (also done once more at shutdown).
  void publish_diagnostics();

  HealthRegistry& health() { return health_; }
  NamedCounter& counter(const std::string& name) { return health_.counter(name); }
  common::Logger& log() { return log_; }
  const NodeOptions& options() const { return options_; }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }

 private:
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic_for(const std::string& topic) {
    std::lock_guard lock(mutex_);
    if (auto it = topics_.find(topic); it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    if (participant_->find_type(type.get_type_name()) == nullptr) {
      type.register_type(participant_);
    }
    auto* t = participant_->create_topic(topic, type.get_type_name(),
                                         eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) {
      throw RuntimeError("node '" + options_.name + "': cannot create topic '" + topic +
                         "' of type " + type.get_type_name() +
                         " (is the topic already used with another type?)");
    }
    topics_[topic] = t;
    return t;
  }
  eprosima::fastdds::dds::DataWriterQos writer_qos(Role role, const EntityOverrides& o);
  eprosima::fastdds::dds::DataReaderQos reader_qos(Role role, const EntityOverrides& o);
  void diagnostics_thread(std::chrono::milliseconds period);
  void warn_polled(const std::string& topic, int cpu);
  // The receive threads among those the participant started (not in before, sorted) at
  // the calling thread's policy (NodeOptions::realtime_receive_threads).
  void raise_receive_threads(const std::vector<pid_t>& before);

  NodeOptions options_;
  common::Logger& log_;
  HealthRegistry health_;
  ParticipantLog participant_log_;  // outlives the participant it listens to
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;

  struct Diag;
  std::unique_ptr<Diag> diag_;
};

// Resolves which XML profiles file a process uses: the explicit path, else
// $FASTRTPS_DEFAULT_PROFILES_FILE, else config/qos/tweezers.xml found from the working
// directory or beside the executable's install. Throws RuntimeError if none exists.
std::string resolve_qos_file(const std::string& explicit_path);

}  // namespace tweezers::runtime
