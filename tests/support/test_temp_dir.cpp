// TempDir: a directory of the test's own, its files written and read back, removed at the end.
#include "tests/support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_env.hpp"

namespace tweezers::test {
namespace {

namespace fs = std::filesystem;

TEST(TempDir, WritesFilesAndRemovesItselfWithThem) {
  fs::path kept;
  {
    TempDir dir("support");
    kept = dir.path();
    ASSERT_TRUE(fs::is_directory(kept));
    const std::string path = dir.write("a.yaml", "rate_hz: 500\n");
    EXPECT_EQ(path, (kept / "a.yaml").string());
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "rate_hz: 500\n");
    fs::create_directories(dir.file("sub/deeper"));
  }
  EXPECT_FALSE(fs::exists(kept));
}

TEST(TempDir, TwoAreNeverTheSame) {
  const TempDir a("support"), b("support");
  EXPECT_NE(a.path(), b.path());
  EXPECT_NE(a.str().find(std::to_string(::getpid())), std::string::npos);
}

TEST(TempDir, RefusesAFileItCannotWrite) {
  const TempDir dir("support");
  EXPECT_THROW(dir.write("no_such_dir/a.yaml", "x"), std::runtime_error);
}

TEST(TestEnv, DomainAndPathsComeFromTheEnvironment) {
  ASSERT_EQ(::setenv("TWEEZERS_TEST_DOMAIN", "42", 1), 0);
  EXPECT_EQ(test_domain(), 42);
  ASSERT_EQ(::setenv("TWEEZERS_BIN_DIR", "/opt/tw/bin", 1), 0);
  EXPECT_EQ(bin_path("tweezers-servo"), "/opt/tw/bin/tweezers-servo");
  ASSERT_EQ(::setenv("TWEEZERS_SOURCE_DIR", "/src", 1), 0);
  EXPECT_EQ(source_path("config/robot/hand.urdf"), "/src/config/robot/hand.urdf");
}

}  // namespace
}  // namespace tweezers::test
