// Offline mode on real files: the committed PNGs (rendered once by sim_render, truth
// below), corrupt and truncated files in the middle of a sequence, a video, and the
// tweezers-tracker executable's exit code and JSON lines.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "services/tracker/offline.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_env.hpp"
#include "tests/tracker/scene_helper.hpp"

namespace tweezers::tracker {
namespace {

namespace fs = std::filesystem;

using tweezers::test::source_dir;
std::string data(const std::string& name) {
  return source_dir() + "/tests/tracker/data/" + name;
}

// Truth of tests/tracker/data/seq_K.png (400x300, noise sigma 2, light off-axis
// (0.3, -0.4, 1)): target (300.37 - 2K, 120.81 + K) r 22.4, tip (180.62 + 1.5K, 190.28).
double target_u(std::size_t k) {
  return 300.37 - 2.0 * static_cast<double>(k);
}
double target_v(std::size_t k) {
  return 120.81 + static_cast<double>(k);
}
double tip_u(std::size_t k) {
  return 180.62 + 1.5 * static_cast<double>(k);
}
constexpr double kTipV = 190.28;

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
std::string read_bytes(const std::string& path) {
  std::string bytes(fs::file_size(path), '\0');
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
    std::fclose(f);
  }
  return bytes;
}

TEST(TrackerOffline, CommittedPngSequenceIsTrackedToSubPixel) {
  Tracker tracker(TrackerConfig{});
  std::vector<OfflineFrame> frames;
  const auto s = run_images(tracker, {data("seq_0.png"), data("seq_1.png"), data("seq_2.png")},
                            1'000'000, [&](const OfflineFrame& f) { frames.push_back(f); });
  EXPECT_EQ(s.frames, 3U);
  EXPECT_EQ(s.failed, 0U);
  ASSERT_EQ(frames.size(), 3U);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& o = frames[k].output;
    ASSERT_TRUE(frames[k].ok) << frames[k].error;
    ASSERT_TRUE(o.target.valid);
    ASSERT_TRUE(o.tip.valid);
    EXPECT_NEAR(o.target.measured_u, target_u(k), 0.15);
    EXPECT_NEAR(o.target.measured_v, target_v(k), 0.15);
    EXPECT_NEAR(o.tip.measured_u, tip_u(k), 0.5);
    EXPECT_NEAR(o.tip.measured_v, kTipV, 0.5);
    EXPECT_EQ(frames[k].stamp_ns, k * 1'000'000);
  }
  // Tracked after the first frame, not re-acquired.
  EXPECT_TRUE(frames[0].output.acquisition_ran);
  EXPECT_FALSE(frames[2].output.acquisition_ran);
  EXPECT_LT(frames[2].output.target.du, 0.0);  // moving left at 2000 px/s
}

TEST(TrackerOffline, CorruptAndTruncatedFilesAreRefusedAndTheRestIsProcessed) {
  const test::TempDir dir("tracker_offline");
  const std::string png = read_bytes(data("seq_0.png"));
  write_bytes(dir.file("truncated.png"), png.substr(0, png.size() / 3));
  std::string garbled = png;
  for (std::size_t i = 100; i < garbled.size(); i += 7) garbled[i] = static_cast<char>(i);
  write_bytes(dir.file("garbled.png"), garbled);
  write_bytes(dir.file("truncated.pgm"), "P5\n400 300\n255\n" + std::string(5000, 'x'));
  write_bytes(dir.file("text.png"), "this is not an image\n");
  Tracker tracker(TrackerConfig{});
  std::vector<OfflineFrame> frames;
  const std::vector<std::string> paths = {data("seq_0.png"),       dir.file("truncated.png"),
                                          dir.file("garbled.png"), dir.file("truncated.pgm"),
                                          dir.file("text.png"),    dir.file("missing.png"),
                                          data("seq_2.png")};
  const auto s =
      run_images(tracker, paths, 1'000'000, [&](const OfflineFrame& f) { frames.push_back(f); });
  EXPECT_EQ(s.frames, paths.size());
  EXPECT_EQ(s.failed, 5U);
  ASSERT_EQ(frames.size(), paths.size());
  EXPECT_TRUE(frames.front().ok);
  for (std::size_t i = 1; i + 1 < paths.size(); ++i) {
    EXPECT_FALSE(frames[i].ok) << paths[i];
    EXPECT_FALSE(frames[i].error.empty());
    EXPECT_EQ(frames[i].source, paths[i]);
    const std::string json = to_json(frames[i]);
    EXPECT_NE(json.find("\"ok\":false"), std::string::npos);
    EXPECT_NE(json.find(paths[i]), std::string::npos);
  }
  EXPECT_NE(frames[5].error.find("no such file"), std::string::npos);
  ASSERT_TRUE(frames.back().ok);
  EXPECT_TRUE(frames.back().output.target.valid);
  EXPECT_NEAR(frames.back().output.target.measured_u, target_u(2), 0.15);
}

