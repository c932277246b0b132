// Payloads lent to the writer (write_borrowed, the recorder's frames): written from the
// caller's buffers into uncompressed chunks, each pin handed back exactly once and only
// after the chunk holding it is on disk; copied and handed back at once when chunks are
// compressed; handed back on a throw too. With WriterOptions::crc off the chunk and data
// section CRCs are 0 (MCAP: not computed) and the file reads back whole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "services/record/mcap_bytes.hpp"
#include "services/record/mcap_reader.hpp"
#include "services/record/mcap_writer.hpp"

namespace rec = tweezers::record;

namespace {

struct Lender {
  std::map<const void*, int> released;  // pin -> times handed back
  static void release(void* self, const void* pin) noexcept {
    ++static_cast<Lender*>(self)->released[pin];
  }
  std::size_t outstanding(std::size_t lent) const { return lent - released.size(); }
};

std::vector<std::uint8_t> payload(std::uint32_t i) {
  const std::size_t n = i % 3 == 0 ? 20000 + i : 40 + i;  // every third one large
  std::vector<std::uint8_t> p(n);
  for (std::size_t k = 0; k < n; ++k) p[k] = static_cast<std::uint8_t>((i * 13 + k) % 253);
  return p;
}

std::vector<char> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::uint64_t le(const std::vector<char>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]))
         << (8 * i);
  return v;
}

// The CRC fields of every Chunk and of DataEnd, walking the records from the magic.
std::vector<std::uint64_t> crc_fields(const std::vector<char>& b) {
  std::vector<std::uint64_t> crcs;
  for (std::size_t at = 8; at + 9 <= b.size();) {
    const auto op = static_cast<unsigned char>(b[at]);
    const std::uint64_t len = le(b, at + 1, 8);
    if (op == 0x06) crcs.push_back(le(b, at + 9 + 24, 4));
    if (op == 0x0F) {
      crcs.push_back(le(b, at + 9, 4));
      break;
    }
    at += 9 + len;
  }
  return crcs;
}

struct Written {
  std::string path;
  std::vector<std::vector<std::uint8_t>> payloads;  // the lent ones stay alive here
  Lender lender;
  std::size_t lent = 0;
  std::size_t max_outstanding = 0;
};

void write_lent(Written& w, rec::Compression c, bool crc, int n) {
  rec::WriterOptions o;
  o.compression = c;
  o.chunk_size = 64 << 10;
  o.crc = crc;
  o.max_borrowed = 2;
  rec::McapWriter mw(w.path, o);
  mw.set_release(&Lender::release, &w.lender);
  const auto s = mw.add_schema("demo::A", "omgidl", "module demo { struct A { long x; }; };");
  const auto ch = mw.add_channel(s, "a/topic", "cdr");
  for (int i = 0; i < n; ++i) {
    w.payloads.push_back(payload(static_cast<std::uint32_t>(i)));
  }
  for (int i = 0; i < n; ++i) {
    const auto& p = w.payloads[static_cast<std::size_t>(i)];
    const auto seq = static_cast<std::uint32_t>(i);
    if (p.size() > 1000) {
      mw.write_borrowed(ch, seq, 1000 + seq, 1000 + seq, p.data(), p.size(), &p);
      ++w.lent;
      w.max_outstanding = std::max(w.max_outstanding, w.lender.outstanding(w.lent));
    } else {
      mw.write(ch, seq, 1000 + seq, 1000 + seq, p.data(), p.size());
    }
  }
  mw.close();
}

int wrong_payloads(const Written& w, std::uint64_t& messages, rec::ReadResult& r) {
  int wrong = 0;
  rec::McapReader reader(w.path);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo&, const rec::MessageView& m) {
    const auto& p = w.payloads.at(m.sequence);
    if (m.size != p.size() || !std::equal(p.begin(), p.end(), m.data)) ++wrong;
    ++messages;
    return true;
  };
  r = reader.read(h);
  return wrong;
}

}  // namespace

class McapBorrowed : public ::testing::TestWithParam<bool> {};

TEST_P(McapBorrowed, LentPayloadsAreWrittenWholeAndEachPinComesBackOnceAfterItsChunk) {
  const bool crc = GetParam();
  Written w;
  w.path = ::testing::TempDir() + "mcap_lent_" + std::to_string(::getpid()) + (crc ? "_crc" : "");
  write_lent(w, rec::Compression::kNone, crc, 90);
  EXPECT_EQ(w.lent, 30u);
  ASSERT_EQ(w.lender.released.size(), w.lent);
  for (const auto& [pin, times] : w.lender.released) EXPECT_EQ(times, 1);
  // max_borrowed 2: a chunk closes once it holds two lent payloads.
  EXPECT_LE(w.max_outstanding, 1u);
  std::uint64_t messages = 0;
  rec::ReadResult r;
  EXPECT_EQ(wrong_payloads(w, messages, r), 0);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.data_end && r.data_crc_ok);
  EXPECT_EQ(messages, 90u);
  const std::vector<std::uint64_t> crcs = crc_fields(slurp(w.path));
  ASSERT_GT(crcs.size(), 2u);  // chunks and DataEnd
  for (const std::uint64_t c : crcs) {
    if (crc) {
      EXPECT_NE(c, 0u);
    } else {
      EXPECT_EQ(c, 0u);
    }
  }
  std::remove(w.path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Crc, McapBorrowed, ::testing::Values(false, true));

TEST(McapBorrowedCompressed, LentPayloadsAreCopiedAndComeBackAtOnce) {
  Written w;
  w.path = ::testing::TempDir() + "mcap_lent_lz4_" + std::to_string(::getpid());
  write_lent(w, rec::Compression::kLz4, true, 30);
  EXPECT_EQ(w.lent, 10u);
  EXPECT_EQ(w.max_outstanding, 0u);
  std::uint64_t messages = 0;
  rec::ReadResult r;
  EXPECT_EQ(wrong_payloads(w, messages, r), 0);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(messages, 30u);
  std::remove(w.path.c_str());
}

TEST(McapBorrowedErrors, APinComesBackWhenTheWriteThrows) {
  const std::string path = ::testing::TempDir() + "mcap_lent_bad_" + std::to_string(::getpid());
  for (const rec::Compression c : {rec::Compression::kNone, rec::Compression::kZstd}) {
    Lender lender;
    rec::WriterOptions o;
    o.compression = c;
    rec::McapWriter mw(path, o);
    mw.set_release(&Lender::release, &lender);
    const std::vector<std::uint8_t> p(100, 1);
    EXPECT_THROW(mw.write_borrowed(7, 0, 1, 1, p.data(), p.size(), &p), rec::McapError);
    EXPECT_EQ(lender.released[&p], 1);
    mw.close();
  }
  std::remove(path.c_str());
}
