// tweezers-record on a live domain: known samples published on five topics are recorded
// twice, as the recorder writes full-rate frames by default (uncompressed chunks written
// straight from the queue's slots, no chunk or data CRCs) and with zstd chunks and
// --crc; each is read back by the project's reader and by the reference reader
// (@mcap/core, through js/check.js). A recorder killed mid-run (lz4 chunks) leaves a
// file readable up to its last complete chunk.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "recording.hpp"
#include "services/record/mcap_reader.hpp"

namespace rec = tweezers::record;
namespace tt = tweezers::test;
using namespace std::chrono_literals;

namespace {

struct Recorded {
  bool ok = false;
  std::string file, expected, report;
  std::string why;
};

// The two recordings: "nocrc" (the defaults for full frames) and "crc" (zstd, --crc).
Recorded record_once(const std::string& mode) {
  Recorded out;
  const std::string dir =
      ::testing::TempDir() + "record_" + mode + "_" + std::to_string(::getpid());
  [[maybe_unused]] int rc = std::system(("mkdir -p " + dir).c_str());
  out.file = dir + "/known.mcap";
  out.expected = dir + "/expected.json";
  out.report = dir + "/report.json";
  const bool crc = mode == "crc";
  const int domain = tt::test_domain();  // the two recordings run one after the other
  const std::vector<std::string> extra =
      crc ? std::vector<std::string>{"--compression", "zstd", "--crc"}
          : std::vector<std::string>{"--compression", "auto"};
  const pid_t recorder = tt::start_process(tt::record_args(domain, out.file, extra), out.report);
  const bool ready = tt::wait_ready(out.file, 60s);
  const pid_t publisher =
      tt::start_process({tt::publisher_path(), std::to_string(domain), "150", out.expected}, "");
  const int pub_rc = tt::wait_exit(publisher, 60s);
  ::kill(recorder, SIGINT);
  const int rec_rc = tt::wait_exit(recorder, 30s);
  tt::clean_shm();
  out.ok = ready && pub_rc == 0 && rec_rc == 0;
  out.why =
      "publisher exit " + std::to_string(pub_rc) + ", recorder exit " + std::to_string(rec_rc);
  return out;
}

Recorded& recording(const std::string& mode) {
  static Recorded with_crc = record_once("crc");
  static Recorded without = record_once("nocrc");
  return mode == "crc" ? with_crc : without;
}

class Record : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(Record, RecordingOfKnownSamplesReadsBackWhole) {
  Recorded& r = recording(GetParam());
  ASSERT_TRUE(r.ok) << r.why;
  std::ifstream report_in(r.report);
  const nlohmann::json report = nlohmann::json::parse(report_in);
  EXPECT_EQ(report["dropped"].get<int>(), 0) << report.dump();
  EXPECT_EQ(report["write_error"].get<std::string>(), "");
  EXPECT_EQ(report["crc"].get<bool>(), GetParam() == "crc");
  std::ifstream expected_in(r.expected);
  const nlohmann::json expected = nlohmann::json::parse(expected_in);

  rec::McapReader reader(r.file);
  std::map<std::string, int> per_topic;
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    ++per_topic[c.topic];
    EXPECT_EQ(m.log_time, m.publish_time);
    EXPECT_GE(m.size, 4u);
    return true;
  };
  const rec::ReadResult res = reader.read(h);
  EXPECT_TRUE(res.error.empty()) << res.error;
  EXPECT_TRUE(res.data_end);
  EXPECT_TRUE(res.data_crc_ok);
  const rec::FooterCheck f = reader.check_footer();
  EXPECT_TRUE(f.present && f.summary_crc_ok);
  // Best effort (an observer's QoS) may lose a sample on a loaded machine; the recorder
  // itself must drop none (checked above) and record what it took.
  for (const auto& [topic, sent] : expected.items()) {
    EXPECT_LE(per_topic[topic], static_cast<int>(sent.size())) << topic;
    EXPECT_GE(per_topic[topic], static_cast<int>(sent.size()) * 95 / 100) << topic;
    EXPECT_EQ(per_topic[topic], report["topics"][topic]["taken"].get<int>()) << topic;
  }
  for (const auto& [id, c] : reader.channels()) {
    EXPECT_EQ(c.message_encoding, "cdr");
    EXPECT_EQ(reader.schemas().at(c.schema_id).encoding, "omgidl");
  }
}

TEST_P(Record, ReferenceMcapReaderAcceptsTheRecording) {
  const std::string js = tt::source_path("tests/record/js");
  if (std::system("node --version >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "needs node (Debian: nodejs) for the @mcap/core check";
  }
  if (std::system(("test -d " + js + "/node_modules/@mcap/core").c_str()) != 0) {
    GTEST_SKIP() << "needs " << js << "/node_modules: run scripts/setup.sh (npm ci there)";
  }
  Recorded& r = recording(GetParam());
  ASSERT_TRUE(r.ok) << r.why;
  const std::string cmd = "node " + js + "/check.js " + r.file + " " + r.expected + " " +
                          tt::source_path("idl/tweezers.idl") + " " + GetParam() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_NE(out.find(" passed, 0 failed"), std::string::npos) << out;
  std::printf("%s", out.c_str());
}

INSTANTIATE_TEST_SUITE_P(Crc, Record, ::testing::Values("crc", "nocrc"));

TEST(RecordKilled, KilledRecorderLeavesAFileReadableUpToItsLastChunk) {
  const std::string dir = ::testing::TempDir();
  const std::string file = dir + "killed_" + std::to_string(::getpid()) + ".mcap";
  const int domain = tt::test_domain() + 1;
  const pid_t recorder = tt::start_process(
      tt::record_args(domain, file, {"--chunk-kib", "256", "--compression", "lz4"}), "/dev/null");
  const pid_t publisher = tt::start_process(
      {tt::publisher_path(), std::to_string(domain), "1500", dir + "killed_expected.json"}, "");
  // Past discovery and into the stream of frames (the publisher sends 1500 at 250 Hz).
  std::this_thread::sleep_for(3s);
  ::kill(recorder, SIGKILL);
  tt::wait_exit(recorder, 10s);
  tt::wait_exit(publisher, 60s);
  tt::clean_shm();

  rec::McapReader reader(file);
  std::uint64_t last_seq = 0;
  bool in_order = true;
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    if (c.topic == "camera/frame") {
      in_order = in_order && m.sequence > last_seq;
      last_seq = m.sequence;
    }
    return true;
  };
  const rec::ReadResult res = reader.read(h);
  EXPECT_TRUE(res.error.empty()) << res.error;
  EXPECT_FALSE(res.data_end);
  EXPECT_GT(res.chunks, 0u);
  EXPECT_GT(last_seq, 0u) << "no frame made it to a complete chunk";
  EXPECT_TRUE(in_order);
  EXPECT_FALSE(reader.check_footer().present);
  std::remove(file.c_str());
}
