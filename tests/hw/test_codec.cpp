// Codec round trips, the PROTOCOL.md test vector, and every rejection reason.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "hw/protocol/codec.hpp"
#include "hw/protocol/crc32c.hpp"

namespace p = tweezers::hw::protocol;

namespace {

p::CommandDatagram sample_command(std::uint8_t count) {
  p::CommandDatagram c;
  c.seq = 0xDEADBEEF;
  c.model_hash = 0x12345678;
  c.stamp_ns = 0x0102030405060708ULL;
  c.flags = p::kFlagClose;
  c.count = count;
  c.mode = p::ControlMode::kPosition;
  c.grip_force = 1.25;
  for (std::size_t i = 0; i < count; ++i) {
    c.q_d[i] = 0.1 * static_cast<double>(i) - 0.3;
    c.qdot_d[i] = -2.5 + static_cast<double>(i);
  }
  return c;
}

p::StateDatagram sample_state(std::uint8_t count) {
  p::StateDatagram s;
  s.seq = 42;
  s.model_hash = 0xCAFEF00D;
  s.stamp_ns = 123456789;
  s.count = count;
  s.mode = p::ControlMode::kVelocity;
  s.status = p::kStatusAtLimit;
  s.echo_seq = 41;
  s.echo_stamp_ns = 99;
  s.grip_opening = 0.015;
  s.grip_force = 0.3;
  for (std::size_t i = 0; i < count; ++i) {
    s.q[i] = 0.01 * static_cast<double>(i);
    s.qdot[i] = -0.5 * static_cast<double>(i);
    s.effort[i] = 3.0 + static_cast<double>(i);
  }
  return s;
}

// A datagram in a fixed buffer (with room to append), so tests edit bytes in place.
struct Bytes {
  std::array<std::uint8_t, p::kMaxDatagramSize + 8> data{};
  std::size_t size = 0;
  std::uint8_t& operator[](std::size_t i) { return data[i]; }
  void push_back(std::uint8_t b) { data[size++] = b; }
  std::span<const std::uint8_t> span() const { return {data.data(), size}; }
  std::vector<std::uint8_t> vec() const {
    return {data.begin(), data.begin() + static_cast<long>(size)};
  }
};

template <class Msg>
Bytes encoded(const Msg& m) {
  Bytes b;
  b.size = p::encode(m, std::span(b.data).first(p::kMaxDatagramSize));
  return b;
}

// Rewrites the CRC after a test edits a field, so the decoder gets past the CRC check
// and the edit itself is what it must catch.
void fix_crc(Bytes& buf) {
  const std::size_t body = buf.size - 4;
  const std::uint32_t crc = p::crc32c(buf.span().first(body));
  for (int i = 0; i < 4; ++i)
    buf[body + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
}

p::DecodeError decode_cmd(std::span<const std::uint8_t> buf) {
  p::CommandDatagram out;
  return p::decode(buf, out);
}
p::DecodeError decode_cmd(const Bytes& buf) {
  return decode_cmd(buf.span());
}

}  // namespace

TEST(Crc32c, CheckValue) {
  const std::array<std::uint8_t, 9> text{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(p::crc32c(text), 0xE3069283U);
  EXPECT_EQ(p::crc32c({}), 0U);
}

TEST(Codec, CommandRoundTripEveryCount) {
  for (std::uint8_t n = 1; n <= p::kMaxJoints; ++n) {
    const p::CommandDatagram in = sample_command(n);
    const auto buf = encoded(in);
    ASSERT_EQ(buf.size, p::command_size(n));
    p::CommandDatagram out;
    ASSERT_EQ(p::decode(buf.span(), out), p::DecodeError::kOk) << "count " << int{n};
    EXPECT_EQ(out.seq, in.seq);
    EXPECT_EQ(out.model_hash, in.model_hash);
    EXPECT_EQ(out.stamp_ns, in.stamp_ns);
    EXPECT_EQ(out.flags, in.flags);
    EXPECT_EQ(out.count, n);
    EXPECT_EQ(out.mode, in.mode);
    EXPECT_EQ(out.grip_force, in.grip_force);
    EXPECT_EQ(out.q_d, in.q_d);
    EXPECT_EQ(out.qdot_d, in.qdot_d);
  }
}

TEST(Codec, StateRoundTripEveryCount) {
  for (std::uint8_t n = 1; n <= p::kMaxJoints; ++n) {
    const p::StateDatagram in = sample_state(n);
    const auto buf = encoded(in);
    ASSERT_EQ(buf.size, p::state_size(n));
    p::StateDatagram out;
    ASSERT_EQ(p::decode(buf.span(), out), p::DecodeError::kOk) << "count " << int{n};
    EXPECT_EQ(out.seq, in.seq);
    EXPECT_EQ(out.model_hash, in.model_hash);
    EXPECT_EQ(out.stamp_ns, in.stamp_ns);
    EXPECT_EQ(out.mode, in.mode);
    EXPECT_EQ(out.status, in.status);
    EXPECT_EQ(out.echo_seq, in.echo_seq);
    EXPECT_EQ(out.echo_stamp_ns, in.echo_stamp_ns);
    EXPECT_EQ(out.grip_opening, in.grip_opening);
    EXPECT_EQ(out.grip_force, in.grip_force);
    EXPECT_EQ(out.q, in.q);
    EXPECT_EQ(out.qdot, in.qdot);
    EXPECT_EQ(out.effort, in.effort);
  }
}

TEST(Codec, ProtocolDocTestVector) {
  p::CommandDatagram c;
  c.seq = 7;
  c.model_hash = 0x01020304;
  c.stamp_ns = 1000;
  c.flags = p::kFlagClose;
  c.count = 1;
  c.mode = p::ControlMode::kVelocity;
  c.grip_force = 0.5;
  c.q_d[0] = 0.25;
  c.qdot_d[0] = -1.0;
  const std::vector<std::uint8_t> expected{
      0x54, 0x5a, 0x01, 0x01, 0x3c, 0x00, 0x01, 0x01, 0x07, 0x00, 0x00, 0x00, 0x04, 0x03, 0x02,
      0x01, 0xe8, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xe0, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0xd0, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf0, 0xbf, 0xb1, 0xaf, 0xf2, 0x5a};
  EXPECT_EQ(encoded(c).vec(), expected);
}

TEST(Codec, EncodeRefusesWhatCannotBeSent) {
  std::array<std::uint8_t, p::kMaxDatagramSize> buf{};
  p::CommandDatagram c = sample_command(4);
  c.count = 0;
  EXPECT_EQ(p::encode(c, buf), 0U);
  c.count = 17;
  EXPECT_EQ(p::encode(c, buf), 0U);
  c = sample_command(4);
  c.flags = 0x80;
  EXPECT_EQ(p::encode(c, buf), 0U);
  c = sample_command(4);
  EXPECT_EQ(p::encode(c, std::span(buf).first(p::command_size(4) - 1)), 0U);
  EXPECT_EQ(p::encode(c, std::span(buf).first(p::command_size(4))), p::command_size(4));
}

TEST(Codec, EveryTruncationIsRejected) {
  const auto full = encoded(sample_command(11));
  for (std::size_t n = 0; n < full.size; ++n) {
    const p::DecodeError e = decode_cmd(full.span().first(n));
    EXPECT_EQ(e, p::DecodeError::kTruncated) << "length " << n;
  }
}

TEST(Codec, EverySingleBitFlipIsRejected) {
  const auto full = encoded(sample_state(11));
  for (std::size_t bit = 0; bit < full.size * 8; ++bit) {
    auto bad = full;
    bad[bit / 8] ^= static_cast<std::uint8_t>(1U << (bit % 8));
    p::StateDatagram out;
    EXPECT_NE(p::decode(bad.span(), out), p::DecodeError::kOk) << "bit " << bit;
  }
}

TEST(Codec, BadMagicVersionTypeLengthCrc) {
  const auto good = encoded(sample_command(11));
  auto bad = good;
  bad[0] = 0x00;
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadMagic);

  bad = good;
  bad[2] = 2;
  fix_crc(bad);
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadVersion);

