// Files from another MCAP writer: @mcap/core's McapWriter (js/write.js under node), with
// CDR payloads from Foxglove's OMG IDL serializer working from the IDL text, in zstd, lz4
// and uncompressed chunks, with and without summary and indexes, unchunked, and cut inside
// a chunk. This project's reader, tweezers-topic and tweezers-replay read them, and every
// message decodes (Fast DDS's deserialize) to what the JS side wrote, field by field and
// byte for byte; the cut file reads up to its last complete chunk and says so.
#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "interop_files.hpp"
#include "mcap_test_files.hpp"
#include "recording.hpp"
#include "services/record/catalog.hpp"
#include "services/record/cdr.hpp"
#include "services/record/mcap_reader.hpp"
#include "services/topic/msg_json.hpp"

namespace rec = tweezers::record;
namespace tt = tweezers::test;
using nlohmann::json;

namespace {

#define NEED_FILES()                           \
  const tt::Written& w = tt::written();        \
  if (!w.skip.empty()) GTEST_SKIP() << w.skip; \
  ASSERT_TRUE(w.error.empty()) << w.error

const char* const kFiles[] = {"zstd_indexed",    "lz4_indexed",  "none_indexed",
                              "zstd_no_summary", "lz4_no_index", "unchunked"};

struct Decoded {
  std::string topic;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  json msg;
  std::uint32_t image_crc32 = 0;
  bool decoded = false;
  bool same_bytes = false;  // Fast DDS serialises the decoded sample to the file's bytes
};

// Decodes a payload as its topic's type; what echo prints, the pixels' CRC, and whether
// serialising it again gives the very bytes the JS side wrote.
template <class PST>
void decode(const rec::MessageView& m, Decoded& d) {
  PST type;
  auto sample = std::make_unique<typename PST::type>();
  d.decoded = rec::from_cdr(type, m.data, m.size, *sample);
  if (!d.decoded) return;
  d.msg = json::parse(tweezers::topic::json_line(*sample));
  if constexpr (std::is_same_v<PST, tweezers::msgs::FramePubSubType>) {
    d.image_crc32 = static_cast<std::uint32_t>(
        crc32(0, sample->data().data(), static_cast<uInt>(sample->width() * sample->height())));
  }
  std::vector<std::uint8_t> again(rec::max_cdr_size<PST>(), 0);
  std::size_t n = 0;
  d.same_bytes = rec::to_cdr(type, *sample, again.data(), again.size(), n) && n == m.size &&
                 std::memcmp(again.data(), m.data, n) == 0;
}

struct FileRead {
  rec::ReadResult result;
  rec::FooterCheck footer;
  std::vector<Decoded> messages;
};

FileRead read_file(const std::string& path) {
  FileRead f;
  rec::McapReader reader(path);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    Decoded d{c.topic, m.sequence, m.log_time, m.publish_time};
    if (const rec::TopicInfo* t = rec::find_topic(c.topic)) {
      rec::with_type(t->kind, [&](auto type) { decode<typename decltype(type)::type>(m, d); });
    }
    f.messages.push_back(std::move(d));
    return true;
  };
  f.result = reader.read(h);
  f.footer = reader.check_footer();
  return f;
}

// Every decoded message is the one written at its place in the file.
void expect_messages(const std::vector<Decoded>& got, const json& sent, std::size_t n,
                     const std::string& file) {
  ASSERT_EQ(got.size(), n) << file;
  std::vector<std::string> diffs;
  for (std::size_t i = 0; i < n; ++i) {
    const Decoded& d = got[i];
    const json& s = sent[i];
    const std::string at = file + " #" + std::to_string(i) + " " + d.topic;
    EXPECT_EQ(d.topic, s["topic"].get<std::string>()) << at;
    EXPECT_EQ(d.sequence, s["sequence"].get<std::uint32_t>()) << at;
    EXPECT_EQ(d.log_time, s["log_time"].get<std::uint64_t>()) << at;
    EXPECT_EQ(d.publish_time, s["publish_time"].get<std::uint64_t>()) << at;
    ASSERT_TRUE(d.decoded) << at << ": Fast DDS does not deserialise it";
    EXPECT_TRUE(d.same_bytes) << at << ": Fast DDS serialises it to other bytes";
    tt::compare(d.msg, s["msg"], at, diffs);
    if (s.contains("image_crc32")) {
      EXPECT_EQ(d.image_crc32, s["image_crc32"].get<std::uint32_t>()) << at;
    }
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(diffs.size(), 20); ++i)
    ADD_FAILURE() << diffs[i];
}

}  // namespace

