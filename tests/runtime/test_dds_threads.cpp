// --dds-threads: a node made in a SCHED_FIFO thread leaves the threads its participant
// starts (Fast DDS's timer and transport receive threads) at normal scheduling with
// `normal`, gives the receive threads alone the thread's policy with `receive` (the
// default), and every thread with `realtime`.
#include <dirent.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <sys/syscall.h>

#include <fstream>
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
  int started = 0;       // threads the participant started
  int fifo = 0;          // of which SCHED_FIFO
  int socket_recv = 0;   // blocked in a socket receive (UDP receive threads)
  int socket_fifo = 0;   // of which SCHED_FIFO at the creating thread's priority
  int other_normal = 0;  // not in a socket receive and SCHED_OTHER (the timer among them)
};

// The system call thread tid of this process is blocked in, or -1 (running, gone).
long blocked_in(int tid) {
  std::ifstream f("/proc/self/task/" + std::to_string(tid) + "/syscall");
  std::string first;
  if (!(f >> first) || first == "running") return -1;
  return std::stol(first);
}

bool in_socket_receive(int tid) {
  // Give a just-started thread time to reach its receive call.
  for (int i = 0; i < 200; ++i) {
    const long nr = blocked_in(tid);
    if (nr == SYS_recvfrom || nr == SYS_recvmsg || nr == SYS_recvmmsg) return true;
    if (nr >= 0) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

struct Made {
  bool realtime_dds_threads = false;
  bool realtime_receive_threads = false;
  bool shared_memory = true;
};

// Makes a node in a SCHED_FIFO thread and looks at the threads that appeared.
Policies make_node_in_fifo_thread(Made m, bool& permitted) {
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
                   .realtime_dds_threads = m.realtime_dds_threads,
                   .realtime_receive_threads = m.realtime_receive_threads,
                   .shared_memory = m.shared_memory},
                  log);
    for (const int id : thread_ids()) {
      if (before.count(id)) continue;
      ++p.started;
      sched_param param{};
      const int policy = sched_getscheduler(id);
      sched_getparam(id, &param);
      if (policy == SCHED_FIFO) ++p.fifo;
      if (in_socket_receive(id)) {
        ++p.socket_recv;
        if (policy == SCHED_FIFO && param.sched_priority == 10) ++p.socket_fifo;
      } else if (policy == SCHED_OTHER) {
        ++p.other_normal;
      }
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

TEST(DdsThreads, NormalLeavesEveryParticipantThreadNormal) {
  bool permitted = false;
  const Policies p = make_node_in_fifo_thread({}, permitted);
  if (!permitted) GTEST_SKIP() << "SCHED_FIFO not permitted here (no CAP_SYS_NICE or rtprio)";
  EXPECT_GT(p.started, 2) << "a participant starts its timer and receive threads";
  EXPECT_EQ(p.fifo, 0);
}

TEST(DdsThreads, RealtimeKeepsThePolicy) {
  bool permitted = false;
  const Policies p = make_node_in_fifo_thread({.realtime_dds_threads = true}, permitted);
  if (!permitted) GTEST_SKIP() << "SCHED_FIFO not permitted here (no CAP_SYS_NICE or rtprio)";
  EXPECT_GT(p.started, 2);
  EXPECT_EQ(p.fifo, p.started);
}

// The servo's and the bridge's case: UDP only, so every sample they get comes through a
// UDP receive thread, which must run at the node's priority while the timer does not.
TEST(DdsThreads, ReceiveGivesTheUdpReceiveThreadsThePolicyAndLeavesTheTimerNormal) {
  bool permitted = false;
  const Policies p = make_node_in_fifo_thread(
      {.realtime_receive_threads = true, .shared_memory = false}, permitted);
  if (!permitted) GTEST_SKIP() << "SCHED_FIFO not permitted here (no CAP_SYS_NICE or rtprio)";
  EXPECT_GE(p.socket_recv, 1) << "a UDP participant starts its receive threads";
  EXPECT_EQ(p.socket_fifo, p.socket_recv) << "every UDP receive thread at SCHED_FIFO 10";
  EXPECT_GE(p.other_normal, 1) << "the timer thread must stay at normal scheduling";
}

// With the shared-memory transport too: the UDP receive threads get the policy, and the
// SHM transport's receive threads as well (FIFO beyond the UDP ones), the timer does not.
TEST(DdsThreads, ReceiveWithSharedMemoryAlsoRaisesTheShmReceiveThreads) {
  bool permitted = false;
  const Policies p = make_node_in_fifo_thread({.realtime_receive_threads = true}, permitted);
  if (!permitted) GTEST_SKIP() << "SCHED_FIFO not permitted here (no CAP_SYS_NICE or rtprio)";
  EXPECT_GE(p.socket_recv, 1);
  EXPECT_EQ(p.socket_fifo, p.socket_recv);
  EXPECT_GT(p.fifo, p.socket_fifo) << "the SHM transport's receive threads run FIFO too";
  EXPECT_GE(p.other_normal, 1) << "the timer thread must stay at normal scheduling";
}

TEST(DdsThreads, OptionParses) {
  auto parse = [](std::vector<const char*> argv) {
    tweezers::common::Cli cli("t", "t");
    rt::add_node_options(cli, "t", "");
    cli.parse_or_throw(static_cast<int>(argv.size()), argv.data());
    return rt::node_options(cli);
  };
  EXPECT_FALSE(parse({"t"}).realtime_dds_threads);
  EXPECT_FALSE(parse({"t"}).realtime_receive_threads) << "normal is the default";
  EXPECT_TRUE(parse({"t", "--dds-threads", "realtime"}).realtime_dds_threads);
  EXPECT_FALSE(parse({"t", "--dds-threads", "normal"}).realtime_dds_threads);
  EXPECT_FALSE(parse({"t", "--dds-threads", "normal"}).realtime_receive_threads);
  EXPECT_FALSE(parse({"t", "--dds-threads", "receive"}).realtime_dds_threads);
  EXPECT_TRUE(parse({"t", "--dds-threads", "receive"}).realtime_receive_threads);
  EXPECT_THROW(parse({"t", "--dds-threads", "fast"}), tweezers::common::CliError);
}
