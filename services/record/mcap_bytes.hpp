#pragma once
// Little-endian encoding of MCAP's primitive types (mcap.dev spec, "Serialization"):
// integers little-endian, String = uint32 length + UTF-8, Bytes with a uint32 or uint64
// length prefix, Map/Array = uint32 byte length + entries. ByteReader refuses to read
// past its end (a truncated record) by throwing McapError, never by reading on.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tweezers::record {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Opcodes of the records (spec "Records").
enum class Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': the file's first and last eight bytes.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
// Opcode (1) + content length (8).
inline constexpr std::size_t kRecordPrefix = 9;

// Appends to a byte vector. The vector keeps its capacity across clear(), so a reused
// buffer stops allocating once it has grown to the largest record.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), p, p + n);
  }
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  // Starts a record: opcode and a length placeholder; end_record fills the length.
  std::size_t begin_record(Op op) {
    u8(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at) { patch_u64(at, out_.size() - at - 8); }
  // Starts a uint32-length-prefixed Map or Array; end_u32_block fills the length.
  std::size_t begin_u32_block() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_u32_block(std::size_t at) {
    const auto n = static_cast<std::uint32_t>(out_.size() - at - 4);
    for (int i = 0; i < 4; ++i) out_[at + static_cast<std::size_t>(i)] = (n >> (8 * i)) & 0xFF;
  }
  void patch_u64(std::size_t at, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_[at + static_cast<std::size_t>(i)] = (v >> (8 * i)) & 0xFF;
  }
  std::size_t size() const { return out_.size(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

// Reads fields of one record's content; what names the record in errors.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, const char* what)
      : p_(data), n_(size), what_(what) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str() {
    const std::uint32_t len = u32();
    need(len);
    std::string s(reinterpret_cast<const char*>(p_ + at_), len);
    at_ += len;
    return s;
  }
  // A view of the next n bytes (they stay in the caller's buffer).
  const std::uint8_t* take(std::size_t n) {
    need(n);
    const std::uint8_t* p = p_ + at_;
    at_ += n;
    return p;
  }
  std::size_t remaining() const { return n_ - at_; }
  std::size_t offset() const { return at_; }

 private:
  void need(std::size_t n) const {
    if (n > n_ - at_) {
      throw McapError(std::string(what_) + " record is shorter than its fields (needs " +
                      std::to_string(n) + " more bytes at offset " + std::to_string(at_) +
                      ", has " + std::to_string(n_ - at_) + ")");
    }
  }
  std::uint64_t le(int n) {
    need(static_cast<std::size_t>(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i)
      v |= static_cast<std::uint64_t>(p_[at_ + static_cast<std::size_t>(i)]) << (8 * i);
    at_ += static_cast<std::size_t>(n);
    return v;
  }
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t at_ = 0;
  const char* what_;
};

// CRC-32 (IEEE 802.3, zlib's), which MCAP uses for chunks, the data section and the
// summary. crc is the value so far (0 to start).
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n) noexcept;
// The CRC of A followed by B, from crc(A), crc(B) and B's length (zlib's crc32_combine).
std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::size_t len_b) noexcept;

}  // namespace tweezers::record