TEST(McapInterop, ReaderDecodesEveryMessageOfTheReferenceWriter) {
  NEED_FILES();
  const json& sent = w.expected["messages"];
  for (const char* name : kFiles) {
    const json& spec = *w.file(name);
    const FileRead f = read_file(w.path(name));
    EXPECT_TRUE(f.result.error.empty()) << f.result.error;
    EXPECT_TRUE(f.result.data_end) << name;
    EXPECT_TRUE(f.result.data_crc_ok) << name;
    EXPECT_FALSE(f.result.truncated) << f.result.truncation;
    if (spec["chunked"].get<bool>()) {
      EXPECT_GT(f.result.chunks, 5u) << name;
    } else {
      EXPECT_EQ(f.result.chunks, 0u) << name;
    }
    EXPECT_TRUE(f.footer.present) << name;
    EXPECT_TRUE(f.footer.summary_crc_ok) << f.footer.error;
    EXPECT_EQ(f.footer.summary_start > 0, spec["summary"].get<bool>()) << name;
    expect_messages(f.messages, sent, sent.size(), name);
  }
}

TEST(McapInterop, FileCutInsideAChunkReadsUpToTheLastCompleteChunkAndSaysSo) {
  NEED_FILES();
  const json& spec = *w.file("lz4_cut");
  const std::string path = w.path("lz4_cut");
  const FileRead f = read_file(path);
  EXPECT_TRUE(f.result.error.empty()) << f.result.error;
  EXPECT_TRUE(f.result.truncated);
  EXPECT_FALSE(f.result.data_end);
  const auto chunk_end = spec["last_chunk_end"].get<std::uint64_t>();
  EXPECT_EQ(f.result.good_end, chunk_end);
  EXPECT_NE(f.result.truncation.find(path), std::string::npos) << f.result.truncation;
  EXPECT_NE(f.result.truncation.find("Chunk record at offset " + std::to_string(chunk_end)),
            std::string::npos)
      << f.result.truncation;
  EXPECT_NE(f.result.truncation.find("read up to offset " + std::to_string(chunk_end)),
            std::string::npos)
      << f.result.truncation;
  EXPECT_FALSE(f.footer.present);
  expect_messages(f.messages, w.expected["messages"], spec["readable_messages"].get<std::size_t>(),
                  "lz4_cut");
}

// tweezers-topic echo prints every field of every message as the JS side wrote it.
TEST(McapInterop, TopicEchoPrintsWhatTheReferenceWriterWrote) {
  NEED_FILES();
  const json& sent = w.expected["messages"];
  for (const char* name : {"zstd_indexed", "lz4_no_index", "unchunked"}) {
    for (const auto& t : rec::all_topics()) {
      const tt::Ran r =
          tt::run(tt::bin_path("tweezers-topic") + " echo " + t.topic + " --file " + w.path(name));
      const std::string at = std::string(name) + " " + t.topic;
      EXPECT_EQ(r.rc, 0) << at << ": " << r.err;
      const auto lines = tt::json_lines(r.out);
      const auto want = tt::of_topic(sent, t.topic);
      ASSERT_EQ(lines.size(), want.size()) << at << ": " << r.err;
      std::vector<std::string> diffs;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        tt::compare(lines[i], (*want[i])["msg"], at + " #" + std::to_string(i), diffs);
      }
      for (std::size_t i = 0; i < std::min<std::size_t>(diffs.size(), 10); ++i)
        ADD_FAILURE() << diffs[i];
    }
  }
}

TEST(McapInterop, TopicHzAndDelayReadTheReferenceWritersTimes) {
  NEED_FILES();
  const std::string topic = tt::bin_path("tweezers-topic");
  const tt::Ran hz = tt::run(topic + " hz camera/frame --json --file " + w.path("zstd_indexed"));
  ASSERT_EQ(hz.rc, 0) << hz.err;
  const json h = json::parse(hz.out);
  const auto frames = tt::of_topic(w.expected["messages"], "camera/frame").size();
  EXPECT_EQ(h["samples"].get<std::size_t>(), frames);
  EXPECT_NEAR(h["rate_hz"].get<double>(), 500.0, 1e-6);  // the JS side's 2 ms log-time step
  EXPECT_NEAR(h["std_ms"].get<double>(), 0.0, 1e-9);
  const tt::Ran d =
      tt::run(topic + " delay vision/features --json --file " + w.path("lz4_indexed"));
  ASSERT_EQ(d.rc, 0) << d.err;
  const json j = json::parse(d.out);
  // samples.js stamps each hop a fixed time after the one before.
  EXPECT_DOUBLE_EQ(j["camera"]["p50_us"].get<double>(), 900.0);
  EXPECT_DOUBLE_EQ(j["tracker"]["p50_us"].get<double>(), 310.0);
  EXPECT_DOUBLE_EQ(j["servo"]["p50_us"].get<double>(), 145.0);
  EXPECT_EQ(j["camera"]["n"].get<std::size_t>(), frames);
}

