// run_main: the body's own exit code passes through; each kind of exception becomes its
// exit code and one error line naming what went wrong.
#include "common/run_main.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "common/cli.hpp"
#include "common/config.hpp"

namespace tweezers::common {
namespace {

// Runs body through the program-name overload and returns {exit code, stderr}.
std::pair<int, std::string> run_named(const std::function<int()>& body, ExitCodes codes = {}) {
  ::testing::internal::CaptureStderr();
  const int rc = run_main("tweezers-x", codes, body);
  return {rc, ::testing::internal::GetCapturedStderr()};
}

TEST(RunMain, TheBodysCodePassesThroughSilently) {
  const auto [rc, err] = run_named([] { return 0; });
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(err, "");
  EXPECT_EQ(run_named([] { return 3; }).first, 3);
}

TEST(RunMain, EachKindOfErrorHasItsCode) {
  const auto usage = run_named([]() -> int { throw CliError("--count must not be negative"); });
  EXPECT_EQ(usage.first, 2);
  EXPECT_EQ(usage.second, "tweezers-x: --count must not be negative\n");
  const auto config = run_named([]() -> int { throw ConfigError("a.yaml:3: rate_hz: too big"); });
  EXPECT_EQ(config.first, 1);
  EXPECT_EQ(config.second, "tweezers-x: a.yaml:3: rate_hz: too big\n");
  const auto failure = run_named([]() -> int { throw std::runtime_error("no camera"); });
  EXPECT_EQ(failure.first, 1);
  EXPECT_EQ(failure.second, "tweezers-x: no camera\n");
}

TEST(RunMain, ANonStandardExceptionIsAFailureNotACrash) {
  const auto [rc, err] = run_named([]() -> int { throw 42; });
  EXPECT_EQ(rc, 1);
  EXPECT_NE(err.find("not a std::exception"), std::string::npos) << err;
}

TEST(RunMain, ExitCodesCanBeChosenPerProgram) {
  const ExitCodes codes{.usage = 5, .config = 6, .failure = 7};
  EXPECT_EQ(run_named([]() -> int { throw CliError("u"); }, codes).first, 5);
  EXPECT_EQ(run_named([]() -> int { throw ConfigError("c"); }, codes).first, 6);
  EXPECT_EQ(run_named([]() -> int { throw std::logic_error("f"); }, codes).first, 7);
}

TEST(RunMain, ThroughALoggerTheLineIsTheLoggersErrorLine) {
  const Logger log("tool");
  ::testing::internal::CaptureStderr();
  const int rc = run_main(log, []() -> int { throw CliError("--rate: not a number"); });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("[error] tool: --rate: not a number"), std::string::npos) << err;
  EXPECT_EQ(err.back(), '\n');
}

}  // namespace
}  // namespace tweezers::common
