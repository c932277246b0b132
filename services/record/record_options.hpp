#pragma once
// tweezers-record's command line, validated once into plain data (no DDS).
#include <cstdint>
#include <string>
#include <vector>

#include "services/record/compression.hpp"

namespace tweezers::record {

struct RecordOptions {
  std::string out;
  std::vector<std::string> topics;  // the catalog's names; all when not given
  double duration_s = 0.0;          // 0: until SIGINT/SIGTERM
  // Frames: 1 = all, N = every N-th (frame_seq % N == 0), 0 = none.
  std::uint64_t frame_every = 1;
  Compression compression = Compression::kLz4;
  std::size_t chunk_bytes = 8u << 20;
  std::size_t queue_frames = 64;
  std::size_t queue_small = 4096;
  int rt_priority = 0;  // SCHED_FIFO of the delivery threads; 0 = normal
  bool crc = false;     // chunk and data section CRC-32s (0 in the file: not computed)
  std::string writer_priority = "auto";  // the writer thread's (thread_priority.hpp)
  bool direct_io = true;                 // O_DIRECT where the file system takes it (file_out.hpp)
};

// "all" -> 1, "none" -> 0, "every:N" (N >= 1) -> N; throws common::CliError naming --frames.
std::uint64_t parse_frames(const std::string& text);
// "a,b,c" -> topics; each must be one the catalog knows (throws common::CliError naming it).
std::vector<std::string> parse_topics(const std::string& text);

}  // namespace tweezers::record
