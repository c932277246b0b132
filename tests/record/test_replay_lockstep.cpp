// Deterministic replay: a lockstep trial's camera/frame, hand/joint_state and system/trial
// are recorded, replayed in lockstep into a fresh tracker and servo, and what they send
// back equals what the recorded run's tracker and servo sent, bit for bit, apart from the
// stamps those two hops write from the wall clock (features_pub_ns, processing_ns,
// command_pub_ns) and the servo's incarnation (drawn afresh at each start): every other byte of
// each vision/features and hand/joint_command payload is compared, for every frame both recordings
// hold (both recorders read best effort, so one may lose a sample on a loaded machine; at least 95%
// must pair).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "msgs/tweezersPubSubTypes.h"
#include "recording.hpp"
#include "services/record/cdr.hpp"
#include "services/record/mcap_reader.hpp"

namespace rec = tweezers::record;
namespace tt = tweezers::test;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

// Payloads per topic, keyed by (frame_seq, how many times that seq was seen before).
using Keyed = std::map<std::pair<std::uint64_t, int>, std::vector<std::uint8_t>>;

template <class PST>
std::vector<std::uint8_t> canonical(const std::uint8_t* data, std::size_t n, std::uint64_t& seq) {
  PST type;
  auto s = std::make_unique<typename PST::type>();
  if (!rec::from_cdr(type, data, n, *s)) return {};
  seq = s->trace().frame_seq();
  s->trace().features_pub_ns(0);
  s->trace().command_pub_ns(0);
  if constexpr (std::is_same_v<PST, msgs::FeaturesPubSubType>) s->processing_ns(0);
  if constexpr (std::is_same_v<PST, msgs::JointCommandPubSubType>) s->incarnation(0);
  std::vector<std::uint8_t> out(rec::max_cdr_size<PST>());
  std::size_t size = 0;
  if (!rec::to_cdr(type, *s, out.data(), out.size(), size)) return {};
  out.resize(size);
  return out;
}

std::map<std::string, Keyed> read_answers(const std::string& file) {
  std::map<std::string, Keyed> out;
  std::map<std::string, std::map<std::uint64_t, int>> times;
  rec::McapReader reader(file);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    std::uint64_t seq = 0;
    std::vector<std::uint8_t> bytes;
    if (c.topic == "vision/features") {
      bytes = canonical<msgs::FeaturesPubSubType>(m.data, m.size, seq);
    } else if (c.topic == "hand/joint_command") {
      bytes = canonical<msgs::JointCommandPubSubType>(m.data, m.size, seq);
    } else {
      return true;
    }
    EXPECT_FALSE(bytes.empty()) << c.topic << " payload did not decode";
    out[c.topic][{seq, times[c.topic][seq]++}] = std::move(bytes);
    return true;
  };
  const rec::ReadResult r = reader.read(h);
  EXPECT_TRUE(r.error.empty()) << file << ": " << r.error;
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The recorded pipeline's QoS with 32 frames in the frame writer's data-sharing pool
// instead of 4: the recorder's best-effort frame reader then has slack enough never to
// lose a lockstep frame on a 2-core machine (docs/known-limits.md), which replay needs.
// "" when the profile is not where the project's file keeps it.
std::string deep_frame_pool_qos(const std::string& qos, const std::string& dir) {
  std::string xml = slurp(qos);
  const std::string four = "<depth>4</depth>";
  const std::size_t at = xml.find("\"frames_writer\"");
  const std::size_t depth = at == std::string::npos ? at : xml.find(four, at);
  if (depth == std::string::npos) return "";
  xml.replace(depth, four.size(), "<depth>32</depth>");
  const std::string path = dir + "qos_deep_frame_pool.xml";
  std::ofstream(path) << xml;
  return path;
}

// The tracker's and the servo's answers in run.mcap and replayed.mcap, frame by frame
// (frames: how many the recording holds).
void compare_answers(const std::string& dir, std::size_t frames) {
  auto recorded = read_answers(dir + "run.mcap");
  auto replayed = read_answers(dir + "replayed.mcap");
  for (const char* topic : {"vision/features", "hand/joint_command"}) {
    const Keyed& a = recorded[topic];
    const Keyed& b = replayed[topic];
    EXPECT_GT(a.size(), 50u) << topic << ": too short a trial to say anything";
    // Both recorders read best effort (an observer's QoS), so either may lose a sample
    // on a loaded machine: every pair both hold must be equal, and nearly all must pair.
    int differ = 0;
    std::size_t compared = 0;
    for (const auto& [key, bytes] : a) {
      const auto it = b.find(key);
      if (it == b.end()) continue;
      ++compared;
      if (it->second != bytes && differ++ < 3) {
        ADD_FAILURE() << topic << " frame " << key.first << " differs";
      }
    }
    EXPECT_EQ(differ, 0) << topic;
    EXPECT_GE(compared, frames * 95 / 100) << topic << ": " << a.size() << " recorded, " << b.size()
                                           << " replayed, " << frames << " frames";
  }
}

}  // namespace

