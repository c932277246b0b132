// The nodes end to end over DDS: tweezers-frame-grabber plays the committed PNG
// sequence on camera/frame, tweezers-tracker publishes vision/features, and this test
// reads them: positions against the frames' truth, the trace chain, processing time.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/role.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_env.hpp"

extern char** environ;

namespace tweezers::tracker {
namespace {

// A process this test started, stopped (SIGTERM, by its pid) when the test ends.
class Child {
 public:
  explicit Child(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

// A valid features message of the looping sequence against its truth.
void expect_truth(const msgs::Features& f) {
  // Frame k of the looping sequence is seq_(k % 3).png (truth in test_tracker_offline).
  const auto k = static_cast<double>(f.trace().frame_seq() % 3);
  EXPECT_NEAR(f.target().u(), 300.37 - 2.0 * k, 0.2);
  EXPECT_NEAR(f.target().v(), 120.81 + k, 0.2);
  EXPECT_NEAR(f.tip().u(), 180.62 + 1.5 * k, 0.6);
  EXPECT_NEAR(f.tip().v(), 190.28, 0.6);
  EXPECT_NEAR(f.target_radius_px(), 22.4, 1.0);
  EXPECT_GT(f.target().position_sd_px(), 0.0F);
  EXPECT_LT(f.target().position_sd_px(), 1.0F);
  EXPECT_GT(f.processing_ns(), 0U);
  EXPECT_GT(f.tracker_seq(), 0U);
  EXPECT_LE(f.trace().exposure_ns(), f.trace().frame_pub_ns());
  EXPECT_LE(f.trace().frame_pub_ns(), f.trace().features_pub_ns());
}

TEST(TrackerNode, GrabberToTrackerToFeatures) {
  const std::string bin = test::env_or("TWEEZERS_BIN_DIR", "");
  if (bin.empty()) GTEST_SKIP() << "TWEEZERS_BIN_DIR not set (run through ctest)";
  const std::string src = test::source_dir();
  const std::string domain = std::to_string(test::test_domain());

  // Declared first, so it runs last: removes the shared-memory segments of the stopped
  // processes, as every DDS test here does.
  struct ShmClean {
    ~ShmClean() {
      [[maybe_unused]] const int rc = std::system("fastdds shm clean > /dev/null 2>&1");
    }
  } shm_clean;
  common::Logger log("test", common::LogLevel::kWarn);
  runtime::Node node({.name = "tracker_test", .domain_id = std::stoi(domain)}, log);
  auto features = node.make_reader<msgs::FeaturesPubSubType>(runtime::topics::kFeatures,
                                                             runtime::Role::kFeatures);
  // A filter with no confidence in its model (huge process noise, a jump restarts at once):
  // the published position is the frame's own measurement, so it can be held to
  // sub-pixel truth although the looping sequence jumps back every third frame.
  const test::TempDir dir("tracker_node");
  const std::string config =
      dir.write("tracker.yaml",
                "filter: {target_jerk_px_s3: 1.0e11, tip_jerk_px_s3: 1.0e11, jump_frames: 1}\n");
  Child tracker({bin + "/tweezers-tracker", "--config", config, "--domain", domain, "--camera-rate",
                 "200", "--log-level", "warn"});
  ASSERT_TRUE(tracker.started());
  // The shipped grabber configuration loops over tests/tracker/data at 1 kHz; 200 Hz here.
  Child grabber({bin + "/tweezers-frame-grabber", "--config",
                 src + "/config/services/frame_grabber.yaml", "--domain", domain, "--rate", "200",
                 "--camera-rate", "200", "--log-level", "warn"});
  ASSERT_TRUE(grabber.started());

  int valid = 0;
  msgs::Features f;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (valid < 20 && std::chrono::steady_clock::now() < end) {
    if (!features.wait(std::chrono::milliseconds(200))) continue;
    while (features.take(f)) {
      if (!f.target().valid() || !f.tip().valid()) continue;
      ++valid;
      expect_truth(f);
    }
  }
  EXPECT_GE(valid, 20);

  // A trial start on system/trial resets the tracker (its counter on system/diagnostics).
  auto trial = node.make_writer<msgs::TrialControlPubSubType>(runtime::topics::kTrial,
                                                              runtime::Role::kEvents);
  auto diagnostics = node.make_reader<msgs::DiagnosticsPubSubType>(runtime::topics::kDiagnostics,
                                                                   runtime::Role::kDiagnostics);
  ASSERT_TRUE(trial.wait_for_matched(1, std::chrono::seconds(10)));
  msgs::TrialControl start;
  start.trial_id(7);
  start.command(msgs::TRIAL_START);
  start.scenario("plane_slide");
  trial.write(start);
  std::uint64_t resets = 0;
  msgs::Diagnostics d;
  const auto diag_end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (resets == 0 && std::chrono::steady_clock::now() < diag_end) {
    if (!diagnostics.wait(std::chrono::milliseconds(200))) continue;
    while (diagnostics.take(d)) {
      if (d.node().to_string() != "tracker") continue;
      for (const auto& c : d.counters()) {
        if (c.name().to_string() == "tracker.trial_resets") resets = c.value();
      }
    }
  }
  EXPECT_EQ(resets, 1U) << "the tracker did not report the reset of trial 7";
}

}  // namespace
}  // namespace tweezers::tracker
