// The hot path's types must stay bounded and plain: Fast DDS 2.9 sends a type by
// data-sharing only when it is bounded, and lends samples only when it is plain.
// fastddsgen 2.3 decides both from the IDL (an enum member is enough to lose them), and
// losing them costs no error, only a copy, a serialisation and a transport thread per hop.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "msgs/tweezersPubSubTypes.h"
#include "tests/support/test_env.hpp"

namespace msgs = tweezers::msgs;

template <class T>
void expect_bounded_and_plain(const char* name) {
  T type;
  EXPECT_TRUE(type.is_bounded()) << name << " is not bounded: it would not use data-sharing";
  EXPECT_TRUE(type.is_plain()) << name << " is not plain: it could not be loaned";
  EXPECT_FALSE(type.m_isGetKeyDefined) << name << " is keyed: data-sharing needs keyless types";
}

TEST(HotPathTypes, AreBoundedPlainAndKeyless) {
  expect_bounded_and_plain<msgs::FramePubSubType>("Frame");
  expect_bounded_and_plain<msgs::FeaturesPubSubType>("Features");
  expect_bounded_and_plain<msgs::JointStatePubSubType>("JointState");
  expect_bounded_and_plain<msgs::JointCommandPubSubType>("JointCommand");
}

// A plain type is lent by Fast DDS, which then reads a sample's CDR bytes as the struct
// itself (and a reader off data-sharing deserializes what a loaning writer filled in
// place), so its CDR layout must be its memory layout, byte for byte: the same size,
// and every field at the same offset. A tail padding or an alignment the CDR does not
// share shifts every field after it for the readers that deserialize.
//
// The check is generic, so it holds each plain type of idl/tweezers.idl without listing
// its fields: bytes of 0 and 1 (valid for every field type, a boolean included) are
// deserialized into a sample whose memory already holds the same bytes, and serialized
// back. With equal layouts, neither changes a byte; a field at another offset reads the
// neighbour's bytes, and one in two of them differ.
namespace {

std::vector<char> pattern(std::size_t n) {
  std::vector<char> p(n);
  std::uint64_t x = 0x9E3779B97F4A7C15ULL;
  for (auto& b : p) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    b = static_cast<char>(x & 1U);
  }
  return p;
}

template <class PubSubType>
void expect_cdr_is_memory(const char* name, std::set<std::string>& seen, int& plain_checked) {
  using T = typename PubSubType::type;
  seen.insert(name);
  PubSubType type;
  if (!type.is_plain()) return;  // copied through CDR, never lent: its layout is free
  ++plain_checked;
  ASSERT_EQ(T::getMaxCdrSerializedSize(), sizeof(T))
      << name << ": the CDR size is not the struct's size";
  const std::vector<char> bytes = pattern(sizeof(T));
  auto sample = std::make_unique<T>();
  std::memcpy(static_cast<void*>(sample.get()), bytes.data(), sizeof(T));

  // CDR bytes -> sample.
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  payload.data[0] = 0;
  payload.data[1] = 1;  // CDR_LE, the host's order
  payload.data[2] = payload.data[3] = 0;
  std::memcpy(payload.data + 4, bytes.data(), sizeof(T));
  payload.length = static_cast<std::uint32_t>(4 + sizeof(T));
  ASSERT_TRUE(type.deserialize(&payload, sample.get())) << name;
  EXPECT_EQ(std::memcmp(static_cast<const void*>(sample.get()), bytes.data(), sizeof(T)), 0)
      << name << ": a field's CDR offset is not its offset in memory";

  // sample -> CDR bytes (alignment gaps are skipped, not written: the buffer holds the
  // pattern there too).
  std::memcpy(payload.data + 4, bytes.data(), sizeof(T));
  ASSERT_TRUE(type.serialize(sample.get(), &payload)) << name;
  EXPECT_EQ(payload.length, 4 + sizeof(T)) << name << ": serialized to another size";
  EXPECT_EQ(std::memcmp(payload.data + 4, bytes.data(), sizeof(T)), 0)
      << name << ": the serialized bytes are not the sample's memory";
}

}  // namespace

// The struct names of idl/tweezers.idl, so the list below cannot miss a new type.
std::set<std::string> idl_structs() {
  std::ifstream in(tweezers::test::source_path("idl/tweezers.idl"));
  std::set<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first, name;
    if (words >> first >> name && first == "struct") names.insert(name);
  }
  return names;
}

TEST(PlainTypes, CdrLayoutIsTheMemoryLayout) {
  std::set<std::string> seen;
  int plain = 0;
  expect_cdr_is_memory<msgs::TracePubSubType>("Trace", seen, plain);
  expect_cdr_is_memory<msgs::FramePubSubType>("Frame", seen, plain);
  expect_cdr_is_memory<msgs::ImagePointPubSubType>("ImagePoint", seen, plain);
  expect_cdr_is_memory<msgs::FeaturesPubSubType>("Features", seen, plain);
  expect_cdr_is_memory<msgs::JointStatePubSubType>("JointState", seen, plain);
  expect_cdr_is_memory<msgs::JointCommandPubSubType>("JointCommand", seen, plain);
  expect_cdr_is_memory<msgs::ServoStatusPubSubType>("ServoStatus", seen, plain);
  expect_cdr_is_memory<msgs::Vec3PubSubType>("Vec3", seen, plain);
  expect_cdr_is_memory<msgs::GroundTruthPubSubType>("GroundTruth", seen, plain);
  expect_cdr_is_memory<msgs::TopicHealthPubSubType>("TopicHealth", seen, plain);
  expect_cdr_is_memory<msgs::CounterPubSubType>("Counter", seen, plain);
  expect_cdr_is_memory<msgs::DiagnosticsPubSubType>("Diagnostics", seen, plain);
  expect_cdr_is_memory<msgs::TrialControlPubSubType>("TrialControl", seen, plain);
  expect_cdr_is_memory<msgs::EStopPubSubType>("EStop", seen, plain);
  // The hot path's four and what they hold (Trace, ImagePoint), and Vec3, are plain.
  EXPECT_GE(plain, 7);
  const std::set<std::string> idl = idl_structs();
  ASSERT_FALSE(idl.empty()) << "idl/tweezers.idl not found under TWEEZERS_SOURCE_DIR";
  EXPECT_EQ(seen, idl) << "a type of idl/tweezers.idl is missing here";
}
