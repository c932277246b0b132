// Test helper: publishes known samples on the pipeline's topics and writes what it sent
// (the fields the checks compare) as JSON, for the recorder's tests and the reference
// reader check (js/check.js).
//
//   record_publisher DOMAIN COUNT EXPECTED.json
#include <zlib.h>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "common/clock.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"

namespace msgs = tweezers::msgs;
namespace rt = tweezers::runtime;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;

namespace {

std::string u64(std::uint64_t v) {
  return std::to_string(v);
}

nlohmann::json send_frame(rt::Writer<msgs::FramePubSubType>& w, std::uint64_t i) {
  msgs::Frame* f = w.loan();
  if (f == nullptr) return {};
  const std::uint16_t width = 64 + static_cast<std::uint16_t>(i % 8), height = 48;
  for (std::size_t k = 0; k < std::size_t{width} * height; ++k) {
    f->data()[k] = static_cast<std::uint8_t>((i * 3 + k * 7) % 256);
  }
  f->trace(msgs::Trace{});
  f->trace().frame_seq(i);
  f->trace().exposure_ns(monotonic_ns() - 100000);
  f->trace().frame_pub_ns(monotonic_ns());
  f->trial_id(77);
  f->exposure_us(250);
  f->width(width);
  f->height(height);
  f->roi_x(16);
  f->roi_y(8);
  f->sensor_width(1280);
  f->sensor_height(1024);
  const auto crc =
      static_cast<std::uint32_t>(::crc32(0, f->data().data(), std::uint32_t{width} * height));
  nlohmann::json e = {{"key", u64(i)},
                      {"fields",
                       {{"frame_seq", u64(i)},
                        {"exposure_ns", u64(f->trace().exposure_ns())},
                        {"frame_pub_ns", u64(f->trace().frame_pub_ns())},
                        {"trial_id", "77"},
                        {"exposure_us", 250},
                        {"width", width},
                        {"height", height},
                        {"roi_x", 16},
                        {"roi_y", 8},
                        {"image_crc32", crc}}}};
  if (!w.publish_loan(f)) return {};
  return e;
}

nlohmann::json send_features(rt::Writer<msgs::FeaturesPubSubType>& w, std::uint64_t i) {
  msgs::Features m;
  m.trace().frame_seq(i);
  m.trace().features_pub_ns(monotonic_ns());
  m.target().valid(true);
  m.target().u(100.25 + static_cast<double>(i));
  m.target().v(-3.5 * static_cast<double>(i));
  m.target().du(1e-3 * static_cast<double>(i));
  m.target().position_sd_px(0.375F);
  m.tip().valid(i % 2 == 0);
  m.tip().u(640.0 / static_cast<double>(i + 1));
  m.tip().dv(-0.1);
  m.tip().position_sd_px(1.25F);
  m.target_radius_px(4.5F);
  m.processing_ns(static_cast<std::uint32_t>(1000 + i));
  m.tracker_seq(i * 10);
  if (!w.write(m)) return {};
  return {{"key", u64(i)},
          {"fields",
           {{"frame_seq", u64(i)},
            {"features_pub_ns", u64(m.trace().features_pub_ns())},
            {"target_valid", true},
            {"target_u", m.target().u()},
            {"target_v", m.target().v()},
            {"target_du", m.target().du()},
            {"target_position_sd_px", 0.375},
            {"tip_valid", m.tip().valid()},
            {"tip_u", m.tip().u()},
            {"tip_dv", m.tip().dv()},
            {"tip_position_sd_px", 1.25},
            {"target_radius_px", 4.5},
            {"processing_ns", m.processing_ns()},
            {"tracker_seq", u64(m.tracker_seq())}}}};
}

nlohmann::json send_state(rt::Writer<msgs::JointStatePubSubType>& w, std::uint64_t i) {
  msgs::JointState m;
  m.last_applied().frame_seq(i > 0 ? i - 1 : 0);
  m.seq(i);
  m.stamp_ns(monotonic_ns());
  m.model_hash(0xC0FFEEu);
  m.count(11);
  m.q()[0] = 0.001 * static_cast<double>(i);
  m.q()[9] = -1.25;
  m.qdot()[3] = 2.0 + static_cast<double>(i);
  m.grip_opening(0.004);
  m.grip_force(0.75);
  m.passive_angle(-0.125);
  if (!w.write(m)) return {};
  return {{"key", u64(i)},
          {"fields",
           {{"seq", u64(i)},
            {"stamp_ns", u64(m.stamp_ns())},
            {"model_hash", 0xC0FFEEu},
            {"count", 11},
            {"applied_frame_seq", u64(m.last_applied().frame_seq())},
            {"q0", m.q()[0]},
            {"q9", -1.25},
            {"qdot3", m.qdot()[3]},
            {"grip_opening", 0.004},
            {"grip_force", 0.75},
            {"passive_angle", -0.125}}}};
}

nlohmann::json send_command(rt::Writer<msgs::JointCommandPubSubType>& w, std::uint64_t i) {
  msgs::JointCommand m;
  m.trace().frame_seq(i);
  m.trace().command_pub_ns(monotonic_ns());
  m.incarnation(0x1234567890ABCDEFULL);
  m.seq(i);
  m.model_hash(0xC0FFEEu);
  m.count(11);
  m.mode(msgs::COMMAND_VELOCITY);
  m.qdot_d()[0] = 0.5 * static_cast<double>(i);
  m.qdot_d()[15] = -7.0;
  m.q_d()[7] = 3.0e-9;
  m.grip_force(1.5);
  m.close(i % 3 == 0);
  if (!w.write(m)) return {};
  return {{"key", u64(i)},
          {"fields",
           {{"incarnation", u64(m.incarnation())},
            {"seq", u64(i)},
            {"frame_seq", u64(i)},
            {"command_pub_ns", u64(m.trace().command_pub_ns())},
            {"model_hash", 0xC0FFEEu},
            {"count", 11},
            {"mode", static_cast<int>(msgs::COMMAND_VELOCITY)},
            {"qdot_d0", m.qdot_d()[0]},
            {"qdot_d15", -7.0},
            {"q_d7", 3.0e-9},
            {"grip_force", 1.5},
            {"close", m.close()}}}};
}

nlohmann::json send_trial(rt::Writer<msgs::TrialControlPubSubType>& w, std::uint64_t id) {
  msgs::TrialControl m;
  m.trial_id(id);
  m.command(msgs::TRIAL_START);
  m.scenario("plane_slide");
  m.seed(1234567890123ULL);
  m.stamp_ns(monotonic_ns());
  if (!w.write(m)) return {};
  return {{"key", u64(id)},
          {"fields",
           {{"trial_id", u64(id)},
            {"command", static_cast<int>(msgs::TRIAL_START)},
            {"scenario", "plane_slide"},
            {"seed", "1234567890123"},
            {"stamp_ns", u64(m.stamp_ns())}}}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: record_publisher DOMAIN COUNT EXPECTED.json\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const auto count = static_cast<std::uint64_t>(std::atoll(argv[2]));
  tweezers::common::Logger log("publisher");
  rt::NodeOptions o{.name = "record-publisher", .domain_id = domain};
  o.deadlines.camera_rate_hz = 0.0;
  rt::Node node(o, log);
  auto frames = node.make_writer<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames);
  auto features =
      node.make_writer<msgs::FeaturesPubSubType>(rt::topics::kFeatures, rt::Role::kFeatures);
  auto states =
      node.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState);
  auto commands =
      node.make_writer<msgs::JointCommandPubSubType>(rt::topics::kJointCommand, rt::Role::kCommand);
  auto trials =
      node.make_writer<msgs::TrialControlPubSubType>(rt::topics::kTrial, rt::Role::kEvents);
  const bool matched = frames.wait_for_matched(1, 20s) && features.wait_for_matched(1, 5s) &&
                       states.wait_for_matched(1, 5s) && commands.wait_for_matched(1, 5s) &&
                       trials.wait_for_matched(1, 5s);
  if (!matched) {
    std::fprintf(stderr, "record_publisher: the recorder's readers did not match\n");
    return 1;
  }
  std::this_thread::sleep_for(300ms);  // the readers' side of the match settles too
  nlohmann::json sent = {{"camera/frame", nlohmann::json::array()},
                         {"vision/features", nlohmann::json::array()},
                         {"hand/joint_state", nlohmann::json::array()},
                         {"hand/joint_command", nlohmann::json::array()},
                         {"system/trial", nlohmann::json::array()}};
  const auto add = [&](const char* topic, nlohmann::json e) {
    if (!e.is_null()) sent[topic].push_back(std::move(e));
  };
  add("system/trial", send_trial(trials, 5));
  for (std::uint64_t i = 1; i <= count; ++i) {
    add("hand/joint_state", send_state(states, i));
    add("camera/frame", send_frame(frames, i));
    add("vision/features", send_features(features, i));
    add("hand/joint_command", send_command(commands, i));
    std::this_thread::sleep_for(4ms);  // a gentle 250 Hz: the test checks content, not speed
  }
  std::this_thread::sleep_for(500ms);
  std::ofstream(argv[3]) << sent.dump(1) << "\n";
  return 0;
}
