// The emulator's bad-datagram line while it runs: at once for the first, then once a
// period however many come, and nothing while none come.
#include <gtest/gtest.h>

#include "hw/emulator/error_report.hpp"

namespace tweezers::hw::emulator {
namespace {

constexpr std::uint64_t kS = 1'000'000'000;

TEST(EmulatorErrorReport, FirstAtOnceThenOncePerPeriod) {
  ErrorReport report(kS);
  ServerCounters c;
  EXPECT_FALSE(report.update(c, 1 * kS));
  c.rejected[static_cast<std::size_t>(protocol::DecodeError::kBadCrc)] = 1;
  const auto first = report.update(c, 2 * kS);
  ASSERT_TRUE(first);
  EXPECT_NE(first->find("bad datagrams: 1 (+1"), std::string::npos) << *first;
  EXPECT_NE(first->find(std::string(protocol::to_string(protocol::DecodeError::kBadCrc)) + " 1"),
            std::string::npos)
      << *first;
  // A flood within the period: no line until the period is over.
  for (int i = 0; i < 1000; ++i) {
    ++c.rejected[static_cast<std::size_t>(protocol::DecodeError::kTruncated)];
    EXPECT_FALSE(report.update(c, 2 * kS + static_cast<std::uint64_t>(i) * 1000));
  }
  const auto second = report.update(c, 3 * kS);
  ASSERT_TRUE(second);
  EXPECT_NE(second->find("bad datagrams: 1001 (+1000 in 1.0 s)"), std::string::npos) << *second;
  // Quiet: nothing more.
  EXPECT_FALSE(report.update(c, 10 * kS));
  c.wrong_model = 2;
  const auto third = report.update(c, 11 * kS);
  ASSERT_TRUE(third);
  EXPECT_NE(third->find("wrong_model 2"), std::string::npos) << *third;
  EXPECT_EQ(error_total(c), 1003U);
}

}  // namespace
}  // namespace tweezers::hw::emulator
