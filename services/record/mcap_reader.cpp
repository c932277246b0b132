#include "services/record/mcap_reader.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "services/record/compression.hpp"
#include "services/record/mcap_bytes.hpp"

namespace tweezers::record {

namespace {

std::uint64_t file_size(std::FILE* f) {
  struct stat st {};
  if (::fstat(fileno(f), &st) != 0) return 0;
  return static_cast<std::uint64_t>(st.st_size);
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw McapError("cannot open " + path + ": " + std::strerror(errno));
  std::uint8_t magic[8];
  if (std::fread(magic, 1, 8, file_) != 8 || std::memcmp(magic, kMagic, 8) != 0) {
    std::fclose(file_);
    file_ = nullptr;
    throw McapError(path + ": not an MCAP file (no leading magic)");
  }
}

McapReader::~McapReader() {
  if (file_ != nullptr) std::fclose(file_);
}

bool McapReader::read_exact(void* out, std::size_t n) {
  if (std::fread(out, 1, n, file_) != n) return false;
  crc_ = crc32_update(crc_, out, n);
  return true;
}

McapReader::Next McapReader::chunk(const std::uint8_t* p, std::size_t n, const Handlers& h,
                                   ReadResult& r) {
  ByteReader c(p, n, "Chunk");
  c.u64();  // message_start_time
  c.u64();  // message_end_time
  const std::uint64_t usize = c.u64();
  const std::uint32_t crc = c.u32();
  const std::string compression = c.str();
  const std::uint64_t csize = c.u64();
  if (csize > c.remaining()) throw McapError("Chunk records are longer than the chunk");
  const std::uint8_t* records = c.take(static_cast<std::size_t>(csize));
  decompress(compression, records, static_cast<std::size_t>(csize), static_cast<std::size_t>(usize),
             chunk_buf_);
  if (crc != 0 && crc32_update(0, chunk_buf_.data(), chunk_buf_.size()) != crc) {
    throw McapError("chunk CRC mismatch");
  }
  ++r.chunks;
  // The handlers may read chunk_buf_'s messages only during their call: nested chunks do
  // not exist, so the buffer is not reused before the loop ends.
  ByteReader in(chunk_buf_.data(), chunk_buf_.size(), "Chunk records");
  while (in.remaining() > 0) {
    const std::uint8_t op = in.u8();
    const std::uint64_t len = in.u64();
    if (len > in.remaining()) throw McapError("record in a chunk runs past the chunk");
    const std::uint8_t* content = in.take(static_cast<std::size_t>(len));
    const Next next = record(op, content, static_cast<std::size_t>(len), true, h, r);
    if (next != Next::kGo) return next;
  }
  return Next::kGo;
}

McapReader::Next McapReader::record(std::uint8_t op, const std::uint8_t* p, std::size_t n,
                                    bool in_chunk, const Handlers& h, ReadResult& r) {
  switch (static_cast<Op>(op)) {
    case Op::kSchema: {
      ByteReader b(p, n, "Schema");
      SchemaInfo s;
      s.id = b.u16();
      s.name = b.str();
      s.encoding = b.str();
      s.data = b.str();
      if (s.id == 0) return Next::kGo;  // the spec says: ignore
      if (h.on_schema && !schemas_.count(s.id)) h.on_schema(s);
      schemas_[s.id] = std::move(s);
      return Next::kGo;
    }
    case Op::kChannel: {
      ByteReader b(p, n, "Channel");
      ChannelInfo c;
      c.id = b.u16();
      c.schema_id = b.u16();
      c.topic = b.str();
      c.message_encoding = b.str();
      const std::uint32_t map_len = b.u32();
      ByteReader m(b.take(map_len), map_len, "Channel metadata");
      while (m.remaining() > 0) {
        std::string k = m.str();
        c.metadata[k] = m.str();
      }
      if (h.on_channel && !channels_.count(c.id)) h.on_channel(c);
      channels_[c.id] = std::move(c);
      return Next::kGo;
    }
    case Op::kMessage: {
      ByteReader b(p, n, "Message");
      MessageView m;
      m.channel_id = b.u16();
      m.sequence = b.u32();
      m.log_time = b.u64();
      m.publish_time = b.u64();
      m.size = b.remaining();
      m.data = b.take(m.size);
      const auto it = channels_.find(m.channel_id);
      if (it == channels_.end()) {
        throw McapError("message on channel " + std::to_string(m.channel_id) +
                        " before its Channel record");
      }
      ++r.messages;
      if (h.on_message && !h.on_message(it->second, m)) return Next::kStop;
      return Next::kGo;
    }
    case Op::kChunk:
      if (in_chunk) throw McapError("a Chunk inside a chunk");
      return chunk(p, n, h, r);
    case Op::kDataEnd: {
      ByteReader b(p, n, "DataEnd");
      data_end_crc_ = b.u32();
      return Next::kEnd;
    }
    default:
      return Next::kGo;  // indexes, attachments, metadata: not needed to read in order
  }
}

ReadResult McapReader::read(const Handlers& handlers) {
  ReadResult r;
  std::fseek(file_, 0, SEEK_SET);
  crc_ = 0;
  const std::uint64_t size = file_size(file_);
  std::uint64_t pos = 0;
  std::uint8_t prefix[kRecordPrefix];
  if (!read_exact(prefix, 8)) {
    r.truncated = true;
    return r;
  }
  pos = 8;
  while (true) {
    const std::uint32_t crc_before = crc_;
    if (!read_exact(prefix, kRecordPrefix)) {
      r.truncated = true;
      break;
    }
    ByteReader b(prefix + 1, 8, "record prefix");
    const std::uint64_t len = b.u64();
    if (len > size - pos - kRecordPrefix) {
      r.truncated = true;
      break;
    }
    buf_.resize(static_cast<std::size_t>(len));
    if (!read_exact(buf_.data(), buf_.size())) {
      r.truncated = true;
      break;
    }
    pos += kRecordPrefix + len;
    Next next = Next::kGo;
    try {
      next = record(prefix[0], buf_.data(), buf_.size(), false, handlers, r);
    } catch (const McapError& e) {
      r.error = "record at offset " + std::to_string(pos - kRecordPrefix - len) + ": " + e.what();
      break;
    }
    if (next == Next::kStop) {
      r.stopped = true;
      break;
    }
    if (next == Next::kEnd) {
      r.data_end = true;
      r.data_crc_ok = data_end_crc_ == 0 || data_end_crc_ == crc_before;
      if (!r.data_crc_ok) r.error = "data section CRC mismatch (DataEnd)";
      break;
    }
  }
  return r;
}

FooterCheck McapReader::check_footer() {
  FooterCheck f;
  const std::uint64_t size = file_size(file_);
  constexpr std::uint64_t kFooter = kRecordPrefix + 8 + 8 + 4;
  if (size < 8 + kFooter + 8) return f;
  std::vector<std::uint8_t> tail(kFooter + 8);
  std::fseek(file_, static_cast<long>(size - tail.size()), SEEK_SET);
  if (std::fread(tail.data(), 1, tail.size(), file_) != tail.size()) return f;
  if (std::memcmp(tail.data() + kFooter, kMagic, 8) != 0 ||
      tail[0] != static_cast<std::uint8_t>(Op::kFooter)) {
    return f;
  }
  ByteReader b(tail.data() + 1, kFooter - 1, "Footer");
  if (b.u64() != 20) return f;
  f.present = true;
  f.summary_start = b.u64();
  f.summary_offset_start = b.u64();
  const std::uint32_t crc = b.u32();
  if (f.summary_start == 0 || f.summary_start > size - tail.size()) {
    f.summary_crc_ok = crc == 0;
    return f;
  }
  // From the summary's start up to and including Footer.summary_offset_start.
  const std::uint64_t covered_end = size - 8 - 4;
  std::vector<std::uint8_t> s(static_cast<std::size_t>(covered_end - f.summary_start));
  std::fseek(file_, static_cast<long>(f.summary_start), SEEK_SET);
  if (std::fread(s.data(), 1, s.size(), file_) != s.size()) return f;
  f.summary_crc_ok = crc == 0 || crc32_update(0, s.data(), s.size()) == crc;
  return f;
}

}  // namespace tweezers::record
