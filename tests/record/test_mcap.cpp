// The MCAP writer and reader on plain bytes (no DDS): what is written reads back in order
// under each compression, every CRC is checked, and a file cut short (a killed
// recorder's) reads up to its last complete chunk.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "services/record/mcap_bytes.hpp"
#include "services/record/mcap_reader.hpp"
#include "services/record/mcap_writer.hpp"

namespace rec = tweezers::record;

namespace {

std::string temp_file(const std::string& name) {
  return ::testing::TempDir() + "mcap_" + std::to_string(::getpid()) + "_" + name;
}

std::vector<std::uint8_t> payload(int i, std::size_t n) {
  std::vector<std::uint8_t> p(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = static_cast<std::uint8_t>((i * 7 + k) % 251);
  return p;
}

// Writes n messages alternating between two channels, sizes varying, small chunks.
void write_file(const std::string& path, rec::Compression c, int n) {
  rec::WriterOptions o;
  o.compression = c;
  o.chunk_size = 4096;
  o.crc = true;
  rec::McapWriter w(path, o);
  const auto s = w.add_schema("demo::A", "omgidl", "module demo { struct A { long x; }; };");
  const auto a = w.add_channel(s, "a/topic", "cdr", {{"k", "v"}});
  const auto b = w.add_channel(s, "b/topic", "cdr");
  for (int i = 0; i < n; ++i) {
    const auto p = payload(i, static_cast<std::size_t>(10 + (i * 37) % 900));
    w.write(i % 2 ? b : a, static_cast<std::uint32_t>(i), 1000 + i, 2000 + i, p.data(), p.size());
  }
  w.close();
  EXPECT_EQ(w.stats().messages, static_cast<std::uint64_t>(n));
  if (n > 100) {
    EXPECT_GT(w.stats().chunks, 1u);
  }
}

struct Seen {
  std::vector<int> seq;
  std::vector<std::string> topics;
  int bad_payloads = 0;
};

rec::ReadResult read_all(const std::string& path, Seen& seen) {
  rec::McapReader r(path);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    const int i = static_cast<int>(m.sequence);
    const auto p = payload(i, static_cast<std::size_t>(10 + (i * 37) % 900));
    if (m.size != p.size() || !std::equal(p.begin(), p.end(), m.data) ||
        m.log_time != 1000u + m.sequence || m.publish_time != 2000u + m.sequence) {
      ++seen.bad_payloads;
    }
    seen.seq.push_back(i);
    seen.topics.push_back(c.topic);
    return true;
  };
  return r.read(h);
}

std::vector<char> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

void spit(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

class McapRoundTrip : public ::testing::TestWithParam<rec::Compression> {};

TEST_P(McapRoundTrip, WhatIsWrittenReadsBackInOrderWithEveryCrc) {
  const std::string path = temp_file(std::string("rt_") + rec::compression_name(GetParam()));
  write_file(path, GetParam(), 300);
  Seen seen;
  const rec::ReadResult r = read_all(path, seen);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.data_end);
  EXPECT_TRUE(r.data_crc_ok);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.messages, 300u);
  ASSERT_EQ(seen.seq.size(), 300u);
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(seen.seq[static_cast<std::size_t>(i)], i);
    EXPECT_EQ(seen.topics[static_cast<std::size_t>(i)], i % 2 ? "b/topic" : "a/topic");
  }
  EXPECT_EQ(seen.bad_payloads, 0);
  rec::McapReader again(path);
  const rec::FooterCheck f = again.check_footer();
  EXPECT_TRUE(f.present);
  EXPECT_TRUE(f.summary_crc_ok);
  EXPECT_GT(f.summary_start, 0u);
  EXPECT_GT(f.summary_offset_start, f.summary_start);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(rec::Compression::kNone, rec::Compression::kZstd,
                                           rec::Compression::kLz4));

