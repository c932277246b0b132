// --mlock, which the systemd units pass: the option reaches NodeOptions, and a Node
// made with it has its memory locked (as root, or with a high enough RLIMIT_MEMLOCK).
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;

using tweezers::test::test_domain;

namespace {

long locked_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmLck:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

}  // namespace

TEST(Mlock, OptionReachesNodeOptions) {
  tweezers::common::Cli cli("t", "t");
  rt::add_node_options(cli, "t", "");
  const char* without[] = {"t"};
  cli.parse_or_throw(1, without);
  EXPECT_FALSE(rt::node_options(cli).lock_memory);
  tweezers::common::Cli cli2("t", "t");
  rt::add_node_options(cli2, "t", "");
  const char* with[] = {"t", "--mlock"};
  cli2.parse_or_throw(2, with);
  EXPECT_TRUE(rt::node_options(cli2).lock_memory);
}

TEST(Mlock, NodeLocksItsMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer maps terabytes of shadow memory: mlockall cannot lock it "
                  "(the node warns and runs unlocked)";
#endif
  rlimit lim{};
  getrlimit(RLIMIT_MEMLOCK, &lim);
  if (geteuid() != 0 && lim.rlim_cur != RLIM_INFINITY)
    GTEST_SKIP() << "not root and RLIMIT_MEMLOCK is finite: mlockall would fail (and warn)";
  ASSERT_EQ(locked_kb(), 0) << "memory is locked before the node exists";
  tweezers::common::Logger log("mlock-test");
  {
    rt::Node node({.name = "mlock", .domain_id = test_domain(), .lock_memory = true}, log);
    // The participant's pools and everything mapped so far, far above a few pages.
    EXPECT_GT(locked_kb(), 1024);
  }
  munlockall();
}
