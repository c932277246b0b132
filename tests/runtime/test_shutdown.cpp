#include <gtest/gtest.h>
#include <signal.h>

#include "runtime/shutdown.hpp"

using namespace std::chrono_literals;

TEST(ShutdownSignal, SigtermRequestsShutdown) {
  tweezers::runtime::ShutdownSignal s;
  EXPECT_FALSE(s.requested());
  EXPECT_FALSE(s.wait_for(10ms));
  kill(getpid(), SIGTERM);
  EXPECT_TRUE(s.wait_for(2s));
  EXPECT_EQ(s.signal_number(), SIGTERM);
}
