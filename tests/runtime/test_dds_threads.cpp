// --dds-threads: a node made in a SCHED_FIFO thread leaves the threads its participant
// starts (Fast DDS's timer and transport receive threads) at normal scheduling by
// default, and at the thread's policy with realtime_dds_threads.
#include <dirent.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <set>
#include <string>
#include <thread>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;

namespace {

std::set<int> thread_ids() {
  std::set<int> ids;
  DIR* d = opendir("/proc/self/task");
  if (d == nullptr) return ids;
  while (dirent* e = readdir(d)) {
    if (e->d_name[0] != '.') ids.insert(std::stoi(e->d_name));
  }
  closedir(d);
  return ids;
}

struct Policies {
  int started = 0;  // threads the participant started
  int fifo = 0;     // of which SCHED_FIFO
};

// Makes a node in a SCHED_FIFO thread and looks at the threads that appeared.
Policies make_node_in_fifo_thread(bool realtime_dds_threads, bool& permitted) {
  Policies p;
  std::thread t([&] {
    sched_param fifo{};
    fifo.sched_priority = 10;
    permitted = pthread_setschedparam(pthread_self(), SCHED_FIFO, &fifo) == 0;
    if (!permitted) return;
    tweezers::common::Logger log("dds-threads-test");
    const std::set<int> before = thread_ids();
    rt::Node node({.name = "dds-threads",
                   .domain_id = tweezers::test::test_domain(),
                   .realtime_dds_threads = realtime_dds_threads},
                  log);
    for (const int id : thread_ids()) {
      if (before.count(id)) continue;
      ++p.started;
      if (sched_getscheduler(id) == SCHED_FIFO) ++p.fifo;
    }
    // The creating thread has its policy back either way.
    int policy = -1;
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
    EXPECT_EQ(policy, SCHED_FIFO);
  });
  t.join();
  return p;
}

}  // namespace

TEST(DdsThreads, ParticipantThreadsRunNormallyByDefault) {
  bool permitted = false;
  const Policies p = make_node_in_fifo_thread(false, permitted);
  if (!permitted) GTEST_SKIP() << "SCHED_FIFO not permitted here";
  EXPECT_GT(p.started, 2) << "a participant starts its timer and receive threads";
  EXPECT_EQ(p.fifo, 0);
}

TEST(DdsThreads, RealtimeKeepsThePolicy) {
  bool permitted = false;
  const Policies p = make_node_in_fifo_thread(true, permitted);
  if (!permitted) GTEST_SKIP() << "SCHED_FIFO not permitted here";
  EXPECT_GT(p.started, 2);
  EXPECT_EQ(p.fifo, p.started);
}

TEST(DdsThreads, OptionParses) {
  auto parse = [](std::vector<const char*> argv) {
    tweezers::common::Cli cli("t", "t");
    rt::add_node_options(cli, "t", "");
    cli.parse_or_throw(static_cast<int>(argv.size()), argv.data());
    return rt::node_options(cli);
  };
  EXPECT_FALSE(parse({"t"}).realtime_dds_threads);
  EXPECT_TRUE(parse({"t", "--dds-threads", "realtime"}).realtime_dds_threads);
  EXPECT_FALSE(parse({"t", "--dds-threads", "normal"}).realtime_dds_threads);
  EXPECT_THROW(parse({"t", "--dds-threads", "fast"}), tweezers::common::CliError);
}
