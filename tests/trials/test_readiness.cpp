// Both sides of every link, from the match counts the nodes report.
#include <gtest/gtest.h>

#include <map>

#include "services/trials/readiness.hpp"

using tweezers::trials::endpoints_from_counters;
using tweezers::trials::unready_links;
using E = tweezers::trials::Endpoint;

namespace {

// The lockstep loop: frames sim -> tracker, features tracker -> servo, commands servo -> sim.
std::vector<E> loop(int sim_frames, int tracker_frames, int servo_features) {
  return {{"sim", "w:camera/frame", sim_frames}, {"tracker", "r:camera/frame", tracker_frames},
          {"tracker", "w:vision/features", 1},   {"servo", "r:vision/features", servo_features},
          {"servo", "w:hand/joint_command", 1},  {"sim", "r:hand/joint_command", 1}};
}

}  // namespace

TEST(Readiness, ReadyWhenEveryEndpointCountsItsPeers) {
  EXPECT_EQ(unready_links(loop(1, 1, 1), {"sim", "tracker", "servo"}), "");
}

TEST(Readiness, OneSidedMatchIsNotReady) {
  // The servo's reader has not matched the tracker's writer yet (its keys are not in).
  const std::string why = unready_links(loop(1, 1, 0), {"sim", "tracker", "servo"});
  EXPECT_NE(why.find("servo r:vision/features matched 0 of 1 (tracker)"), std::string::npos) << why;
  // The sim's writer matched the monitor's reader but not yet the tracker's.
  auto with_monitor = loop(1, 1, 1);
  with_monitor.push_back({"monitor", "r:camera/frame", 1});
  const std::string why2 = unready_links(with_monitor, {"sim"});
  EXPECT_NE(why2.find("sim w:camera/frame matched 1 of 2 (tracker, monitor)"), std::string::npos)
      << why2;
}

TEST(Readiness, RequiredNodesMustReport) {
  const auto e = loop(1, 1, 1);
  const std::string why = unready_links(e, {"sim", "tracker", "servo", "hw_bridge"});
  EXPECT_EQ(why, "hw_bridge has not reported its endpoints");
  EXPECT_NE(unready_links({}, {"sim"}).find("sim has not reported"), std::string::npos);
}

TEST(Readiness, EndpointsWithoutPeersOrOfSilentNodesAreNotWaitedFor) {
  // Nobody in the graph writes hand/estop: the sim's reader of it holds nothing.
  auto e = loop(1, 1, 1);
  e.push_back({"sim", "r:hand/estop", 0});
  // More matches than reporting peers (a recorder that reports nothing) is fine.
  e.push_back({"servo", "w:servo/status", 3});
  EXPECT_EQ(unready_links(e, {"sim"}), "");
}

TEST(Readiness, EndpointsFromDiagnosticsCounters) {
  const std::map<std::string, std::uint64_t> counters = {
      {"sim matched w:camera/frame", 2},
      {"sim sim.frames_published", 900},
      {"servo matched r:vision/features", 1},
      {"servo matched x:odd", 1},
  };
  const auto e = endpoints_from_counters(counters);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].node, "servo");
  EXPECT_EQ(e[0].name, "r:vision/features");
  EXPECT_EQ(e[0].matched, 1);
  EXPECT_EQ(e[1].node, "sim");
  EXPECT_EQ(e[1].name, "w:camera/frame");
  EXPECT_EQ(e[1].matched, 2);
}

namespace tweezers::trials {
namespace {

using Gate = ReadyGate;
constexpr std::uint64_t kMs = 1'000'000;

std::vector<Endpoint> cell_up() {
  return {{"sim", "w:camera/frame", 1}, {"tracker", "r:camera/frame", 1},
          {"servo", "w:x", 1},          {"trials", "r:x", 1},
          {"tracker", "w:y", 1},        {"servo", "r:y", 1}};
}

TEST(ReadyGate, ReadyOnlyAfterTheLinksStayedUpForTheSettlingTime) {
  Gate g(1000 * kMs, {.settle_ns = 100 * kMs, .observer_grace_ns = 5000 * kMs});
  EXPECT_FALSE(g.update(cell_up(), 1010 * kMs));  // up from here
  EXPECT_FALSE(g.update(cell_up(), 1090 * kMs));
  auto down = cell_up();
  down[1].matched = 0;
  EXPECT_FALSE(g.update(down, 1100 * kMs));  // down again: the settling starts over
  EXPECT_NE(g.missing().find("tracker r:camera/frame matched 0 of 1"), std::string::npos);
  EXPECT_FALSE(g.update(cell_up(), 1120 * kMs));
  EXPECT_FALSE(g.update(cell_up(), 1210 * kMs));
  EXPECT_TRUE(g.update(cell_up(), 1220 * kMs));
  EXPECT_EQ(g.missing(), "");
}

TEST(ReadyGate, AnObserversLinkIsWaitedForOnlyUntilTheGraceEnds) {
  Gate g(0 + kMs, {.settle_ns = 10 * kMs, .observer_grace_ns = 500 * kMs});
  auto with_monitor = cell_up();
  with_monitor.push_back({"monitor", "r:camera/frame", 0});  // its handshake stalled
  EXPECT_FALSE(g.update(with_monitor, 100 * kMs));
  EXPECT_NE(g.missing().find("monitor"), std::string::npos);
  EXPECT_EQ(g.take_observer_warning(), "");
  EXPECT_FALSE(g.update(with_monitor, 600 * kMs));  // grace over: the cell is up
  EXPECT_NE(g.take_observer_warning().find("monitor r:camera/frame"), std::string::npos);
  EXPECT_TRUE(g.update(with_monitor, 620 * kMs));
  EXPECT_EQ(g.take_observer_warning(), "") << "warned once";
}

TEST(ReadyGate, TheCellsOwnLinksAreWaitedForWhateverTheGrace) {
  Gate g(kMs, {.settle_ns = 10 * kMs, .observer_grace_ns = 0});
  auto down = cell_up();
  down[5].matched = 0;  // the servo's reader
  for (std::uint64_t t = 2; t < 100; ++t) EXPECT_FALSE(g.update(down, t * 10 * kMs));
  EXPECT_NE(g.missing().find("servo r:y"), std::string::npos);
}

TEST(Readiness, CellEndpointsLeaveTheObserversOut) {
  auto all = cell_up();
  all.push_back({"monitor", "r:camera/frame", 1});
  all.push_back({"recorder", "r:y", 1});
  const auto cell = cell_endpoints(all);
  EXPECT_EQ(cell.size(), cell_up().size());
  for (const auto& e : cell) EXPECT_TRUE(e.node != "monitor" && e.node != "recorder") << e.node;
}

}  // namespace
}  // namespace tweezers::trials
