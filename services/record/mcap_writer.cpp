#include "services/record/mcap_writer.hpp"

#include <fcntl.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <utility>

#include "services/record/mcap_bytes.hpp"

namespace tweezers::record {

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : path_(path),
      options_(std::move(options)),
      out_(path, options_.io),
      compressor_(options_.compression, options_.zstd_level) {
  chunk_.reserve(options_.chunk_size + (2u << 20), options_.max_borrowed + 1);
  std::vector<std::uint8_t> rec;
  ByteWriter w(rec);
  w.bytes(kMagic, sizeof kMagic);
  const std::size_t at = w.begin_record(Op::kHeader);
  w.str(options_.profile);
  w.str(options_.library);
  w.end_record(at);
  write_out(rec.data(), rec.size());
}

McapWriter::~McapWriter() {
  if (closed_) return;
  try {
    close();
  } catch (const McapError&) {
    // The file stays as far as it got; out_ closes it.
  }
}

void McapWriter::write_out(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  if (options_.crc) data_crc_ = crc32_update(data_crc_, p, n);
  out_.write(p, n);
  pos_ += n;
  stats_.bytes = pos_;
}

void McapWriter::append_data_record(const std::vector<std::uint8_t>& rec) {
  write_out(rec.data(), rec.size());
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  std::vector<std::uint8_t> rec;
  ByteWriter w(rec);
  const std::size_t at = w.begin_record(Op::kSchema);
  w.u16(id);
  w.str(name);
  w.str(encoding);
  w.str(data);  // uint32 length-prefixed bytes: the same layout as a String
  w.end_record(at);
  append_data_record(rec);
  schemas_.push_back(std::move(rec));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) throw McapError("channel '" + topic + "': unknown schema id");
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  std::vector<std::uint8_t> rec;
  ByteWriter w(rec);
  const std::size_t at = w.begin_record(Op::kChannel);
  w.u16(id);
  w.u16(schema_id);
  w.str(topic);
  w.str(message_encoding);
  const std::size_t map_at = w.begin_u32_block();
  for (const auto& [k, v] : metadata) {
    w.str(k);
    w.str(v);
  }
  w.end_u32_block(map_at);
  w.end_record(at);
  append_data_record(rec);
  channels_.push_back(std::move(rec));
  channel_counts_.resize(channels_.size() + 1, 0);
  index_.resize(channels_.size() + 1);
  return id;
}

void McapWriter::check_channel(std::uint16_t channel_id) const {
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw McapError("message on unknown channel id " + std::to_string(channel_id));
  }
}

void McapWriter::make_room(std::size_t size) {
  if (chunk_messages_ > 0 && chunk_.size() + size > options_.chunk_size) flush_chunk();
}

