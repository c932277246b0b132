// tweezers-trials --video --filmstrip on the whole pipeline: one lockstep trial gives an
// MP4 that OpenCV opens again with one frame per trial frame (and the closing hold) at
// the video's size, and a filmstrip PNG of whole panels. Bad output options are refused
// before anything starts, with the directory or the codec named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "run_tool.hpp"

namespace {

constexpr const char* kScenario = "plane_slide";
constexpr int kVideoFps = 50;  // the default: the hold on the outcome is this many frames

std::string trials_command(const std::string& out_dir, const std::string& extra) {
  return bin_path("tweezers-trials") + " --scenario " + kScenario + " --trials 1 --seed 3" +
         " --domain " + std::to_string(test_domain()) + " --out " + out_dir + " --launch " +
         source_path("config/launch/sim.yaml") + " --qos " +
         source_path("config/qos/tweezers.xml") + " " + extra + " 2>&1";
}

}  // namespace

TEST(TrialsVideo, OneTrialWritesAnMp4ThatOpensAndAFilmstrip) {
  const std::string out = ::testing::TempDir() + "trials_video";
  std::filesystem::remove_all(out);
  const std::string cmd = trials_command(out, "--video --filmstrip");
  const ToolResult r = run_tool(cmd);
  ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.out;
  EXPECT_NE(r.out.find("video: 1 videos, 1 filmstrips of 1 trials"), std::string::npos) << r.out;

  std::ifstream report_file(out + "/report.json");
  ASSERT_TRUE(report_file.good()) << r.out;
  const auto report = nlohmann::json::parse(report_file);
  const int trial_frames = report["scenarios"][0]["frames"].get<int>();
  ASSERT_GT(trial_frames, 10) << report.dump();

  const std::string video = out + "/video_" + kScenario + "_000.mp4";
  cv::VideoCapture cap(video);
  ASSERT_TRUE(cap.isOpened()) << video << "\n" << r.out;
  // The sim's 1280 x 1024 frames, box-averaged by 2.
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 640);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 512);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), kVideoFps, 0.01);
  int decoded = 0;
  cv::Mat frame;
  while (cap.read(frame)) ++decoded;
  // Every trial frame the runner counted, less any the runner's reader missed (counted on
  // stderr), then the outcome held for a second.
  EXPECT_LE(decoded, trial_frames + kVideoFps) << r.out;
  EXPECT_GE(decoded, trial_frames * 8 / 10 + kVideoFps) << r.out;

  const cv::Mat strip = cv::imread(out + "/filmstrip_" + std::string(kScenario) + "_000.png");
  ASSERT_FALSE(strip.empty()) << r.out;
  // A 30 px title, then rows of 200 px panels each followed by a 4 px gap.
  EXPECT_EQ((strip.rows - 30) % 204, 0) << strip.rows;
  EXPECT_GE(strip.rows, 30 + 204);
  EXPECT_GE(strip.cols, 204 + 4);
  // The first panel is the tracker's first sight: its orange ring is there.
  int orange = 0;
  for (int y = 30; y < 230; ++y) {
    for (int x = 4; x < 204; ++x) {
      const cv::Vec3b p = strip.at<cv::Vec3b>(y, x);
      orange += p[0] < 60 && p[1] > 100 && p[1] < 180 && p[2] > 200;
    }
  }
  EXPECT_GT(orange, 10) << "no target ring in the first panel";
}

TEST(TrialsVideo, AnUnwritableDirectoryIsRefusedBeforeThePipelineStarts) {
  // /proc/self exists, and not even root creates a file in it.
  const ToolResult r = run_tool(trials_command("/proc/self", "--video"));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write into the video directory '/proc/self'"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("waiting for the pipeline"), std::string::npos) << r.out;
}

TEST(TrialsVideo, ACodecOpenCvCannotEncodeIsNamed) {
  const std::string out = ::testing::TempDir() + "trials_video_codec";
  const ToolResult r = run_tool(trials_command(out, "--video --video-codec zzzz"));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("cannot encode codec 'zzzz'"), std::string::npos) << r.out;
  const ToolResult bad = run_tool(trials_command(out, "--video --video-codec h264x"));
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--video-codec 'h264x' is not a FourCC"), std::string::npos) << bad.out;
}
