#include "services/topic/discovery.hpp"

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "runtime/node.hpp"

namespace tweezers::topic {

namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string prefix_of(const rtps::GUID_t& guid) {
  std::ostringstream s;
  s << guid.guidPrefix;
  return s.str();
}

class Listener final : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard lock(mutex_);
    names_[prefix_of(info.info.m_guid)] = info.info.m_participantName.to_string();
  }
  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    add(info.info.topicName().to_string(), info.info.typeName().to_string(),
        prefix_of(info.info.guid()), true);
  }
  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    add(info.info.topicName().to_string(), info.info.typeName().to_string(),
        prefix_of(info.info.guid()), false);
  }
  std::vector<TopicEntry> result() {
    std::lock_guard lock(mutex_);
    std::map<std::string, TopicEntry> by_topic;
    for (const Endpoint& e : endpoints_) {
      TopicEntry& t = by_topic[e.topic];
      t.topic = e.topic;
      t.types.insert(e.type);
      const auto it = names_.find(e.participant);
      const std::string who = it != names_.end() ? it->second : e.participant;
      (e.writer ? t.writers : t.readers).insert(who);
    }
    std::vector<TopicEntry> out;
    for (auto& [name, t] : by_topic) out.push_back(std::move(t));
    return out;
  }

 private:
  struct Endpoint {
    std::string topic, type, participant;
    bool writer;
  };
  void add(std::string topic, std::string type, std::string participant, bool writer) {
    std::lock_guard lock(mutex_);
    endpoints_.push_back({std::move(topic), std::move(type), std::move(participant), writer});
  }
  std::mutex mutex_;
  std::vector<Endpoint> endpoints_;
  std::map<std::string, std::string> names_;
};

}  // namespace

std::vector<TopicEntry> discover_topics(int domain, const std::string& qos_file, double seconds) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const std::string qos = runtime::resolve_qos_file(qos_file);
  if (factory->load_XML_profiles_file(qos) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot load the QoS profiles " + qos);
  }
  Listener listener;
  dds::DomainParticipantQos pqos;
  factory->get_participant_qos_from_profile("tweezers_participant", pqos);
  pqos.name("tweezers-topic");
  auto* p = factory->create_participant(domain, pqos, &listener, dds::StatusMask::all());
  if (p == nullptr) throw std::runtime_error("cannot join DDS domain " + std::to_string(domain));
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  p->set_listener(nullptr);
  std::vector<TopicEntry> out = listener.result();
  factory->delete_participant(p);
  return out;
}

}  // namespace tweezers::topic
