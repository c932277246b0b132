// The time-base selection of common/clock.hpp: $TWEEZERS_CLOCK parsed strictly, both
// clocks advance (reading and absolute sleeps), a bad value stops a process at start-up.
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/cli.hpp"
#include "common/clock.hpp"

namespace tc = tweezers::common;

namespace {

class ScopedEnv {
 public:
  explicit ScopedEnv(const char* value) {
    if (const char* old = std::getenv("TWEEZERS_CLOCK")) old_ = old;
    if (value) {
      setenv("TWEEZERS_CLOCK", value, 1);
    } else {
      unsetenv("TWEEZERS_CLOCK");
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv("TWEEZERS_CLOCK", old_->c_str(), 1);
    } else {
      unsetenv("TWEEZERS_CLOCK");
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::optional<std::string> old_;
};

}  // namespace

TEST(Clock, ParsesOnlyTheTwoNames) {
  EXPECT_EQ(tc::parse_time_base("monotonic"), tc::TimeBase::kMonotonic);
  EXPECT_EQ(tc::parse_time_base("tai"), tc::TimeBase::kTai);
  EXPECT_FALSE(tc::parse_time_base("TAI"));
  EXPECT_FALSE(tc::parse_time_base("realtime"));
  EXPECT_FALSE(tc::parse_time_base(" tai"));
  EXPECT_EQ(tc::clock_id(tc::TimeBase::kTai), CLOCK_TAI);
  EXPECT_EQ(tc::clock_id(tc::TimeBase::kMonotonic), CLOCK_MONOTONIC);
  EXPECT_STREQ(tc::time_base_name(tc::TimeBase::kTai), "tai");
}

TEST(Clock, EnvironmentDefaultsToMonotonicAndRefusesUnknownValues) {
  {
    ScopedEnv e(nullptr);
    EXPECT_EQ(tc::time_base_from_env(), tc::TimeBase::kMonotonic);
  }
  {
    ScopedEnv e("");
    EXPECT_EQ(tc::time_base_from_env(), tc::TimeBase::kMonotonic);
  }
  {
    ScopedEnv e("tai");
    EXPECT_EQ(tc::time_base_from_env(), tc::TimeBase::kTai);
  }
  {
    ScopedEnv e("ptp");
    try {
      (void)tc::time_base_from_env();
      FAIL() << "'ptp' was accepted";
    } catch (const tc::ClockError& err) {
      const std::string what = err.what();
      EXPECT_NE(what.find("TWEEZERS_CLOCK"), std::string::npos) << what;
      EXPECT_NE(what.find("'ptp'"), std::string::npos) << what;
    }
  }
}

TEST(Clock, BothClocksAdvanceAndSleepAbsolutely) {
  for (const tc::TimeBase base : {tc::TimeBase::kMonotonic, tc::TimeBase::kTai}) {
    SCOPED_TRACE(tc::time_base_name(base));
    const std::uint64_t t0 = tc::now_ns(base);
    EXPECT_GT(t0, 0u);
    const std::uint64_t deadline = t0 + 20'000'000ULL;
    tc::sleep_until_ns(tc::clock_id(base), deadline);
    const std::uint64_t t1 = tc::now_ns(base);
    EXPECT_GE(t1, deadline);                // never woken early
    EXPECT_LT(t1 - t0, 10'000'000'000ULL);  // and it did wake (loose: a loaded machine)
  }
  // TAI is REALTIME plus a small offset (0 without PTP, 37 s with it): far from
  // CLOCK_MONOTONIC's seconds since boot, which is the point of choosing it across hosts.
  timespec rt{};
  clock_gettime(CLOCK_REALTIME, &rt);
  const auto tai_s = static_cast<long long>(tc::now_ns(tc::TimeBase::kTai) / 1'000'000'000ULL);
  EXPECT_LE(std::llabs(tai_s - static_cast<long long>(rt.tv_sec)), 100);
}

// The process-wide choice is made once, in a fresh process (a death-test child), so these
// run in their own processes and do not fix the time base of this one.
TEST(ClockDeathTest, BadValueEndsTheProcessAtFirstUse) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ScopedEnv e("monotnic");
  EXPECT_EXIT((void)tc::monotonic_ns(), testing::ExitedWithCode(2),
              "TWEEZERS_CLOCK='monotnic' is not one of");
}

TEST(ClockDeathTest, CliParseRefusesABadValue) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ScopedEnv e("boot");
  EXPECT_EXIT(
      {
        tc::Cli cli("tool", "a tool");
        const char* argv[] = {"tool"};
        std::exit(cli.parse(1, argv).value_or(0) == 2 ? 2 : 0);
      },
      testing::ExitedWithCode(2), "tool: .TWEEZERS_CLOCK='boot'");
}

TEST(ClockDeathTest, ProcessTimeBaseFollowsTheEnvironment) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ScopedEnv e("tai");
  EXPECT_EXIT(
      {
        const bool tai =
            tc::process_time_base() == tc::TimeBase::kTai && tc::process_clock_id() == CLOCK_TAI;
        const std::uint64_t a = tc::monotonic_ns();
        tc::sleep_until_ns(a + 1'000'000ULL);
        const bool advanced = tc::monotonic_ns() >= a + 1'000'000ULL;
        std::exit(tai && advanced ? 3 : 4);
      },
      testing::ExitedWithCode(3), "");
}
