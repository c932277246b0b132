// Malformed MCAP input: a bad magic, wrong record lengths, a chunk size no decompressor
// can give, CRC mismatches in a chunk, the data section and the summary. Each is refused
// with an error naming the file and the record's offset, and no corruption (random
// flipped bytes, random cuts) makes the reader throw, crash or read a wrong message.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "mcap_test_files.hpp"
#include "services/record/mcap_bytes.hpp"
#include "services/record/mcap_reader.hpp"
#include "services/record/mcap_writer.hpp"

namespace rec = tweezers::record;
namespace tt = tweezers::test;

namespace {

constexpr std::uint8_t kChunk = 0x06;
constexpr std::uint8_t kDataEnd = 0x0F;

std::string temp_file(const std::string& name) {
  return ::testing::TempDir() + "mcap_bad_" + std::to_string(::getpid()) + "_" + name;
}

// 60 messages of known bytes (the sequence number repeated) in small chunks.
std::vector<char> good_file(rec::Compression c) {
  const std::string path = temp_file("good");
  {
    rec::WriterOptions o;
    o.compression = c;
    o.chunk_size = 2048;
    o.crc = true;
    rec::McapWriter w(path, o);
    const auto s = w.add_schema("demo::A", "omgidl", "module demo { struct A { long x; }; };");
    const auto ch = w.add_channel(s, "a/topic", "cdr");
    for (std::uint32_t i = 0; i < 60; ++i) {
      const std::vector<std::uint8_t> p(100 + i, static_cast<std::uint8_t>(i));
      w.write(ch, i, 1000 + i, 1000 + i, p.data(), p.size());
    }
    w.close();
  }
  std::vector<char> b = tt::slurp(path);
  std::remove(path.c_str());
  return b;
}

struct Outcome {
  rec::ReadResult read;
  rec::FooterCheck footer;
  int wrong_messages = 0;  // a message whose bytes are not what was written
  std::string path;
};

Outcome read_bytes(const std::vector<char>& bytes, const std::string& name) {
  Outcome o;
  o.path = temp_file(name);
  tt::spit(o.path, bytes);
  rec::McapReader r(o.path);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo&, const rec::MessageView& m) {
    bool ok = m.size == 100 + m.sequence && m.log_time == 1000 + m.sequence;
    for (std::size_t i = 0; ok && i < m.size; ++i) ok = m.data[i] == m.sequence;
    if (!ok) ++o.wrong_messages;
    return true;
  };
  o.read = r.read(h);
  o.footer = r.check_footer();
  std::remove(o.path.c_str());
  return o;
}

// The error names the file and "<Record> record at offset <at>".
void expect_names(const std::string& error, const std::string& path, const std::string& record,
                  std::size_t at) {
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find(record + " record at offset " + std::to_string(at)), std::string::npos)
      << error;
}

std::size_t chunk_compression_len(const std::vector<char>& b, const tt::Span& c) {
  return static_cast<std::size_t>(tt::le_at(b, c.content() + 28, 4));
}

}  // namespace

