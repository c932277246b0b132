// The timer floor runs at the launch file's top SCHED_FIFO priority.
#include <gtest/gtest.h>

#include <unistd.h>
#include <fstream>
#include <string>

#include "../test_env.hpp"
#include "common/config.hpp"
#include "services/trials/floor_priority.hpp"

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "floor_" + std::to_string(::getpid()) + "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(FloorPriority, IsTheShippedPipelinesTopPriority) {
  EXPECT_EQ(
      tweezers::trials::top_rt_priority(tweezers::test::source_path("config/launch/sim.yaml")), 90);
}

TEST(FloorPriority, IgnoresDisabledProcessesAndIsZeroWithoutAny) {
  const std::string file = write_file("mixed",
                                      "processes:\n"
                                      "  - name: a\n"
                                      "    executable: /bin/true\n"
                                      "    rt_priority: 40\n"
                                      "  - name: b\n"
                                      "    executable: /bin/true\n"
                                      "    rt_priority: 95\n"
                                      "    enabled: false\n");
  EXPECT_EQ(tweezers::trials::top_rt_priority(file), 40);
  const std::string plain = write_file("plain",
                                       "processes:\n"
                                       "  - name: a\n"
                                       "    executable: /bin/true\n");
  EXPECT_EQ(tweezers::trials::top_rt_priority(plain), 0);
}

TEST(FloorPriority, BadFileIsAnErrorNamingIt) {
  const std::string file = write_file("bad", "processes:\n  - name: a\n    rt_priority: 400\n");
  try {
    tweezers::trials::top_rt_priority(file);
    FAIL() << "a bad launch file was accepted";
  } catch (const tweezers::common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

}  // namespace