TEST(Replay, LockstepReplayGivesBackTheRecordedFeaturesAndCommands) {
  const std::string dir = ::testing::TempDir() + "replay_" + std::to_string(::getpid()) + "/";
  [[maybe_unused]] int rc = std::system(("mkdir -p " + dir).c_str());
  const int rec_domain = tt::test_domain(), play_domain = tt::test_domain() + 1;
  const std::string qos = tt::source_path("config/qos/tweezers.xml");
  const std::string recorded_qos = deep_frame_pool_qos(qos, dir);
  ASSERT_FALSE(recorded_qos.empty()) << qos << ": no frames_writer profile with a depth of 4";

  // 1. A lockstep trial, recorded.
  const pid_t recorder = tt::start_process(
      tt::record_args(rec_domain, dir + "run.mcap",
                      {"--topics",
                       "camera/frame,hand/joint_state,system/trial,vision/features,"
                       "hand/joint_command",
                       // Every frame must be in the file: the copy keeps up with a
                       // pipeline at SCHED_FIFO, the queue holds the whole trial.
                       "--rt-priority", "95", "--queue-frames", "512"}),
      dir + "run_report.json");
  ASSERT_TRUE(tt::wait_ready(dir + "run.mcap", 60s)) << "the recorder did not come up";
  const pid_t trials = tt::start_process(
      {tt::bin_path("tweezers-trials"), "--scenario", "plane_slide", "--trials", "1", "--seed", "3",
       "--json", "--domain", std::to_string(rec_domain), "--out", dir + "trials", "--launch",
       tt::source_path("config/launch/sim.yaml"), "--qos", recorded_qos},
      dir + "trials.json");
  ASSERT_EQ(tt::wait_exit(trials, 240s), 0) << slurp(dir + "trials.json");
  ::kill(recorder, SIGINT);
  ASSERT_EQ(tt::wait_exit(recorder, 30s), 0);
  const nlohmann::json run_report = nlohmann::json::parse(slurp(dir + "run_report.json"));
  ASSERT_EQ(run_report["dropped"].get<int>(), 0) << run_report.dump();
  // Replay can only give back what the recording holds: every frame the tracker answered.
  ASSERT_EQ(run_report["topics"]["camera/frame"]["taken"],
            run_report["topics"]["vision/features"]["taken"])
      << "the recorder missed frames (matched the simulator's writer late?): " << run_report.dump();

  // 2. A fresh tracker and servo on another domain, their answers recorded, fed by replay.
  const std::vector<std::string> node_args = {
      "--domain", std::to_string(play_domain), "--camera-rate", "0", "--qos", qos};
  auto with = [&](std::vector<std::string> a) {
    a.insert(a.end(), node_args.begin(), node_args.end());
    return a;
  };
  const pid_t tracker = tt::start_process(with({tt::bin_path("tweezers-tracker"), "--config",
                                                tt::source_path("config/services/tracker.yaml")}),
                                          "");
  const pid_t servo = tt::start_process(with({tt::bin_path("tweezers-servo"), "--config",
                                              tt::source_path("config/services/servo.yaml")}),
                                        "");
  const pid_t answers =
      tt::start_process(tt::record_args(play_domain, dir + "replayed.mcap",
                                        {"--topics", "vision/features,hand/joint_command"}),
                        dir + "replayed_report.json");
  ASSERT_TRUE(tt::wait_ready(dir + "replayed.mcap", 60s)) << "the recorder did not come up";
  const pid_t replay =
      tt::start_process(with({tt::bin_path("tweezers-replay"), dir + "run.mcap", "--lockstep",
                              "--json", "--topics", "camera/frame,hand/joint_state,system/trial"}),
                        dir + "replay.json");
  const int replay_rc = tt::wait_exit(replay, 240s);
  std::this_thread::sleep_for(500ms);
  ::kill(answers, SIGINT);
  const int answers_rc = tt::wait_exit(answers, 30s);
  ::kill(tracker, SIGTERM);
  ::kill(servo, SIGTERM);
  tt::wait_exit(tracker, 20s);
  tt::wait_exit(servo, 20s);
  tt::clean_shm();
  ASSERT_EQ(replay_rc, 0) << slurp(dir + "replay.json");
  ASSERT_EQ(answers_rc, 0);
  const nlohmann::json replay_report = nlohmann::json::parse(slurp(dir + "replay.json"));
  EXPECT_EQ(replay_report["lockstep_misses"].get<int>(), 0) << replay_report.dump();

  // 3. The same answers, frame by frame.
  compare_answers(dir, run_report["topics"]["camera/frame"]["taken"].get<std::size_t>());
}