TEST(McapMalformed, BadLeadingMagicIsRefusedNamingTheFileAndOffset) {
  std::vector<char> b = good_file(rec::Compression::kLz4);
  b[1] = 'X';
  const std::string path = temp_file("magic");
  tt::spit(path, b);
  try {
    rec::McapReader r(path);
    FAIL() << "accepted a bad magic";
  } catch (const rec::McapError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("offset 0"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(McapMalformed, RecordLongerThanTheFileIsReportedWithItsOffsetAndLength) {
  std::vector<char> b = good_file(rec::Compression::kLz4);
  const auto s = tt::spans(b);
  const tt::Span* c = tt::first(s, kChunk);
  ASSERT_NE(c, nullptr);
  tt::put_le(b, c->at + 1, b.size() * 4, 8);
  const Outcome o = read_bytes(b, "long");
  EXPECT_TRUE(o.read.truncated);
  EXPECT_EQ(o.read.good_end, c->at);
  expect_names(o.read.truncation, o.path, "Chunk", c->at);
  EXPECT_NE(o.read.truncation.find("claims " + std::to_string(b.size() * 4)), std::string::npos)
      << o.read.truncation;
  EXPECT_EQ(o.read.messages, 0u);
}

TEST(McapMalformed, ChunkShorterThanItsRecordsIsAnError) {
  std::vector<char> b = good_file(rec::Compression::kNone);
  const auto s = tt::spans(b);
  const tt::Span* c = tt::first(s, kChunk);
  ASSERT_NE(c, nullptr);
  // The records' length says more than the chunk holds.
  const std::size_t len_at = c->content() + 32 + chunk_compression_len(b, *c);
  tt::put_le(b, len_at, tt::le_at(b, len_at, 8) + 50, 8);
  const Outcome o = read_bytes(b, "short_chunk");
  expect_names(o.read.error, o.path, "Chunk", c->at);
  EXPECT_NE(o.read.error.find("records are"), std::string::npos) << o.read.error;
  EXPECT_EQ(o.wrong_messages, 0);
}

TEST(McapMalformed, RecordRunningPastItsChunkIsAnErrorNamingBothOffsets) {
  std::vector<char> b = good_file(rec::Compression::kNone);
  const auto s = tt::spans(b);
  const tt::Span* c = tt::first(s, kChunk);
  ASSERT_NE(c, nullptr);
  const std::size_t records = c->content() + 40 + chunk_compression_len(b, *c);
  const std::uint64_t records_len = tt::le_at(b, records - 8, 8);
  tt::put_le(b, c->content() + 24, 0, 4);  // no CRC: let the wrong length reach the parser
  // The first record in the chunk claims all of the chunk's records and more.
  tt::put_le(b, records + 1, records_len, 8);
  const Outcome o = read_bytes(b, "inner_long");
  expect_names(o.read.error, o.path, "Chunk", c->at);
  EXPECT_NE(o.read.error.find("at offset 0 of its records claims"), std::string::npos)
      << o.read.error;
  EXPECT_EQ(o.wrong_messages, 0);
}

TEST(McapMalformed, ImpossibleUncompressedSizeIsRefusedBeforeAllocating) {
  for (const auto c : {rec::Compression::kNone, rec::Compression::kZstd, rec::Compression::kLz4}) {
    std::vector<char> b = good_file(c);
    const auto s = tt::spans(b);
    const tt::Span* ch = tt::first(s, kChunk);
    ASSERT_NE(ch, nullptr);
    tt::put_le(b, ch->content() + 16, std::uint64_t{1} << 60, 8);
    const Outcome o = read_bytes(b, std::string("usize_") + rec::compression_name(c));
    expect_names(o.read.error, o.path, "Chunk", ch->at);
    EXPECT_NE(o.read.error.find("bytes uncompressed"), std::string::npos) << o.read.error;
    EXPECT_EQ(o.read.messages, 0u);
  }
}

TEST(McapMalformed, ChunkCrcMismatchNamesTheChunk) {
  std::vector<char> b = good_file(rec::Compression::kNone);
  const auto s = tt::spans(b);
  const tt::Span* c = tt::first(s, kChunk);
  ASSERT_NE(c, nullptr);
  const std::size_t records = c->content() + 40 + chunk_compression_len(b, *c);
  b[records + 40] = static_cast<char>(b[records + 40] ^ 0x01);  // inside the first message
  const Outcome o = read_bytes(b, "chunk_crc");
  expect_names(o.read.error, o.path, "Chunk", c->at);
  EXPECT_NE(o.read.error.find("chunk CRC mismatch"), std::string::npos) << o.read.error;
  EXPECT_EQ(o.read.messages, 0u);
}

TEST(McapMalformed, DataSectionCrcMismatchNamesDataEnd) {
  std::vector<char> b = good_file(rec::Compression::kLz4);
  const auto s = tt::spans(b);
  const tt::Span* end = tt::first(s, kDataEnd);
  ASSERT_NE(end, nullptr);
  // A byte of the Header's library string: only the data section's CRC covers it.
  b[s[0].content() + 8] = static_cast<char>(b[s[0].content() + 8] ^ 0x20);
  const Outcome o = read_bytes(b, "data_crc");
  EXPECT_TRUE(o.read.data_end);
  EXPECT_FALSE(o.read.data_crc_ok);
  expect_names(o.read.error, o.path, "DataEnd", end->at);
  EXPECT_NE(o.read.error.find("data section CRC mismatch"), std::string::npos) << o.read.error;
  EXPECT_EQ(o.read.messages, 60u);  // the chunks' own CRCs held
  EXPECT_EQ(o.wrong_messages, 0);
}

TEST(McapMalformed, SummaryCrcMismatchNamesTheFooter) {
  std::vector<char> b = good_file(rec::Compression::kZstd);
  const std::size_t footer_at = b.size() - 8 - 29;
  const std::uint64_t summary_start = tt::le_at(b, footer_at + 9, 8);
  ASSERT_GT(summary_start, 0u);
  b[summary_start + 12] = static_cast<char>(b[summary_start + 12] ^ 0x40);
  const Outcome o = read_bytes(b, "summary_crc");
  EXPECT_TRUE(o.read.error.empty()) << o.read.error;  // the data section is whole
  EXPECT_TRUE(o.footer.present);
  EXPECT_FALSE(o.footer.summary_crc_ok);
  expect_names(o.footer.error, o.path, "Footer", footer_at);
  EXPECT_NE(o.footer.error.find("summary CRC mismatch"), std::string::npos) << o.footer.error;
}

// Whatever is flipped or cut, the reader returns (no throw, no crash), never hands on a
// message other than one that was written, and says what it stopped on.
TEST(McapMalformed, RandomCorruptionIsReportedNeverThrownOrReadWrong) {
  for (const auto c : {rec::Compression::kNone, rec::Compression::kZstd, rec::Compression::kLz4}) {
    const std::vector<char> good = good_file(c);
    std::mt19937 rng(20 + static_cast<int>(c));
    for (int i = 0; i < 150; ++i) {
      std::vector<char> b = good;
      const auto pick = [&](std::size_t from) {
        return std::uniform_int_distribution<std::size_t>(from, b.size() - 1)(rng);
      };
      if (i % 3 == 0) {
        b.resize(pick(8));
      } else {
        for (int k = 0; k < 1 + i % 4; ++k) b[pick(8)] = static_cast<char>(rng());
      }
      Outcome o;
      ASSERT_NO_THROW(o = read_bytes(b, "fuzz")) << "case " << i;
      EXPECT_EQ(o.wrong_messages, 0) << "case " << i << ": " << o.read.error;
      const bool whole = o.read.data_end && o.read.error.empty();
      if (!whole) {
        EXPECT_FALSE(o.read.error.empty() && o.read.truncation.empty()) << "case " << i;
        EXPECT_NE((o.read.error + o.read.truncation).find(o.path), std::string::npos);
      }
    }
  }
}
