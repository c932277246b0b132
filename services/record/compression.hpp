#pragma once
// The chunk compressions MCAP names (spec "well-known compression formats"): "" (none),
// "zstd" (a Zstandard frame) and "lz4" (an LZ4 frame, lz4frame.h, not the raw block
// format). A Compressor keeps its context and output buffer, so compressing a chunk
// allocates nothing once the buffer has grown to the largest chunk.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tweezers::record {

enum class Compression { kNone, kZstd, kLz4 };

// "none" or "" -> kNone, "zstd", "lz4"; anything else throws McapError naming it.
Compression parse_compression(const std::string& name);
// The name written in the Chunk record: "", "zstd" or "lz4".
const char* compression_name(Compression c) noexcept;

class Compressor {
 public:
  // level: zstd's level (1 is its fastest standard level); lz4 ignores it.
  explicit Compressor(Compression c, int level = 1);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  // Compresses in[0, n) and returns a view of the result, valid until the next call. With
  // kNone it returns in itself. Throws McapError on a library failure.
  const std::uint8_t* compress(const std::uint8_t* in, std::size_t n, std::size_t& out_n);
  Compression kind() const noexcept { return kind_; }

 private:
  Compression kind_;
  int level_;
  void* zstd_ = nullptr;  // ZSTD_CCtx*
  std::vector<std::uint8_t> out_;
};

// Decompresses a chunk's records into out (resized to expected_size). Throws McapError
// when the data is corrupt or does not come out at expected_size.
void decompress(const std::string& compression, const std::uint8_t* in, std::size_t n,
                std::size_t expected_size, std::vector<std::uint8_t>& out);

}  // namespace tweezers::record