TEST(Mcap, FileStartsAndEndsWithTheMagicAndHeaderComesFirst) {
  const std::string path = temp_file("magic");
  write_file(path, rec::Compression::kLz4, 10);
  const std::vector<char> b = slurp(path);
  ASSERT_GT(b.size(), 16u);
  EXPECT_EQ(std::memcmp(b.data(), rec::kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, rec::kMagic, 8), 0);
  EXPECT_EQ(static_cast<std::uint8_t>(b[8]), 0x01);  // Header
  std::remove(path.c_str());
}

TEST(Mcap, CutShortFileReadsUpToItsLastCompleteChunk) {
  const std::string path = temp_file("cut");
  write_file(path, rec::Compression::kZstd, 300);
  std::vector<char> b = slurp(path);
  // Cut inside the data section, about two thirds in: no DataEnd, no summary, and the
  // chunk there is cut in its middle.
  b.resize(b.size() * 2 / 3);
  const std::string cut = temp_file("cut_short");
  spit(cut, b);
  Seen seen;
  const rec::ReadResult r = read_all(cut, seen);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.data_end);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_GT(r.messages, 50u);
  EXPECT_LT(r.messages, 300u);
  EXPECT_EQ(seen.bad_payloads, 0);
  for (std::size_t i = 0; i < seen.seq.size(); ++i) EXPECT_EQ(seen.seq[i], static_cast<int>(i));
  rec::McapReader again(cut);
  EXPECT_FALSE(again.check_footer().present);
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST(Mcap, CorruptChunkIsReportedNotRead) {
  const std::string path = temp_file("corrupt");
  write_file(path, rec::Compression::kNone, 100);
  std::vector<char> b = slurp(path);
  // A byte in the first chunk's records (past the header, schema and channels).
  b[600] = static_cast<char>(b[600] ^ 0x5A);
  spit(path, b);
  Seen seen;
  const rec::ReadResult r = read_all(path, seen);
  EXPECT_NE(r.error.find("CRC"), std::string::npos) << r.error;
  EXPECT_EQ(seen.bad_payloads, 0);
  std::remove(path.c_str());
}

TEST(Mcap, NotAnMcapFileIsRefusedNamingIt) {
  const std::string path = temp_file("not");
  spit(path, {'h', 'e', 'l', 'l', 'o', '!', '!', '!', '!'});
  try {
    rec::McapReader r(path);
    FAIL() << "accepted a file without the magic";
  } catch (const rec::McapError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  std::remove(path.c_str());
}

TEST(Mcap, UnknownCompressionIsRefused) {
  EXPECT_THROW(rec::parse_compression("brotli"), rec::McapError);
  EXPECT_EQ(rec::parse_compression("none"), rec::Compression::kNone);
}

TEST(Mcap, SummaryNamesEveryChannelWithoutReadingTheData) {
  const std::string path = temp_file("summary");
  write_file(path, rec::Compression::kZstd, 300);
  rec::McapReader r(path);
  int seen = 0;
  rec::McapReader::Handlers h;
  h.on_channel = [&](const rec::ChannelInfo&) { ++seen; };
  h.on_message = [](const rec::ChannelInfo&, const rec::MessageView&) {
    ADD_FAILURE() << "a message from the summary";
    return true;
  };
  ASSERT_TRUE(r.read_summary(h));
  EXPECT_EQ(seen, 2);
  ASSERT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.channels().at(1).topic, "a/topic");
  EXPECT_EQ(r.channels().at(1).metadata.at("k"), "v");
  EXPECT_EQ(r.schemas().at(r.channels().at(2).schema_id).name, "demo::A");

  std::vector<char> b = slurp(path);
  b.resize(b.size() / 2);
  const std::string cut = temp_file("summary_cut");
  spit(cut, b);
  rec::McapReader c(cut);
  EXPECT_FALSE(c.read_summary({}));  // no summary: read() must find the channels
  std::remove(path.c_str());
  std::remove(cut.c_str());
}
