// Which secured topics keep Fast DDS's data-sharing, read from the shared-memory segments
// the process maps: a data-sharing writer creates its pool (/dev/shm/fast_datasharing_*)
// when it is made; a data-sharing reader makes a segment of its own and maps the matched
// writer's pool.
// With the deployment's governance camera/frame keeps data-sharing and every protected
// topic (here hand/joint_state and vision/features) does not; with the whole RTPS message
// protected (rtps_protection_kind SIGN) no topic keeps it, frames included.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "security_dirs.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

// How many mappings of each data-sharing pool this process holds.
std::map<std::string, int> datasharing_mappings() {
  std::map<std::string, int> out;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto at = line.find("/dev/shm/fast_datasharing_");
    if (at == std::string::npos) continue;
    ++out[line.substr(at + 9)];
  }
  return out;
}

// The pools that appeared between two looks.
std::map<std::string, int> added(const std::map<std::string, int>& before,
                                 const std::map<std::string, int>& after) {
  std::map<std::string, int> out;
  for (const auto& [name, n] : after) {
    const auto it = before.find(name);
    const int was = it == before.end() ? 0 : it->second;
    if (n > was) out[name] = n - was;
  }
  return out;
}

tr::NodeOptions secured(const std::string& name, const std::string& dir, int domain) {
  tr::NodeOptions o{.name = name, .domain_id = domain};
  o.deadlines.camera_rate_hz = 0.0;
  o.security = {.dir = dir};
  return o;
}

bool wait_matched(const auto& a, const auto& b, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while ((a.matched() < 1 || b.matched() < 1) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(20ms);
  }
  return a.matched() >= 1 && b.matched() >= 1;
}

std::string with_rtps_protection(const std::string& kind) {
  std::ifstream in(security_test::source_path("config/security/governance.xml"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string out_path = security_test::fresh_dir("governance_rtps_" + kind + ".xml");
  std::ofstream out(out_path);
  out << std::regex_replace(text.str(),
                            std::regex("<rtps_protection_kind>NONE</rtps_protection_kind>"),
                            "<rtps_protection_kind>" + kind + "</rtps_protection_kind>");
  return out_path;
}

}  // namespace

TEST(SecuredDataSharing, FramesKeepItProtectedTopicsDoNot) {
  const std::string dir = security_test::fresh_dir("datasharing");
  security_test::make_security(dir);
  tweezers::common::Logger log("test_security_data_sharing");
  const int domain = security_test::test_domain();

  tr::Node sim(secured("sim", dir, domain), log);
  auto before = datasharing_mappings();
  auto frames = sim.make_writer<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames);
  const auto frame_pool = added(before, datasharing_mappings());
  ASSERT_EQ(frame_pool.size(), 1u) << "the secured camera/frame writer made no data-sharing pool";

  before = datasharing_mappings();
  auto states =
      sim.make_writer<msgs::JointStatePubSubType>(tr::topics::kJointState, tr::Role::kState);
  EXPECT_TRUE(added(before, datasharing_mappings()).empty())
      << "hand/joint_state (encrypted) made a data-sharing pool";

  // Readers in other participants. The encrypted state reader and the signed features
  // reader map nothing once matched. A data-sharing reader maps the matched writer's pool
  // and makes one segment of its own (where the writer notifies it): so does the frame
  // reader.
  tr::Node tracker(secured("tracker", dir, domain), log);
  tr::Node servo(secured("servo", dir, domain), log);
  auto features_w =
      tracker.make_writer<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures);
  before = datasharing_mappings();
  auto state_reader =
      servo.make_reader<msgs::JointStatePubSubType>(tr::topics::kJointState, tr::Role::kState);
  auto features_r =
      servo.make_reader<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures);
  ASSERT_TRUE(wait_matched(states, state_reader, 60s)) << "hand/joint_state never matched";
  ASSERT_TRUE(wait_matched(features_w, features_r, 60s)) << "vision/features never matched";
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(added(before, datasharing_mappings()).empty())
      << "a protected topic's reader mapped a data-sharing segment";

  before = datasharing_mappings();
  auto frame_reader =
      tracker.make_reader<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames);
  ASSERT_TRUE(wait_matched(frames, frame_reader, 60s)) << "camera/frame never matched";
  std::this_thread::sleep_for(200ms);
  auto mapped = added(before, datasharing_mappings());
  std::string names;
  for (const auto& [name, n] : mapped) names += " " + name;
  ASSERT_EQ(mapped.count(frame_pool.begin()->first), 1u)
      << "the secured frame reader did not map the writer's pool; new:" << names;
  mapped.erase(frame_pool.begin()->first);
  EXPECT_EQ(mapped.size(), 1u) << "want one segment of the frame reader's own; new:" << names;
}

TEST(SecuredDataSharing, RtpsProtectionTurnsItOffForFramesToo) {
  const std::string dir = security_test::fresh_dir("datasharing_rtps_sign");
  security_test::make_security(dir, "--governance " + with_rtps_protection("SIGN"));
  tweezers::common::Logger log("test_security_data_sharing");
  tr::Node sim(secured("sim", dir, security_test::test_domain() + 1), log);
  const auto before = datasharing_mappings();
  auto frames = sim.make_writer<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames);
  EXPECT_TRUE(added(before, datasharing_mappings()).empty())
      << "camera/frame kept data-sharing under rtps_protection_kind SIGN";
}
