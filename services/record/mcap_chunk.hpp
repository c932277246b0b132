#pragma once
// The records of the open chunk, kept so that a frame's payload is never copied again
// once it is in its queue slot: record headers and small payloads are copied into one
// inline buffer, a large payload is borrowed (its pointer kept, with the caller's pin)
// until the chunk is written. gather() gives the records in order as iovecs into the
// inline buffer and the borrowed payloads, for one writev straight from the slots.
// Compressed chunks need their records contiguous: the writer then appends every
// payload inline (contiguous() is then the whole chunk).
//
// Buffers are reserved once and keep their capacity across clear(): appending allocates
// nothing once they have grown to the largest chunk.
#include <sys/uio.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tweezers::record {

struct MessageHeader {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
};

class ChunkRecords {
 public:
  void reserve(std::size_t inline_bytes, std::size_t borrowed);

  // Appends a Message record, its payload copied; returns the record's offset in the
  // chunk's records.
  std::size_t append(const MessageHeader& h, const std::uint8_t* data, std::size_t size);
  // Appends a Message record whose payload stays at data (valid until clear()); pin is
  // handed back by for_each_pin().
  std::size_t append_borrowed(const MessageHeader& h, const std::uint8_t* data, std::size_t size,
                              const void* pin);

  // The records' size: inline and borrowed bytes.
  std::size_t size() const noexcept { return inline_.size() + borrowed_bytes_; }
  bool empty() const noexcept { return size() == 0; }
  std::size_t borrowed() const noexcept { return borrowed_.size(); }
  // The records in one piece, or nullptr when some payload is borrowed.
  const std::uint8_t* contiguous() const noexcept {
    return borrowed_.empty() ? inline_.data() : nullptr;
  }
  // CRC-32 of the records in order.
  std::uint32_t crc() const noexcept;
  // Appends the records' iovecs, in order, to out.
  void gather(std::vector<iovec>& out) const;
  template <class F>
  void for_each_pin(F&& f) const {
    for (const Borrowed& b : borrowed_) f(b.pin);
  }
  void clear() noexcept;

 private:
  struct Borrowed {
    std::size_t inline_end;  // inline bytes before the payload (its record header's end)
    const std::uint8_t* data;
    std::size_t size;
    const void* pin;
  };
  std::size_t put_header(const MessageHeader& h, std::size_t size);

  std::vector<std::uint8_t> inline_;
  std::vector<Borrowed> borrowed_;
  std::size_t borrowed_bytes_ = 0;
};

}  // namespace tweezers::record
