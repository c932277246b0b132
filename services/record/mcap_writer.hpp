#pragma once
// Writes an MCAP file (mcap.dev specification, major version 0) as it goes:
//
//   magic, Header, [Schema, Channel]..., [Chunk, MessageIndex...]..., DataEnd,
//   summary (Schemas, Channels, Statistics, ChunkIndexes), SummaryOffsets, Footer, magic
//
// Schemas and channels go into the data section when added, before any message that
// uses them; messages are batched into chunks (compressed with zstd or lz4, or not),
// each followed by one MessageIndex per channel in it. A chunk is written to the file
// with one writev() when it closes, straight from the caller's buffers for payloads
// given by write_borrowed() into an uncompressed chunk (mcap_chunk.hpp), so a process
// killed mid-run leaves every closed chunk on disk whole: the file then lacks DataEnd and
// the summary, which McapReader tolerates (mcap_reader.hpp). close() writes the rest: the
// data section's CRC in DataEnd, the summary and its CRC in the Footer.
//
// The chunk and data section CRC-32s are optional in MCAP (0: not computed) and cost a
// pass over every byte, more than the rest of the write path at 655 MB/s: they are
// computed only with WriterOptions::crc. The summary's CRC (a few KB) always is.
//
// Not thread-safe: one thread writes (the recorder's writer thread).
#include <sys/uio.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "services/record/compression.hpp"
#include "services/record/file_out.hpp"
#include "services/record/mcap_chunk.hpp"

namespace tweezers::record {

struct WriterOptions {
  Compression compression = Compression::kLz4;
  int zstd_level = 1;
  // A chunk closes once its uncompressed records reach this size (a larger message gets
  // a chunk of its own).
  std::size_t chunk_size = 8u << 20;
  // The chunk and data section CRCs (0 in the file without).
  bool crc = false;
  // Through the page cache, or O_DIRECT (file_out.hpp; buffered where refused).
  FileIo io = FileIo::kBuffered;
  // A chunk also closes once it borrows this many payloads (the caller's slots they pin).
  std::size_t max_borrowed = 16;
  std::string profile;  // Header.profile: "" (no well-known profile fits DDS CDR + IDL)
  std::string library = "tweezers-record";
};

struct WriterStats {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t bytes = 0;               // file size so far
  std::uint64_t uncompressed_bytes = 0;  // chunk records before compression
};

class McapWriter {
 public:
  // Creates (truncates) path and writes the magic and the Header. Throws McapError naming
  // the path when it cannot.
  McapWriter(const std::string& path, WriterOptions options);
  ~McapWriter();  // close() if not closed; errors are swallowed there
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids start at 1 (0 means "no schema").
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Copies the payload into the open chunk.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
             std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  // Takes the payload without copying it when chunks are uncompressed: data must stay
  // valid until the writer hands pin to the release function (set_release), once the
  // chunk holding it is written or has failed to be. Compressed, it is copied and pin
  // released at once. pin is released on every path, a throw included.
  using ReleaseFn = void (*)(void* context, const void* pin) noexcept;
  void set_release(ReleaseFn fn, void* context) noexcept {
    release_ = fn;
    release_context_ = context;
  }
  void write_borrowed(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                      std::uint64_t publish_time, const std::uint8_t* data, std::size_t size,
                      const void* pin);
  // Closes the open chunk now (a slow topic's messages reach the disk without waiting for
  // the chunk to fill). No-op when it is empty.
  void flush_chunk();
  // True while the open chunk holds messages not yet on disk.
  bool chunk_open() const noexcept { return chunk_messages_ > 0; }
  bool computes_crc() const noexcept { return options_.crc; }
  // Payloads the open chunk borrows (their slots are in use until it is written).
  std::size_t borrowed() const noexcept { return chunk_.borrowed(); }

  // Finishes the file. Throws McapError on a write failure.
  void close();
  const WriterStats& stats() const noexcept { return stats_; }
  // How the file is written, and why not directly when that was asked for.
  FileIo io() const noexcept { return out_.mode(); }
  const std::string& io_fallback() const noexcept { return out_.fallback_reason(); }

 private:
  void write_out(const void* data, std::size_t n);
  void writev_all(iovec* iov, std::size_t count);
  void check_channel(std::uint16_t channel_id) const;
  // Opens room for a message of size (closing the chunk if it would overflow), and
  // notes its time and channel once appended at offset.
  void make_room(std::size_t size);
  void account(std::uint16_t channel_id, std::uint64_t log_time, std::size_t offset);
  void write_chunk(const std::uint8_t* compressed, std::size_t compressed_n, std::uint32_t crc);
  void add_chunk_index(std::uint64_t chunk_offset, std::uint64_t chunk_length, std::uint64_t body_n,
                       const char* compression);
  void release_pins() noexcept;
  void append_data_record(const std::vector<std::uint8_t>& rec);
  void write_summary();

  std::string path_;
  WriterOptions options_;
  FileOut out_;
  bool closed_ = false;
  std::uint64_t pos_ = 0;
  std::uint32_t data_crc_ = 0;
  Compressor compressor_;
  WriterStats stats_;

  std::vector<std::vector<std::uint8_t>> schemas_;   // Schema records, for the summary
  std::vector<std::vector<std::uint8_t>> channels_;  // Channel records, for the summary
  std::vector<std::uint64_t> channel_counts_;        // index = channel id
  std::vector<std::uint8_t> chunk_index_;            // ChunkIndex records
  std::uint64_t start_time_ = 0;
  std::uint64_t end_time_ = 0;

  // The open chunk.
  ChunkRecords chunk_;
  std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_;  // per channel
  std::uint64_t chunk_start_ = 0;
  std::uint64_t chunk_end_ = 0;
  std::uint64_t chunk_messages_ = 0;
  std::vector<std::uint8_t> head_;
  std::vector<std::uint8_t> tail_;
  std::vector<iovec> iov_;
  std::vector<std::pair<std::uint16_t, std::uint64_t>> index_offsets_;
  ReleaseFn release_ = nullptr;
  void* release_context_ = nullptr;
};

}  // namespace tweezers::record
