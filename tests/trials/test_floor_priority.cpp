// The timer floor runs at the launch file's top SCHED_FIFO priority.
#include <gtest/gtest.h>

#include <string>

#include "common/config.hpp"
#include "services/trials/floor_priority.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_env.hpp"

namespace {

TEST(FloorPriority, IsTheShippedPipelinesTopPriority) {
  EXPECT_EQ(
      tweezers::trials::top_rt_priority(tweezers::test::source_path("config/launch/sim.yaml")), 90);
}

TEST(FloorPriority, IgnoresDisabledProcessesAndIsZeroWithoutAny) {
  const tweezers::test::TempDir dir("floor");
  const std::string file = dir.write("mixed.yaml",
                                     "processes:\n"
                                     "  - name: a\n"
                                     "    executable: /bin/true\n"
                                     "    rt_priority: 40\n"
                                     "  - name: b\n"
                                     "    executable: /bin/true\n"
                                     "    rt_priority: 95\n"
                                     "    enabled: false\n");
  EXPECT_EQ(tweezers::trials::top_rt_priority(file), 40);
  const std::string plain = dir.write("plain.yaml",
                                      "processes:\n"
                                      "  - name: a\n"
                                      "    executable: /bin/true\n");
  EXPECT_EQ(tweezers::trials::top_rt_priority(plain), 0);
}

TEST(FloorPriority, BadFileIsAnErrorNamingIt) {
  const tweezers::test::TempDir dir("floor");
  const std::string file = dir.write("bad.yaml", "processes:\n  - name: a\n    rt_priority: 400\n");
  try {
    tweezers::trials::top_rt_priority(file);
    FAIL() << "a bad launch file was accepted";
  } catch (const tweezers::common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

}  // namespace
