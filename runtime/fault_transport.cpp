#include "runtime/fault_transport.hpp"

#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace tweezers::runtime {

namespace {

constexpr const char* kDropEnv = "TWEEZERS_FAULT_DROP_PERCENT";

void check_percent(int p, const std::string& what) {
  if (p < 0 || p > 100) {
    throw std::invalid_argument(what + " = " + std::to_string(p) +
                                ": the share of DATA messages to drop must be in [0, 100] %");
  }
}

}  // namespace

FaultOptions fault_options_from_env() {
  FaultOptions f;
  const char* env = std::getenv(kDropEnv);
  if (env == nullptr || *env == '\0') return f;
  const std::string text(env);
  std::size_t used = 0;
  long value = -1;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) {
    throw std::invalid_argument(std::string("$") + kDropEnv + "='" + text +
                                "' is not an integer percent in [0, 100]");
  }
  check_percent(static_cast<int>(value), std::string("$") + kDropEnv);
  f.drop_data_percent = static_cast<int>(value);
  return f;
}

void apply_fault_transport(const FaultOptions& f, const std::string& node,
                           eprosima::fastdds::dds::DomainParticipantQos& qos, common::Logger& log) {
  check_percent(f.drop_data_percent, "drop_data_percent");
  if (!f.active()) return;
  auto udp = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
  udp->dropDataMessagesPercentage = static_cast<std::uint8_t>(f.drop_data_percent);
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  qos.transport().user_transports.push_back(udp);
  log.warn(
      "FAULT INJECTION RUN: participant '%s' drops %d%% of the DATA messages it sends "
      "(Fast DDS test_UDPv4Transport; no shared memory, no data-sharing on its writers). "
      "Never on a real cell.",
      node.c_str(), f.drop_data_percent);
}

void apply_fault_writer_qos(const FaultOptions& f, eprosima::fastdds::dds::DataWriterQos& qos) {
  if (f.active()) qos.data_sharing().off();
}

}  // namespace tweezers::runtime
