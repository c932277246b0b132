#include "services/record/compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <cstring>

#include "services/record/mcap_bytes.hpp"

namespace tweezers::record {

Compression parse_compression(const std::string& name) {
  if (name.empty() || name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  throw McapError("unknown compression '" + name + "' (none, zstd or lz4)");
}

const char* compression_name(Compression c) noexcept {
  switch (c) {
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
    case Compression::kNone:
      break;
  }
  return "";
}

Compressor::Compressor(Compression c, int level) : kind_(c), level_(level) {
  if (kind_ == Compression::kZstd) {
    zstd_ = ZSTD_createCCtx();
    if (zstd_ == nullptr) throw McapError("zstd: cannot create a compression context");
  }
}

Compressor::~Compressor() {
  if (zstd_ != nullptr) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_));
}

const std::uint8_t* Compressor::compress(const std::uint8_t* in, std::size_t n,
                                         std::size_t& out_n) {
  if (kind_ == Compression::kNone) {
    out_n = n;
    return in;
  }
  if (kind_ == Compression::kZstd) {
    const std::size_t bound = ZSTD_compressBound(n);
    if (out_.size() < bound) out_.resize(bound);
    const std::size_t r =
        ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_), out_.data(), out_.size(), in, n, level_);
    if (ZSTD_isError(r)) throw McapError(std::string("zstd: ") + ZSTD_getErrorName(r));
    out_n = r;
    return out_.data();
  }
  LZ4F_preferences_t prefs;
  std::memset(&prefs, 0, sizeof prefs);
  prefs.frameInfo.contentSize = n;
  const std::size_t bound = LZ4F_compressFrameBound(n, &prefs);
  if (out_.size() < bound) out_.resize(bound);
  const std::size_t r = LZ4F_compressFrame(out_.data(), out_.size(), in, n, &prefs);
  if (LZ4F_isError(r)) throw McapError(std::string("lz4: ") + LZ4F_getErrorName(r));
  out_n = r;
  return out_.data();
}

namespace {

// A zstd frame that does not say its size may still claim up to this much.
constexpr std::size_t kMaxUnsizedChunk = std::size_t{1} << 30;

void decompress_lz4(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
    throw McapError("lz4: cannot create a decompression context");
  }
  std::size_t in_at = 0;
  std::size_t out_at = 0;
  std::size_t r = 1;
  while (in_at < n && out_at < out.size() && r != 0) {
    std::size_t src = n - in_at;
    std::size_t dst = out.size() - out_at;
    r = LZ4F_decompress(ctx, out.data() + out_at, &dst, in + in_at, &src, nullptr);
    if (LZ4F_isError(r)) {
      LZ4F_freeDecompressionContext(ctx);
      throw McapError(std::string("lz4 chunk: ") + LZ4F_getErrorName(r));
    }
    in_at += src;
    out_at += dst;
    if (src == 0 && dst == 0) break;
  }
  LZ4F_freeDecompressionContext(ctx);
  if (out_at != out.size()) {
    throw McapError("lz4 chunk decompressed to " + std::to_string(out_at) + " bytes, expected " +
                    std::to_string(out.size()));
  }
}

// Refuses a chunk whose uncompressed size cannot be right before anything is allocated
// for it: a corrupt size must give an error, not an allocation of petabytes.
void check_claimed_size(const std::string& compression, const std::uint8_t* in, std::size_t n,
                        std::size_t expected_size) {
  const auto says = [&](const std::string& what) {
    return "the chunk says " + std::to_string(expected_size) + " bytes uncompressed, " + what;
  };
  if (compression.empty()) {
    if (n != expected_size)
      throw McapError(says("its uncompressed records are " + std::to_string(n)));
  } else if (compression == "zstd") {
    const unsigned long long content = ZSTD_getFrameContentSize(in, n);
    if (content == ZSTD_CONTENTSIZE_ERROR) throw McapError("zstd chunk: not a Zstandard frame");
    if (content != ZSTD_CONTENTSIZE_UNKNOWN && content != expected_size) {
      throw McapError(says("its zstd frame says " + std::to_string(content)));
    }
    if (content == ZSTD_CONTENTSIZE_UNKNOWN && expected_size > kMaxUnsizedChunk) {
      throw McapError(says("more than this reader takes from a frame without a size"));
    }
  } else if (compression == "lz4") {
    // LZ4 cannot compress better than 255:1 (a match adds at most 255 bytes per byte).
    if (expected_size / 255 > n + 64)
      throw McapError(says("more than lz4 gives from " + std::to_string(n)));
  } else {
    throw McapError("chunk compression '" + compression + "' is not supported");
  }
}

}  // namespace

void decompress(const std::string& compression, const std::uint8_t* in, std::size_t n,
                std::size_t expected_size, std::vector<std::uint8_t>& out) {
  check_claimed_size(compression, in, n, expected_size);
  out.resize(expected_size);
  if (compression.empty()) {
    if (n > 0) std::memcpy(out.data(), in, n);
  } else if (compression == "zstd") {
    const std::size_t r = ZSTD_decompress(out.data(), out.size(), in, n);
    if (ZSTD_isError(r)) throw McapError(std::string("zstd chunk: ") + ZSTD_getErrorName(r));
    if (r != expected_size) {
      throw McapError("zstd chunk decompressed to " + std::to_string(r) + " bytes, expected " +
                      std::to_string(expected_size));
    }
  } else {
    decompress_lz4(in, n, out);
  }
}

}  // namespace tweezers::record