TEST(McapInterop, TopicOnACutFileWarnsAndOnACorruptOneFailsNamingTheOffset) {
  NEED_FILES();
  const std::string topic = tt::bin_path("tweezers-topic");
  const std::string cut = w.path("lz4_cut");
  const tt::Ran r = tt::run(topic + " echo vision/features --file " + cut);
  EXPECT_EQ(r.rc, 0) << r.err;
  const long readable = w.file("lz4_cut")->at("readable_messages").get<long>();
  EXPECT_EQ(tt::json_lines(r.out).size(),
            tt::of_topic(w.expected["messages"], "vision/features", readable).size());
  EXPECT_NE(r.err.find(cut + ": ends inside the Chunk record at offset"), std::string::npos)
      << r.err;

  std::vector<char> b = tt::slurp(w.path("zstd_indexed"));
  const auto spans = tt::spans(b);
  const tt::Span* chunk = tt::first(spans, 0x06);
  ASSERT_NE(chunk, nullptr);
  b[chunk->content() + chunk->len - 20] ^= 0x11;  // inside its compressed records
  const std::string bad = w.dir + "/corrupt.mcap";
  tt::spit(bad, b);
  const tt::Ran c = tt::run(topic + " echo system/trial --file " + bad);
  EXPECT_EQ(c.rc, 1) << c.err;
  EXPECT_NE(c.err.find(bad + ": Chunk record at offset " + std::to_string(chunk->at)),
            std::string::npos)
      << c.err;
}

// tweezers-replay publishes the JS side's payloads over DDS; a live tweezers-topic echo
// gets every one of them back as written.
TEST(McapInterop, ReplayPublishesWhatTheReferenceWriterWrote) {
  NEED_FILES();
  const std::string domain = std::to_string(tt::test_domain());
  const std::string dir = w.dir;
  const json& sent = w.expected["messages"];
  const std::vector<std::string> topics = {"vision/features", "hand/joint_command"};
  std::vector<pid_t> echoes;
  for (const auto& t : topics) {
    const std::string n = std::to_string(tt::of_topic(sent, t).size());
    std::string out = dir + "/echo_" + std::to_string(echoes.size()) + ".jsonl";
    echoes.push_back(tt::start_process({tt::bin_path("tweezers-topic"), "echo", t, "--domain",
                                        domain, "--count", n, "--duration", "60"},
                                       out));
  }
  const tt::Ran r =
      tt::run(tt::bin_path("tweezers-replay") + " " + w.path("lz4_no_index") + " --domain " +
              domain + " --topics " + topics[0] + "," + topics[1] + " --wait 30 --json");
  EXPECT_EQ(r.rc, 0) << r.err;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    EXPECT_EQ(tt::wait_exit(echoes[i], std::chrono::seconds(40)), 0) << topics[i];
    const auto lines = tt::json_lines([&] {
      const auto b = tt::slurp(dir + "/echo_" + std::to_string(i) + ".jsonl");
      return std::string(b.begin(), b.end());
    }());
    const auto want = tt::of_topic(sent, topics[i]);
    ASSERT_EQ(lines.size(), want.size()) << topics[i] << "; replay: " << r.out << r.err;
    std::vector<std::string> diffs;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      tt::compare(lines[k], (*want[k])["msg"], topics[i] + " #" + std::to_string(k), diffs);
    }
    for (std::size_t k = 0; k < std::min<std::size_t>(diffs.size(), 10); ++k)
      ADD_FAILURE() << diffs[k];
  }
  // The cut file replays up to its last complete chunk, and the report says it was cut.
  const tt::Ran c = tt::run(tt::bin_path("tweezers-replay") + " " + w.path("lz4_cut") +
                            " --domain " + domain + " --wait 0.5 --rate 0 --json");
  EXPECT_EQ(c.rc, 0) << c.err;
  const json report = json::parse(c.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << c.out;
  EXPECT_TRUE(report["file_truncated"].get<bool>());
  const long readable = w.file("lz4_cut")->at("readable_messages").get<long>();
  long published = 0;
  for (const auto& [t, v] : report["topics"].items()) published += v["published"].get<long>();
  EXPECT_EQ(published, readable) << c.out;
  EXPECT_NE(c.err.find("ends inside the Chunk record"), std::string::npos) << c.err;
}