void McapWriter::account(std::uint16_t channel_id, std::uint64_t log_time, std::size_t offset) {
  index_[channel_id].emplace_back(log_time, offset);
  if (chunk_messages_ == 0 || log_time < chunk_start_) chunk_start_ = log_time;
  if (chunk_messages_ == 0 || log_time > chunk_end_) chunk_end_ = log_time;
  if (stats_.messages == 0 || log_time < start_time_) start_time_ = log_time;
  if (stats_.messages == 0 || log_time > end_time_) end_time_ = log_time;
  ++chunk_messages_;
  ++stats_.messages;
  ++channel_counts_[channel_id];
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                       std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  check_channel(channel_id);
  make_room(size);
  const std::size_t at = chunk_.append({channel_id, sequence, log_time, publish_time}, data, size);
  account(channel_id, log_time, at);
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::write_borrowed(std::uint16_t channel_id, std::uint32_t sequence,
                                std::uint64_t log_time, std::uint64_t publish_time,
                                const std::uint8_t* data, std::size_t size, const void* pin) {
  const auto release_this = [&] {
    if (release_ != nullptr) release_(release_context_, pin);
  };
  if (compressor_.kind() != Compression::kNone) {
    try {
      write(channel_id, sequence, log_time, publish_time, data, size);
    } catch (...) {
      release_this();
      throw;
    }
    release_this();
    return;
  }
  try {
    check_channel(channel_id);
    make_room(size);
  } catch (...) {
    release_this();
    throw;
  }
  const std::size_t at =
      chunk_.append_borrowed({channel_id, sequence, log_time, publish_time}, data, size, pin);
  account(channel_id, log_time, at);
  // From here the pin is the chunk's: flush_chunk releases it, written or not.
  if (chunk_.size() >= options_.chunk_size || chunk_.borrowed() >= options_.max_borrowed) {
    flush_chunk();
  }
}

void McapWriter::writev_all(iovec* iov, std::size_t count) {
  out_.writev(iov, count);
  pos_ = out_.size();
  stats_.bytes = pos_;
}

void McapWriter::release_pins() noexcept {
  if (release_ != nullptr) {
    chunk_.for_each_pin([&](const void* pin) { release_(release_context_, pin); });
  }
}

void McapWriter::flush_chunk() {
  if (chunk_messages_ == 0) return;
  struct Done {  // the chunk's pins go back and the chunk is emptied, written or not
    McapWriter& w;
    ~Done() {
      w.release_pins();
      w.chunk_.clear();
      w.chunk_messages_ = 0;
      for (auto& entries : w.index_) entries.clear();
    }
  } done{*this};
  const std::uint32_t crc = options_.crc ? chunk_.crc() : 0;
  std::size_t compressed_n = 0;
  const std::uint8_t* compressed = nullptr;
  if (compressor_.kind() != Compression::kNone) {
    compressed = compressor_.compress(chunk_.contiguous(), chunk_.size(), compressed_n);
  }
  write_chunk(compressed, compressed_n, crc);
}

void McapWriter::write_chunk(const std::uint8_t* compressed, std::size_t compressed_n,
                             std::uint32_t crc) {
  const char* compression = compression_name(compressor_.kind());
  const std::size_t records_n = chunk_.size();
  const std::size_t body_n = compressed != nullptr ? compressed_n : records_n;
  head_.clear();
  ByteWriter h(head_);
  h.u8(static_cast<std::uint8_t>(Op::kChunk));
  h.u64(8 + 8 + 8 + 4 + 4 + std::strlen(compression) + 8 + body_n);
  h.u64(chunk_start_);
  h.u64(chunk_end_);
  h.u64(records_n);
  h.u32(crc);
  h.str(compression);
  h.u64(body_n);
  const std::uint64_t chunk_offset = pos_;
  const std::uint64_t chunk_length = head_.size() + body_n;

  // One MessageIndex per channel with messages in this chunk, in channel order.
  tail_.clear();
  index_offsets_.clear();
  ByteWriter t(tail_);
  for (std::size_t ch = 1; ch < index_.size(); ++ch) {
    auto& entries = index_[ch];
    if (entries.empty()) continue;
    index_offsets_.emplace_back(static_cast<std::uint16_t>(ch),
                                chunk_offset + chunk_length + tail_.size());
    const std::size_t at = t.begin_record(Op::kMessageIndex);
    t.u16(static_cast<std::uint16_t>(ch));
    const std::size_t arr = t.begin_u32_block();
    for (const auto& [time, offset] : entries) {
      t.u64(time);
      t.u64(offset);
    }
    t.end_u32_block(arr);
    t.end_record(at);
    entries.clear();
  }
  if (options_.crc) {
    // An uncompressed body is the records whose CRC the chunk already carries: combine it
    // rather than read every byte again.
    data_crc_ = crc32_update(data_crc_, head_.data(), head_.size());
    data_crc_ = compressed != nullptr ? crc32_update(data_crc_, compressed, compressed_n)
                                      : crc32_combine(data_crc_, crc, records_n);
    data_crc_ = crc32_update(data_crc_, tail_.data(), tail_.size());
  }
  iov_.clear();
  iov_.push_back({head_.data(), head_.size()});
  if (compressed != nullptr) {
    iov_.push_back({const_cast<std::uint8_t*>(compressed), compressed_n});
  } else {
    chunk_.gather(iov_);
  }
  iov_.push_back({tail_.data(), tail_.size()});
  writev_all(iov_.data(), iov_.size());
  out_.settle();  // the chunk whole in the file, whatever comes after
  add_chunk_index(chunk_offset, chunk_length, body_n, compression);
  stats_.uncompressed_bytes += records_n;
  ++stats_.chunks;
}

void McapWriter::add_chunk_index(std::uint64_t chunk_offset, std::uint64_t chunk_length,
                                 std::uint64_t body_n, const char* compression) {
  ByteWriter ci(chunk_index_);
  const std::size_t at = ci.begin_record(Op::kChunkIndex);
  ci.u64(chunk_start_);
  ci.u64(chunk_end_);
  ci.u64(chunk_offset);
  ci.u64(chunk_length);
  const std::size_t map_at = ci.begin_u32_block();
  for (const auto& [ch, off] : index_offsets_) {
    ci.u16(ch);
    ci.u64(off);
  }
  ci.end_u32_block(map_at);
  ci.u64(tail_.size());
  ci.str(compression);
  ci.u64(body_n);
  ci.u64(chunk_.size());
  ci.end_record(at);
}

void McapWriter::write_summary() {
  std::vector<std::uint8_t> s;
  ByteWriter w(s);
  const std::uint64_t summary_start = pos_;
  struct Group {
    Op op;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  const auto group = [&](Op op, auto&& body) {
    const std::size_t before = s.size();
    body();
    if (s.size() > before) groups.push_back({op, summary_start + before, s.size() - before});
  };
  group(Op::kSchema, [&] {
    for (const auto& r : schemas_) w.bytes(r.data(), r.size());
  });
  group(Op::kChannel, [&] {
    for (const auto& r : channels_) w.bytes(r.data(), r.size());
  });
  group(Op::kStatistics, [&] {
    const std::size_t at = w.begin_record(Op::kStatistics);
    w.u64(stats_.messages);
    w.u16(static_cast<std::uint16_t>(schemas_.size()));
    w.u32(static_cast<std::uint32_t>(channels_.size()));
    w.u32(0);  // attachments
    w.u32(0);  // metadata
    w.u32(static_cast<std::uint32_t>(stats_.chunks));
    w.u64(stats_.messages ? start_time_ : 0);
    w.u64(stats_.messages ? end_time_ : 0);
    const std::size_t map_at = w.begin_u32_block();
    for (std::size_t ch = 1; ch < channel_counts_.size(); ++ch) {
      w.u16(static_cast<std::uint16_t>(ch));
      w.u64(channel_counts_[ch]);
    }
    w.end_u32_block(map_at);
    w.end_record(at);
  });
  group(Op::kChunkIndex, [&] { w.bytes(chunk_index_.data(), chunk_index_.size()); });
  const std::uint64_t offsets_start = summary_start + s.size();
  for (const Group& g : groups) {
    const std::size_t at = w.begin_record(Op::kSummaryOffset);
    w.u8(static_cast<std::uint8_t>(g.op));
    w.u64(g.start);
    w.u64(g.length);
    w.end_record(at);
  }
  // Footer: the summary CRC covers the summary, the offsets and the Footer up to and
  // including summary_offset_start.
  // Its length is written first, not patched: the CRC covers it.
  w.u8(static_cast<std::uint8_t>(Op::kFooter));
  w.u64(8 + 8 + 4);
  w.u64(summary_start);
  w.u64(offsets_start);
  w.u32(crc32_update(0, s.data(), s.size()));
  w.bytes(kMagic, sizeof kMagic);
  write_out(s.data(), s.size());
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  std::vector<std::uint8_t> rec;
  ByteWriter w(rec);
  const std::size_t at = w.begin_record(Op::kDataEnd);
  w.u32(data_crc_);
  w.end_record(at);
  write_out(rec.data(), rec.size());
  write_summary();
  out_.close();
}

}  // namespace tweezers::record
