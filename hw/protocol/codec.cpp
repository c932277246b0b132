#include "hw/protocol/codec.hpp"

#include <bit>
#include <cmath>

#include "hw/protocol/crc32c.hpp"

namespace tweezers::hw::protocol {
namespace {

// Byte-wise little-endian access, so the wire format does not depend on the host's
// byte order or on alignment.
class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  void u8(std::uint8_t v) noexcept { out_[pos_++] = v; }
  void u16(std::uint16_t v) noexcept { put(v, 2); }
  void u32(std::uint32_t v) noexcept { put(v, 4); }
  void u64(std::uint64_t v) noexcept { put(v, 8); }
  void f64(double v) noexcept { put(std::bit_cast<std::uint64_t>(v), 8); }
  void zeros(std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) u8(0);
  }
  std::size_t pos() const noexcept { return pos_; }

 private:
  void put(std::uint64_t v, int bytes) noexcept {
    for (int i = 0; i < bytes; ++i) out_[pos_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in, std::size_t pos = 0) : in_(in), pos_(pos) {}
  std::uint8_t u8() noexcept { return in_[pos_++]; }
  std::uint16_t u16() noexcept { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() noexcept { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() noexcept { return get(8); }
  double f64() noexcept { return std::bit_cast<double>(get(8)); }
  // True when the next n bytes are all zero (reserved fields).
  bool zeros(std::size_t n) noexcept {
    bool all = true;
    for (std::size_t i = 0; i < n; ++i) all = all && u8() == 0;
    return all;
  }

 private:
  std::uint64_t get(int bytes) noexcept {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(in_[pos_++]) << (8 * i);
    return v;
  }
  std::span<const std::uint8_t> in_;
  std::size_t pos_;
};

struct Header {
  MessageType type;
  std::uint8_t count;
  std::uint8_t flags;
  std::uint32_t seq;
  std::uint32_t model_hash;
  std::uint64_t stamp_ns;
};

bool mode_ok(std::uint8_t m) noexcept {
  return m <= static_cast<std::uint8_t>(ControlMode::kPosition);
}

void write_header(Writer& w, const Header& h, std::size_t size) noexcept {
  w.u16(kMagic);
  w.u8(kVersion);
  w.u8(static_cast<std::uint8_t>(h.type));
  w.u16(static_cast<std::uint16_t>(size));
  w.u8(h.count);
  w.u8(h.flags);
  w.u32(h.seq);
  w.u32(h.model_hash);
  w.u64(h.stamp_ns);
}

std::size_t finish(std::span<std::uint8_t> out, Writer& w) noexcept {
  const std::uint32_t crc = crc32c(out.first(w.pos()));
  w.u32(crc);
  return w.pos();
}

// Steps 1-7 of PROTOCOL.md's validation order, shared by both directions.
DecodeError check_frame(std::span<const std::uint8_t> in, MessageType expected, std::size_t fixed,
                        std::size_t per_joint, Header& h) noexcept {
  if (in.size() < kHeaderSize + kCrcSize) return DecodeError::kTruncated;
  Reader r(in);
  if (r.u16() != kMagic) return DecodeError::kBadMagic;
  if (r.u8() != kVersion) return DecodeError::kBadVersion;
  if (r.u8() != static_cast<std::uint8_t>(expected)) return DecodeError::kBadType;
  const std::size_t length = r.u16();
  if (in.size() < length) return DecodeError::kTruncated;
  if (in.size() > length) return DecodeError::kBadLength;
  const std::size_t body = length - kCrcSize;
  Reader crc_reader(in, body);
  if (crc_reader.u32() != crc32c(in.first(body))) return DecodeError::kBadCrc;
  h.type = expected;
  h.count = r.u8();
  h.flags = r.u8();
  h.seq = r.u32();
  h.model_hash = r.u32();
  h.stamp_ns = r.u64();
  if (h.count < 1 || h.count > kMaxJoints) return DecodeError::kBadCount;
  if (length != fixed + per_joint * h.count) return DecodeError::kBadLength;
  return DecodeError::kOk;
}

bool all_finite(std::span<const double> values) noexcept {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

std::string_view to_string(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::kOk:
      return "ok";
    case DecodeError::kTruncated:
      return "truncated";
    case DecodeError::kBadMagic:
      return "bad_magic";
    case DecodeError::kBadVersion:
      return "bad_version";
    case DecodeError::kBadType:
      return "bad_type";
    case DecodeError::kBadLength:
      return "bad_length";
    case DecodeError::kBadCrc:
      return "bad_crc";
    case DecodeError::kBadCount:
      return "bad_count";
    case DecodeError::kBadField:
      return "bad_field";
    case DecodeError::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

std::size_t encode(const CommandDatagram& msg, std::span<std::uint8_t> out) noexcept {
  const std::size_t size = command_size(msg.count);
  if (msg.count < 1 || msg.count > kMaxJoints || out.size() < size ||
      !mode_ok(static_cast<std::uint8_t>(msg.mode)) || (msg.flags & ~kCommandFlagsMask) != 0) {
    return 0;
  }
  Writer w(out);
  write_header(w,
               {MessageType::kCommand, msg.count, msg.flags, msg.seq, msg.model_hash, msg.stamp_ns},
               size);
  w.u8(static_cast<std::uint8_t>(msg.mode));
  w.zeros(7);
  w.f64(msg.grip_force);
  for (std::size_t i = 0; i < msg.count; ++i) {
    w.f64(msg.q_d[i]);
    w.f64(msg.qdot_d[i]);
  }
  return finish(out, w);
}

std::size_t encode(const StateDatagram& msg, std::span<std::uint8_t> out) noexcept {
  const std::size_t size = state_size(msg.count);
  if (msg.count < 1 || msg.count > kMaxJoints || out.size() < size ||
      !mode_ok(static_cast<std::uint8_t>(msg.mode)) || (msg.status & ~kStatusMask) != 0) {
    return 0;
  }
  Writer w(out);
  write_header(w, {MessageType::kState, msg.count, 0, msg.seq, msg.model_hash, msg.stamp_ns}, size);
  w.u8(static_cast<std::uint8_t>(msg.mode));
  w.u8(msg.status);
  w.u16(0);
  w.u32(msg.echo_seq);
  w.u64(msg.echo_stamp_ns);
  w.f64(msg.grip_opening);
  w.f64(msg.grip_force);
  for (std::size_t i = 0; i < msg.count; ++i) {
    w.f64(msg.q[i]);
    w.f64(msg.qdot[i]);
    w.f64(msg.effort[i]);
  }
  return finish(out, w);
}

DecodeError decode(std::span<const std::uint8_t> in, CommandDatagram& out) noexcept {
  Header h{};
  const DecodeError e = check_frame(in, MessageType::kCommand, kCommandFixedSize, 16, h);
  if (e != DecodeError::kOk) return e;
  if ((h.flags & ~kCommandFlagsMask) != 0) return DecodeError::kBadField;
  Reader r(in, kHeaderSize);
  const std::uint8_t mode = r.u8();
  if (!mode_ok(mode) || !r.zeros(7)) return DecodeError::kBadField;
  out.seq = h.seq;
  out.model_hash = h.model_hash;
  out.stamp_ns = h.stamp_ns;
  out.flags = h.flags;
  out.count = h.count;
  out.mode = static_cast<ControlMode>(mode);
  out.grip_force = r.f64();
  for (std::size_t i = 0; i < h.count; ++i) {
    out.q_d[i] = r.f64();
    out.qdot_d[i] = r.f64();
  }
  for (std::size_t i = h.count; i < kMaxJoints; ++i) out.q_d[i] = out.qdot_d[i] = 0.0;
  if (!std::isfinite(out.grip_force) || !all_finite(std::span(out.q_d).first(h.count)) ||
      !all_finite(std::span(out.qdot_d).first(h.count))) {
    return DecodeError::kNonFinite;
  }
  return DecodeError::kOk;
}

DecodeError decode(std::span<const std::uint8_t> in, StateDatagram& out) noexcept {
  Header h{};
  const DecodeError e = check_frame(in, MessageType::kState, kStateFixedSize, 24, h);
  if (e != DecodeError::kOk) return e;
  if (h.flags != 0) return DecodeError::kBadField;
  Reader r(in, kHeaderSize);
  const std::uint8_t mode = r.u8();
  const std::uint8_t status = r.u8();
  if (!mode_ok(mode) || (status & ~kStatusMask) != 0 || !r.zeros(2)) {
    return DecodeError::kBadField;
  }
  out.seq = h.seq;
  out.model_hash = h.model_hash;
  out.stamp_ns = h.stamp_ns;
  out.count = h.count;
  out.mode = static_cast<ControlMode>(mode);
  out.status = status;
  out.echo_seq = r.u32();
  out.echo_stamp_ns = r.u64();
  out.grip_opening = r.f64();
  out.grip_force = r.f64();
  for (std::size_t i = 0; i < h.count; ++i) {
    out.q[i] = r.f64();
    out.qdot[i] = r.f64();
    out.effort[i] = r.f64();
  }
  for (std::size_t i = h.count; i < kMaxJoints; ++i) out.q[i] = out.qdot[i] = out.effort[i] = 0.0;
  const auto n = h.count;
  if (!std::isfinite(out.grip_opening) || !std::isfinite(out.grip_force) ||
      !all_finite(std::span(out.q).first(n)) || !all_finite(std::span(out.qdot).first(n)) ||
      !all_finite(std::span(out.effort).first(n))) {
    return DecodeError::kNonFinite;
  }
  return DecodeError::kOk;
}

}  // namespace tweezers::hw::protocol
