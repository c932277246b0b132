// FileOut, both ways of writing: the file comes out byte for byte whatever the pieces'
// sizes and alignment and wherever settle() falls (O_DIRECT's padded tail block is cut
// back and rewritten in full), and buffered it holds exactly the bytes so far after every
// settle (direct, settled bytes may still be in flight until close); an MCAP file written directly
// reads back whole; bad paths are refused naming the path.
#include <gtest/gtest.h>
#include <sys/uio.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "services/record/file_out.hpp"
#include "services/record/mcap_bytes.hpp"
#include "services/record/mcap_reader.hpp"
#include "services/record/mcap_writer.hpp"
#include "tests/support/temp_dir.hpp"

namespace rec = tweezers::record;

namespace {

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

class FileOutBoth : public ::testing::TestWithParam<rec::FileIo> {};

// Pieces from 1 byte to 3 MiB, by write() and writev(), settled at random points: the
// file on disk, read by another descriptor, equals what was written (buffered: at each
// settle; both: once closed).
TEST_P(FileOutBoth, ComesOutByteForByteWhateverThePiecesAndTheSettles) {
  tweezers::test::TempDir dir("file_out");
  const std::string path = dir.path() / "out.bin";
  rec::FileOut out(path, GetParam());
  if (GetParam() == rec::FileIo::kDirect && out.mode() != rec::FileIo::kDirect) {
    GTEST_SKIP() << "the test directory's file system refuses O_DIRECT: " << out.fallback_reason();
  }
  std::mt19937 rng(7);
  std::vector<std::uint8_t> expected;
  std::uniform_int_distribution<int> kind(0, 9);
  for (int round = 0; round < 60; ++round) {
    const int k = kind(rng);
    const std::size_t n = k < 4 ? 1 + rng() % 100 : k < 8 ? rng() % 70'000 : rng() % (3u << 20);
    std::vector<std::uint8_t> piece(n);
    for (auto& b : piece) b = static_cast<std::uint8_t>(rng());
    if (k % 2 == 0) {
      out.write(piece.data(), piece.size());
    } else {
      // The same piece in three iovecs, one of them empty.
      const std::size_t cut = n / 3;
      iovec iov[3] = {{piece.data(), cut}, {piece.data() + cut, 0}, {piece.data() + cut, n - cut}};
      out.writev(iov, 3);
    }
    expected.insert(expected.end(), piece.begin(), piece.end());
    ASSERT_EQ(out.size(), expected.size());
    if (rng() % 3 == 0 || round == 59) {
      out.settle();
      if (GetParam() == rec::FileIo::kDirect) {
        // Direct: settled bytes are on their way; the close below waits for them all.
        continue;
      }
      ASSERT_EQ(slurp(path), expected) << "round " << round;
    }
  }
  out.close();
  EXPECT_EQ(slurp(path), expected);
}

INSTANTIATE_TEST_SUITE_P(Io, FileOutBoth,
                         ::testing::Values(rec::FileIo::kBuffered, rec::FileIo::kDirect),
                         [](const auto& p) { return rec::file_io_name(p.param); });

// Direct: settle() makes the file exactly the bytes written once its requests are done,
// which close() waits for; between settles nothing partial is visible past the length.
TEST(FileOut, DirectSettledTailIsPaddedThenCutBackAndRewrittenInFull) {
  tweezers::test::TempDir dir("file_out");
  const std::string path = dir.path() / "tail.bin";
  std::vector<std::uint8_t> expected;
  {
    rec::FileOut out(path, rec::FileIo::kDirect);
    if (out.mode() != rec::FileIo::kDirect) GTEST_SKIP() << out.fallback_reason();
    for (int i = 0; i < 5; ++i) {
      std::vector<std::uint8_t> piece(1000 + 3 * i, static_cast<std::uint8_t>(0xA0 + i));
      out.write(piece.data(), piece.size());
      expected.insert(expected.end(), piece.begin(), piece.end());
      out.settle();  // an unaligned tail every time: padded, cut back, kept
    }
    out.close();
  }
  EXPECT_EQ(slurp(path), expected);
}

TEST(FileOut, APathThatCannotBeCreatedIsRefusedNamingIt) {
  for (auto io : {rec::FileIo::kBuffered, rec::FileIo::kDirect}) {
    try {
      rec::FileOut out("/nonexistent-dir/x.mcap", io);
      ADD_FAILURE() << "no error";
    } catch (const rec::McapError& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.mcap"), std::string::npos)
          << e.what();
    }
  }
}

// An MCAP file written directly, frames of 1.31 MB across many staging buffers, reads back
// with every message and payload.
TEST(FileOut, AnMcapFileWrittenDirectlyReadsBackWhole) {
  tweezers::test::TempDir dir("file_out");
  const std::string path = dir.path() / "direct.mcap";
  constexpr int kFrames = 40;
  constexpr std::size_t kFrameBytes = 1310720 + 37;
  {
    rec::WriterOptions o;
    o.compression = rec::Compression::kNone;
    o.io = rec::FileIo::kDirect;
    o.crc = true;
    rec::McapWriter w(path, o);
    if (w.io() != rec::FileIo::kDirect) GTEST_SKIP() << w.io_fallback();
    const auto s = w.add_schema("demo::Frame", "omgidl", "module demo { struct Frame {}; };");
    const auto c = w.add_channel(s, "camera/frame", "cdr");
    std::vector<std::uint8_t> p(kFrameBytes);
    for (int i = 0; i < kFrames; ++i) {
      for (std::size_t k = 0; k < p.size(); k += 4096) p[k] = static_cast<std::uint8_t>(i + k);
      w.write(c, static_cast<std::uint32_t>(i), 1000 + i, 1000 + i, p.data(), p.size());
    }
    w.close();
  }
  rec::McapReader r(path);
  int seen = 0;
  bool payloads_ok = true;
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo&, const rec::MessageView& m) {
    payloads_ok = payloads_ok && m.size == kFrameBytes &&
                  m.data[4096] == static_cast<std::uint8_t>(seen + 4096);
    ++seen;
    return true;
  };
  const rec::ReadResult res = r.read(h);
  EXPECT_FALSE(res.truncated) << res.truncation;
  EXPECT_TRUE(res.data_end);
  EXPECT_TRUE(res.data_crc_ok);
  const rec::FooterCheck footer = r.check_footer();
  EXPECT_TRUE(footer.present && footer.summary_crc_ok) << footer.error;
  EXPECT_EQ(seen, kFrames);
  EXPECT_TRUE(payloads_ok);
}

}  // namespace
