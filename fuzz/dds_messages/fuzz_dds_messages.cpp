// libFuzzer target for received DDS samples: the first byte picks a topic type, the rest
// is its serialized payload (encapsulation + CDR), as a peer could put on the wire. The
// generated deserializer (fastddsgen, on Fast CDR) must refuse it (false or a Fast CDR
// exception, which every take catches) or give a sample; a sample that passes the
// runtime's bound check (runtime/validate.hpp) must serialize again into the
// type's maximum size and reach the servo's copy into plain data without a crash, leak or
// undefined behaviour. (Frame needs 1.3 MB of payload to decode: its seeds only reach the
// refusal of short payloads.)
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/validate.hpp"
#include "services/servo/messages.hpp"

namespace {

namespace msgs = tweezers::msgs;
using eprosima::fastrtps::rtps::SerializedPayload_t;

void consume(const msgs::Features& m) {
  (void)tweezers::servo::from_msg(m);
}
void consume(const msgs::JointState& m) {
  const auto in = tweezers::servo::from_msg(m);
  if (in.count > static_cast<int>(msgs::MAX_JOINTS)) __builtin_trap();
}
template <class T>
void consume(const T&) {}

template <class Msg, class PubSub>
void try_type(const std::uint8_t* data, std::size_t size) {
  PubSub type;
  SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  auto msg = std::make_unique<Msg>();  // Frame is 1.3 MB: not on the stack
  try {
    if (!type.deserialize(&payload, msg.get())) return;
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return;
  }
  if (!tweezers::runtime::within_bounds(*msg)) return;  // the reader counts it as malformed
  SerializedPayload_t out(type.m_typeSize);
  if (!type.serialize(msg.get(), &out)) __builtin_trap();
  if (out.length > type.m_typeSize) __builtin_trap();
  consume(*msg);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 14) {
    case 0:
      try_type<msgs::Trace, msgs::TracePubSubType>(p, n);
      break;
    case 1:
      try_type<msgs::Frame, msgs::FramePubSubType>(p, n);
      break;
    case 2:
      try_type<msgs::ImagePoint, msgs::ImagePointPubSubType>(p, n);
      break;
    case 3:
      try_type<msgs::Features, msgs::FeaturesPubSubType>(p, n);
      break;
    case 4:
      try_type<msgs::JointState, msgs::JointStatePubSubType>(p, n);
      break;
    case 5:
      try_type<msgs::JointCommand, msgs::JointCommandPubSubType>(p, n);
      break;
    case 6:
      try_type<msgs::ServoStatus, msgs::ServoStatusPubSubType>(p, n);
      break;
    case 7:
      try_type<msgs::Vec3, msgs::Vec3PubSubType>(p, n);
      break;
    case 8:
      try_type<msgs::GroundTruth, msgs::GroundTruthPubSubType>(p, n);
      break;
    case 9:
      try_type<msgs::TopicHealth, msgs::TopicHealthPubSubType>(p, n);
      break;
    case 10:
      try_type<msgs::Counter, msgs::CounterPubSubType>(p, n);
      break;
    case 11:
      try_type<msgs::Diagnostics, msgs::DiagnosticsPubSubType>(p, n);
      break;
    case 12:
      try_type<msgs::TrialControl, msgs::TrialControlPubSubType>(p, n);
      break;
    default:
      try_type<msgs::EStop, msgs::EStopPubSubType>(p, n);
      break;
  }
  return 0;
}
