#include "services/record/mcap_reader.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>

#include "services/record/compression.hpp"
#include "services/record/mcap_bytes.hpp"

namespace tweezers::record {

namespace {

std::uint64_t file_size(std::FILE* f) {
  struct stat st {};
  if (::fstat(fileno(f), &st) != 0) return 0;
  return static_cast<std::uint64_t>(st.st_size);
}

const char* op_name(std::uint8_t op) {
  static constexpr const char* kNames[] = {
      "unknown",  "Header",        "Footer",        "Schema",     "Channel",         "Message",
      "Chunk",    "MessageIndex",  "ChunkIndex",    "Attachment", "AttachmentIndex", "Statistics",
      "Metadata", "MetadataIndex", "SummaryOffset", "DataEnd"};
  return op < sizeof kNames / sizeof kNames[0] ? kNames[op] : "unknown";
}

// A size that passed every check (a zstd frame may claim any size) and still cannot be had.
constexpr const char* kNoMemory = ": its sizes ask for more memory than there is";

// "Chunk record at offset 123".
std::string record_at(std::uint64_t offset, std::uint8_t op) {
  return std::string(op_name(op)) + " record at offset " + std::to_string(offset);
}

std::string hex(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

SchemaInfo parse_schema(const std::uint8_t* p, std::size_t n) {
  ByteReader b(p, n, "Schema");
  SchemaInfo s;
  s.id = b.u16();
  s.name = b.str();
  s.encoding = b.str();
  s.data = b.str();
  return s;
}

ChannelInfo parse_channel(const std::uint8_t* p, std::size_t n) {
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
  return c;
}

MessageView parse_message(const std::uint8_t* p, std::size_t n) {
  ByteReader b(p, n, "Message");
  MessageView m;
  m.channel_id = b.u16();
  m.sequence = b.u32();
  m.log_time = b.u64();
  m.publish_time = b.u64();
  m.size = b.remaining();
  m.data = b.take(m.size);
  return m;
}

// Keeps a Schema or Channel by id, calling on_new the first time an id is seen (a writer
// may repeat them, in every chunk or in the summary).
template <class Info, class Fn>
void remember(std::map<std::uint16_t, Info>& known, Info info, const Fn& on_new) {
  if (on_new && !known.count(info.id)) on_new(info);
  known[info.id] = std::move(info);
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw McapError("cannot open " + path + ": " + std::strerror(errno));
  std::uint8_t magic[8];
  if (std::fread(magic, 1, 8, file_) != 8 || std::memcmp(magic, kMagic, 8) != 0) {
    std::fclose(file_);
    file_ = nullptr;
    throw McapError(path + ": not an MCAP file (no leading magic at offset 0)");
  }
}

McapReader::~McapReader() {
  if (file_ != nullptr) std::fclose(file_);
}

std::string McapReader::where(std::uint64_t offset, std::uint8_t op) const {
  return path_ + ": " + record_at(offset, op);
}

bool McapReader::read_exact(void* out, std::size_t n) {
  if (std::fread(out, 1, n, file_) != n) return false;
  crc_ = crc32_update(crc_, out, n);
  return true;
}

bool McapReader::read_at(std::uint64_t offset, std::size_t n, std::vector<std::uint8_t>& out) {
  out.resize(n);
  return ::fseeko(file_, static_cast<off_t>(offset), SEEK_SET) == 0 &&
         std::fread(out.data(), 1, n, file_) == n;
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
  if (csize > c.remaining()) {
    throw McapError("its records are " + std::to_string(csize) + " bytes, the chunk has " +
                    std::to_string(c.remaining()) + " left");
  }
  const std::uint8_t* records = c.take(static_cast<std::size_t>(csize));
  decompress(compression, records, static_cast<std::size_t>(csize), static_cast<std::size_t>(usize),
             chunk_buf_);
  const std::uint32_t got = crc32_update(0, chunk_buf_.data(), chunk_buf_.size());
  if (crc != 0 && got != crc) {
    throw McapError("chunk CRC mismatch: its records give " + hex(got) + ", the chunk says " +
                    hex(crc));
  }
  ++r.chunks;
  // The handlers may read chunk_buf_'s messages only during their call: nested chunks do
  // not exist, so the buffer is not reused before the loop ends.
  return records_in(chunk_buf_.data(), chunk_buf_.size(), "of its records", h, r);
}

McapReader::Next McapReader::records_in(const std::uint8_t* p, std::size_t n, const char* what,
                                        const Handlers& h, ReadResult& r) {
  ByteReader in(p, n, "records");
  while (in.remaining() > 0) {
    const std::size_t at = in.offset();
    if (in.remaining() < kRecordPrefix) {
      throw McapError(std::to_string(in.remaining()) + " stray bytes at offset " +
                      std::to_string(at) + " " + what);
    }
    const std::uint8_t op = in.u8();
    const std::uint64_t len = in.u64();
    // Built only for an error: this loop runs once per message.
    const auto inner = [&] {
      return std::string(op_name(op)) + " at offset " + std::to_string(at) + " " + what;
    };
    if (len > in.remaining()) {
      throw McapError(inner() + " claims " + std::to_string(len) + " bytes, " +
                      std::to_string(in.remaining()) + " are left");
    }
    const std::uint8_t* content = in.take(static_cast<std::size_t>(len));
    Next next = Next::kGo;
    try {
      next = record(op, content, static_cast<std::size_t>(len), true, h, r);
    } catch (const McapError& e) {
      throw McapError(inner() + ": " + e.what());
    }
    if (next != Next::kGo) return next;
  }
  return Next::kGo;
}

McapReader::Next McapReader::record(std::uint8_t op, const std::uint8_t* p, std::size_t n,
                                    bool in_chunk, const Handlers& h, ReadResult& r) {
  switch (static_cast<Op>(op)) {
    case Op::kSchema: {
      SchemaInfo s = parse_schema(p, n);
      if (s.id != 0) remember(schemas_, std::move(s), h.on_schema);  // id 0: ignored (spec)
      return Next::kGo;
    }
    case Op::kChannel:
      remember(channels_, parse_channel(p, n), h.on_channel);
      return Next::kGo;
    case Op::kMessage: {
      const MessageView m = parse_message(p, n);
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

bool McapReader::next_record(std::uint64_t pos, std::uint64_t size, std::uint8_t& op,
                             ReadResult& r) {
  std::uint8_t prefix[kRecordPrefix];
  const auto cut = [&](const std::string& how) {
    r.truncated = true;
    r.truncation = path_ + ": " + how + "; read up to offset " + std::to_string(r.good_end) + " (" +
                   std::to_string(r.chunks) + " chunks, " + std::to_string(r.messages) +
                   " messages): an interrupted recording";
    return false;
  };
  if (!read_exact(prefix, kRecordPrefix)) {
    if (pos >= size) return cut("ends at offset " + std::to_string(pos) + " with no DataEnd");
    return cut("ends inside the record prefix at offset " + std::to_string(pos) + " (file size " +
               std::to_string(size) + ")");
  }
  op = prefix[0];
  ByteReader b(prefix + 1, 8, "record prefix");
  const std::uint64_t len = b.u64();
  const std::uint64_t left = size > pos + kRecordPrefix ? size - pos - kRecordPrefix : 0;
  if (len > left) {
    return cut("ends inside the " + record_at(pos, op) + " (it claims " + std::to_string(len) +
               " bytes, the file has " + std::to_string(left) + " after its prefix)");
  }
  buf_.resize(static_cast<std::size_t>(len));
  if (!read_exact(buf_.data(), buf_.size())) return cut("ends inside the " + record_at(pos, op));
  return true;
}

ReadResult McapReader::read(const Handlers& handlers) {
  ReadResult r;
  std::fseek(file_, 0, SEEK_SET);
  crc_ = 0;
  const std::uint64_t size = file_size(file_);
  std::uint8_t magic[8];
  if (!read_exact(magic, 8)) {
    r.truncated = true;
    r.truncation = path_ + ": shorter than the leading magic";
    return r;
  }
  r.good_end = 8;
  while (true) {
    const std::uint64_t at = r.good_end;
    const std::uint32_t crc_before = crc_;  // DataEnd's CRC covers the file before it
    std::uint8_t op = 0;
    if (!next_record(at, size, op, r)) break;
    Next next = Next::kGo;
    try {
      next = record(op, buf_.data(), buf_.size(), false, handlers, r);
    } catch (const McapError& e) {
      r.error = where(at, op) + ": " + e.what();
    } catch (const std::bad_alloc&) {
      r.error = where(at, op) + kNoMemory;
    } catch (const std::length_error&) {
      r.error = where(at, op) + kNoMemory;
    }
    if (!r.error.empty()) break;
    r.good_end = at + kRecordPrefix + buf_.size();
    if (next == Next::kStop) {
      r.stopped = true;
      break;
    }
    if (next == Next::kEnd) {
      r.data_end = true;
      r.data_crc_ok = data_end_crc_ == 0 || data_end_crc_ == crc_before;
      if (!r.data_crc_ok) {
        r.error = where(at, op) + ": data section CRC mismatch: the file up to it gives " +
                  hex(crc_before) + ", DataEnd says " + hex(data_end_crc_);
      }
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
  const std::uint64_t footer_at = size - kFooter - 8;
  std::vector<std::uint8_t> tail;
  if (!read_at(footer_at, kFooter + 8, tail)) return f;
  if (std::memcmp(tail.data() + kFooter, kMagic, 8) != 0 ||
      tail[0] != static_cast<std::uint8_t>(Op::kFooter)) {
    return f;
  }
  const std::string footer = where(footer_at, static_cast<std::uint8_t>(Op::kFooter));
  ByteReader b(tail.data() + 1, kFooter - 1, "Footer");
  if (b.u64() != 20) return f;
  f.present = true;
  f.summary_start = b.u64();
  f.summary_offset_start = b.u64();
  const std::uint32_t crc = b.u32();
  if (f.summary_start > footer_at || f.summary_offset_start > footer_at) {
    f.error = footer + ": its summary start " + std::to_string(f.summary_start) +
              " or summary offset start " + std::to_string(f.summary_offset_start) +
              " is past the Footer";
    return f;
  }
  // From the summary's start (the Footer's, when there is no summary) up to and including
  // Footer.summary_offset_start.
  const std::uint64_t covered_start = f.summary_start == 0 ? footer_at : f.summary_start;
  const std::uint64_t covered_end = size - 8 - 4;
  std::vector<std::uint8_t> s;
  if (!read_at(covered_start, static_cast<std::size_t>(covered_end - covered_start), s)) {
    return f;
  }
  const std::uint32_t got = crc32_update(0, s.data(), s.size());
  f.summary_crc_ok = crc == 0 || got == crc;
  if (!f.summary_crc_ok) {
    f.error = footer + ": summary CRC mismatch: the bytes from offset " +
              std::to_string(covered_start) + " give " + hex(got) + ", the Footer says " + hex(crc);
  }
  return f;
}

bool McapReader::read_summary(const Handlers& handlers) {
  const FooterCheck f = check_footer();
  if (!f.present || f.summary_start == 0 || !f.summary_crc_ok) return false;
  const std::uint64_t footer_at = file_size(file_) - 8 - (kRecordPrefix + 20);
  std::vector<std::uint8_t> s;
  if (!read_at(f.summary_start, static_cast<std::size_t>(footer_at - f.summary_start), s)) {
    return false;
  }
  // Only Schema and Channel records are taken: a message here is not one of the file's.
  Handlers only_declarations = handlers;
  only_declarations.on_message = nullptr;
  ReadResult r;
  try {
    records_in(s.data(), s.size(), "of the summary", only_declarations, r);
  } catch (const McapError&) {
    return false;
  }
  return r.messages == 0;
}

}  // namespace tweezers::record
