#pragma once
// Reads an MCAP file from start to end, in file order, without its summary: what replay
// and tweezers-topic need, and what still works on the file of a recorder that was
// killed (no DataEnd, no summary, a last chunk cut short: reading stops there and says
// so). Every chunk's CRC is checked before its records are used, and the data section's
// CRC when DataEnd is reached; the summary's CRC is checked by check_footer(). Malformed
// input is reported (ReadResult::error, naming the file and the offset), never read on.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tweezers::record {

struct SchemaInfo {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct ChannelInfo {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  const std::uint8_t* data = nullptr;  // valid during the callback only
  std::size_t size = 0;
};

struct ReadResult {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  bool data_end = false;     // DataEnd reached: the data section is whole
  bool data_crc_ok = false;  // DataEnd's CRC matched (or was 0: not given)
  bool truncated = false;    // the file ends inside a record (a killed recorder's)
  bool stopped = false;      // on_message asked to stop
  // Where the last complete record read ends: what a truncated file is good up to.
  std::uint64_t good_end = 0;
  // Corruption (bad CRC, malformed record), naming the file, the record and its offset;
  // empty if none.
  std::string error;
  // A truncated file: the file, where it ends and what was read up to there; empty if not.
  std::string truncation;
};

struct FooterCheck {
  bool present = false;  // trailing magic and a Footer record
  bool summary_crc_ok = false;
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::string error;  // a Footer present but wrong (bad CRC, offsets past it), naming both
};

class McapReader {
 public:
  // Opens path and checks the leading magic. Throws McapError naming the path.
  explicit McapReader(const std::string& path);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  struct Handlers {
    std::function<void(const SchemaInfo&)> on_schema;
    std::function<void(const ChannelInfo&)> on_channel;
    // Return false to stop reading.
    std::function<bool(const ChannelInfo&, const MessageView&)> on_message;
  };
  // Reads the data section once, from the start.
  ReadResult read(const Handlers& handlers);
  // Reads the Footer from the end of the file and checks the summary's CRC.
  FooterCheck check_footer();
  // Reads the summary's Schema and Channel records (on_schema, on_channel; then schemas()
  // and channels()), without the data section: a writer that declares a channel only
  // where its first message goes, inside a chunk, names every one in the summary. False
  // when the file has no whole summary (a killed recorder's): read() then finds them.
  bool read_summary(const Handlers& handlers);

  const std::map<std::uint16_t, SchemaInfo>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, ChannelInfo>& channels() const { return channels_; }

 private:
  enum class Next { kGo, kStop, kEnd };
  Next record(std::uint8_t op, const std::uint8_t* p, std::size_t n, bool in_chunk,
              const Handlers& h, ReadResult& r);
  Next chunk(const std::uint8_t* p, std::size_t n, const Handlers& h, ReadResult& r);
  // The records in p[0, n) (a chunk's, the summary's); what names them in errors.
  Next records_in(const std::uint8_t* p, std::size_t n, const char* what, const Handlers& h,
                  ReadResult& r);
  // Reads the record at pos (file position there) into buf_; false at the file's end or
  // inside a record (r.truncation then says where).
  bool next_record(std::uint64_t pos, std::uint64_t size, std::uint8_t& op, ReadResult& r);
  bool read_exact(void* out, std::size_t n);
  bool read_at(std::uint64_t offset, std::size_t n, std::vector<std::uint8_t>& out);
  std::string where(std::uint64_t offset, std::uint8_t op) const;

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint32_t crc_ = 0;
  std::map<std::uint16_t, SchemaInfo> schemas_;
  std::map<std::uint16_t, ChannelInfo> channels_;
  std::vector<std::uint8_t> buf_;
  std::vector<std::uint8_t> chunk_buf_;
  std::uint32_t data_end_crc_ = 0;
};

}  // namespace tweezers::record
