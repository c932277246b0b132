#pragma once
// Writes an MCAP file (mcap.dev specification, major version 0) as it goes:
//
//   magic, Header, [Schema, Channel]..., [Chunk, MessageIndex...]..., DataEnd,
//   summary (Schemas, Channels, Statistics, ChunkIndexes), SummaryOffsets, Footer, magic
//
// Schemas and channels go into the data section when added, before any message that
// uses them; messages are batched into chunks (compressed with zstd or lz4, each with
// the CRC-32 of its uncompressed records), each followed by one MessageIndex per channel
// in it. A chunk is written to the file with one writev() when it closes, so a process
// killed mid-run leaves every closed chunk on disk whole: the file then lacks DataEnd and
// the summary, which McapReader tolerates (mcap_reader.hpp). close() writes the rest: the
// data section's CRC in DataEnd, the summary and its CRC in the Footer.
//
// Not thread-safe: one thread writes (the recorder's writer thread).
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "services/record/compression.hpp"

namespace tweezers::record {

struct WriterOptions {
  Compression compression = Compression::kLz4;
  int zstd_level = 1;
  // A chunk closes once its uncompressed records reach this size (a larger message gets
  // a chunk of its own).
  std::size_t chunk_size = 8u << 20;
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
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
             std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  // Closes the open chunk now (a slow topic's messages reach the disk without waiting for
  // the chunk to fill). No-op when it is empty.
  void flush_chunk();
  // True while the open chunk holds messages not yet on disk.
  bool chunk_open() const noexcept { return chunk_messages_ > 0; }

  // Finishes the file. Throws McapError on a write failure.
  void close();
  const WriterStats& stats() const noexcept { return stats_; }

 private:
  void write_out(const void* data, std::size_t n);
  void write_chunk_out(const std::uint8_t* head, std::size_t head_n, const std::uint8_t* body,
                       std::size_t body_n, const std::uint8_t* tail, std::size_t tail_n);
  void append_data_record(const std::vector<std::uint8_t>& rec);
  void write_summary();

  std::string path_;
  WriterOptions options_;
  int fd_ = -1;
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
  std::vector<std::uint8_t> chunk_;
  std::vector<std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_;  // per channel
  std::uint64_t chunk_start_ = 0;
  std::uint64_t chunk_end_ = 0;
  std::uint64_t chunk_messages_ = 0;
  std::vector<std::uint8_t> head_;
  std::vector<std::uint8_t> tail_;
  bool body_crc_known_ = false;  // the chunk body written is its uncompressed records
  std::uint32_t body_crc_ = 0;
};

}  // namespace tweezers::record
