#include "services/record/mcap_chunk.hpp"

#include "services/record/mcap_bytes.hpp"

namespace tweezers::record {

void ChunkRecords::reserve(std::size_t inline_bytes, std::size_t borrowed) {
  inline_.reserve(inline_bytes);
  borrowed_.reserve(borrowed);
}

std::size_t ChunkRecords::put_header(const MessageHeader& h, std::size_t size) {
  const std::size_t at = this->size();
  ByteWriter w(inline_);
  w.u8(static_cast<std::uint8_t>(Op::kMessage));
  w.u64(2 + 4 + 8 + 8 + size);
  w.u16(h.channel);
  w.u32(h.sequence);
  w.u64(h.log_time);
  w.u64(h.publish_time);
  return at;
}

std::size_t ChunkRecords::append(const MessageHeader& h, const std::uint8_t* data,
                                 std::size_t size) {
  const std::size_t at = put_header(h, size);
  ByteWriter(inline_).bytes(data, size);
  return at;
}

std::size_t ChunkRecords::append_borrowed(const MessageHeader& h, const std::uint8_t* data,
                                          std::size_t size, const void* pin) {
  const std::size_t at = put_header(h, size);
  borrowed_.push_back({inline_.size(), data, size, pin});
  borrowed_bytes_ += size;
  return at;
}

std::uint32_t ChunkRecords::crc() const noexcept {
  std::uint32_t c = 0;
  std::size_t from = 0;
  for (const Borrowed& b : borrowed_) {
    c = crc32_update(c, inline_.data() + from, b.inline_end - from);
    c = crc32_update(c, b.data, b.size);
    from = b.inline_end;
  }
  return crc32_update(c, inline_.data() + from, inline_.size() - from);
}

void ChunkRecords::gather(std::vector<iovec>& out) const {
  // iovec's base is not const: writev only reads through it.
  auto* base = const_cast<std::uint8_t*>(inline_.data());
  std::size_t from = 0;
  for (const Borrowed& b : borrowed_) {
    if (b.inline_end > from) out.push_back({base + from, b.inline_end - from});
    out.push_back({const_cast<std::uint8_t*>(b.data), b.size});
    from = b.inline_end;
  }
  if (inline_.size() > from) out.push_back({base + from, inline_.size() - from});
}

void ChunkRecords::clear() noexcept {
  inline_.clear();
  borrowed_.clear();
  borrowed_bytes_ = 0;
}

}  // namespace tweezers::record