  // A state where a command is expected.
  EXPECT_EQ(decode_cmd(encoded(sample_state(11))), p::DecodeError::kBadType);

  bad = good;
  bad.push_back(0);  // one byte more than the length field says
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadLength);

  bad = good;
  bad[40] ^= 0x01;
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadCrc);
}

TEST(Codec, LengthInconsistentWithCount) {
  auto bad = encoded(sample_command(11));
  bad[6] = 10;  // count says 10 joints, the datagram carries 11
  fix_crc(bad);
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadLength);
}

TEST(Codec, BadCount) {
  for (std::uint8_t count : {std::uint8_t{0}, std::uint8_t{17}, std::uint8_t{255}}) {
    auto bad = encoded(sample_command(11));
    bad[6] = count;
    fix_crc(bad);
    EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadCount) << int{count};
  }
}

TEST(Codec, BadFields) {
  const auto good = encoded(sample_command(3));
  auto bad = good;
  bad[24] = 3;  // unknown mode
  fix_crc(bad);
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadField);
  bad = good;
  bad[27] = 1;  // reserved
  fix_crc(bad);
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadField);
  bad = good;
  bad[7] = 0x04;  // unknown flag
  fix_crc(bad);
  EXPECT_EQ(decode_cmd(bad), p::DecodeError::kBadField);

  auto state = encoded(sample_state(3));
  state[25] = 0x80;  // unknown status bit
  fix_crc(state);
  p::StateDatagram out;
  EXPECT_EQ(p::decode(state.span(), out), p::DecodeError::kBadField);
}

TEST(Codec, NonFiniteValuesAreRejected) {
  for (double v :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    p::CommandDatagram c = sample_command(5);
    c.qdot_d[4] = v;
    EXPECT_EQ(decode_cmd(encoded(c)), p::DecodeError::kNonFinite);
    c = sample_command(5);
    c.grip_force = v;
    EXPECT_EQ(decode_cmd(encoded(c)), p::DecodeError::kNonFinite);
    p::StateDatagram s = sample_state(5);
    s.effort[0] = v;
    p::StateDatagram out;
    EXPECT_EQ(p::decode(encoded(s).span(), out), p::DecodeError::kNonFinite);
  }
}

TEST(Codec, GarbageIsRejected) {
  std::uint32_t x = 12345;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> junk(static_cast<std::size_t>(trial % 400));
    for (auto& b : junk) {
      x = x * 1664525U + 1013904223U;
      b = static_cast<std::uint8_t>(x >> 24);
    }
    EXPECT_NE(decode_cmd(junk), p::DecodeError::kOk);
  }
}