// A header claiming a huge image is refused before OpenCV allocates for it (it allows
// 2^30 pixels by default): a 65535 x 65535 PNG header, a 100000 x 100000 PGM.
TEST(TrackerOffline, OversizedHeadersAreRefusedBeforeDecoding) {
  Tracker tracker(TrackerConfig{});
  std::string png = read_bytes(data("seq_0.png"));
  ASSERT_GE(png.size(), 24u);
  for (int i = 16; i < 24; ++i) png[static_cast<std::size_t>(i)] = (i % 4 < 2) ? '\0' : '\xff';
  OfflineFrame f;
  const auto* p = reinterpret_cast<const std::uint8_t*>(png.data());
  process_encoded(tracker, std::span<const std::uint8_t>(p, png.size()), 1000, f);
  EXPECT_FALSE(f.ok);
  EXPECT_NE(f.error.find("the header says 65535x65535"), std::string::npos) << f.error;

  const std::string pgm = "P5\n# a comment\n100000 100000\n255\n" + std::string(64, 'x');
  OfflineFrame g;
  const auto* q = reinterpret_cast<const std::uint8_t*>(pgm.data());
  process_encoded(tracker, std::span<const std::uint8_t>(q, pgm.size()), 1000, g);
  EXPECT_FALSE(g.ok);
  EXPECT_NE(g.error.find("100000x100000, larger than"), std::string::npos) << g.error;

  // The committed frame (1280 x 1024) still passes the check and is tracked.
  const std::string ok = read_bytes(data("seq_0.png"));
  OfflineFrame h;
  const auto* r = reinterpret_cast<const std::uint8_t*>(ok.data());
  process_encoded(tracker, std::span<const std::uint8_t>(r, ok.size()), 1000, h);
  EXPECT_TRUE(h.ok) << h.error;
}

TEST(TrackerOffline, VideoFileIsTrackedFrameByFrame) {
  const test::TempDir dir("tracker_offline");
  const std::string path = dir.file("clip.avi");
  sim_render::Renderer renderer(testing::sensor(2.0, 3, 320, 240));
  {
    // OpenCV's own MJPEG writer: present in every build, unlike the FFmpeg codecs.
    cv::VideoWriter writer(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                           100.0, cv::Size(320, 240), true);
    ASSERT_TRUE(writer.isOpened());
    for (int k = 0; k < 10; ++k) {
      const auto f =
          testing::render(renderer, testing::scene(250.0 - k, 100, 20, 120, 170, k, 320, 240));
      // Colour frames: FFmpeg cannot decode this writer's single-channel MJPEG; the reader
      // converts back to mono8 anyway.
      cv::Mat bgr;
      cv::cvtColor(cv::Mat(240, 320, CV_8UC1, const_cast<std::uint8_t*>(f.pixels.data())), bgr,
                   cv::COLOR_GRAY2BGR);
      writer.write(bgr);
    }
  }
  Tracker tracker(TrackerConfig{});
  std::vector<OfflineFrame> frames;
  const auto s =
      run_video(tracker, path, 10'000'000, [&](const OfflineFrame& f) { frames.push_back(f); });
  EXPECT_EQ(s.failed, 0U);
  ASSERT_EQ(frames.size(), 10U);
  int tip_valid = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ASSERT_TRUE(frames[k].output.target.valid) << k;
    // JPEG compression: a looser bound than on lossless frames.
    EXPECT_NEAR(frames[k].output.target.measured_u, 250.0 - static_cast<double>(k), 0.3);
    if (frames[k].output.tip.valid) ++tip_valid;
  }
  // JPEG's blocks move this small point's measured end by more than the track's gate in
  // a frame or two, which are then refused (invalid, not published wrong).
  EXPECT_GE(tip_valid, 8);
  const auto missing = run_video(tracker, dir.file("none.avi"), 1, [](const OfflineFrame&) {});
  EXPECT_EQ(missing.failed, 1U);
}

TEST(TrackerOffline, ExecutableExitsNonZeroAfterABadFileButPrintsEveryFrame) {
  const char* bin = std::getenv("TWEEZERS_BIN_DIR");
  if (bin == nullptr) GTEST_SKIP() << "TWEEZERS_BIN_DIR not set (run through ctest)";
  const test::TempDir dir("tracker_offline");
  write_bytes(dir.file("bad.png"), "not a png");
  const std::string out = dir.file("out.jsonl");
  const std::string cmd = std::string(bin) + "/tweezers-tracker --config " + source_dir() +
                          "/config/services/tracker.yaml --json --image " + data("seq_0.png") +
                          " " + dir.file("bad.png") + " " + data("seq_1.png") + " > " + out +
                          " 2> " + dir.file("err.txt");
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  std::ifstream in(out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_NE(lines[0].find("\"ok\":true"), std::string::npos);
  EXPECT_NE(lines[1].find("\"ok\":false"), std::string::npos);
  EXPECT_NE(lines[2].find("\"ok\":true"), std::string::npos);
  EXPECT_NE(read_bytes(dir.file("err.txt")).find("bad.png"), std::string::npos);

  const std::string ok_cmd = std::string(bin) + "/tweezers-tracker --config " + source_dir() +
                             "/config/services/tracker.yaml --json --image " + data("seq_0.png") +
                             " > /dev/null";
  const int ok = std::system(ok_cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(ok), 0);
}

TEST(TrackerOffline, ADirectoryGivenAsAnImageOrVideoIsNamedAsOne) {
  const test::TempDir dir("tracker_offline");
  fs::create_directories(dir.file("frames.png"));
  Tracker tracker(TrackerConfig{});
  std::vector<OfflineFrame> frames;
  const auto sink = [&](const OfflineFrame& f) { frames.push_back(f); };
  run_images(tracker, {dir.file("frames.png")}, 1'000'000, sink);
  run_video(tracker, dir.str(), 1'000'000, sink);
  ASSERT_EQ(frames.size(), 2U);
  for (const auto& f : frames) {
    EXPECT_FALSE(f.ok);
    EXPECT_EQ(f.error, "a directory, not a file") << f.source;
  }
}

}  // namespace
}  // namespace tweezers::tracker
