#include "runtime/participant_log.hpp"

#include <sstream>
#include <string>

namespace tweezers::runtime {

namespace {

std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream s;
  s << guid.guidPrefix;
  return s.str();
}

}  // namespace

void ParticipantLog::on_participant_discovery(
    eprosima::fastdds::dds::DomainParticipant*,
    eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
  const char* what = nullptr;
  switch (info.status) {
    case Status::DISCOVERED_PARTICIPANT:
      what = "discovered";
      break;
    case Status::REMOVED_PARTICIPANT:
      what = "removed";
      break;
    case Status::DROPPED_PARTICIPANT:
      what = "dropped (lease expired)";
      break;
    default:
      return;
  }
  log_.info("participant '%s' (%s) %s", info.info.m_participantName.c_str(),
            guid_text(info.info.m_guid).c_str(), what);
}

void ParticipantLog::onParticipantAuthentication(
    eprosima::fastdds::dds::DomainParticipant*,
    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
  if (info.status == Status::AUTHORIZED_PARTICIPANT) {
    log_.info("participant %s authenticated", guid_text(info.guid).c_str());
    return;
  }
  refused_.fetch_add(1);
  log_.warn("participant %s failed DDS Security authentication or access control",
            guid_text(info.guid).c_str());
}

}  // namespace tweezers::runtime
