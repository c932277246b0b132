// Sources on real files written by the test: image sequences (folder, glob, colour and
// 16-bit files, a corrupt file, ROI crops, loop), a video file, a missing camera; the
// configuration; the slot clock's late and dropped counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "services/frame_grabber/config.hpp"
#include "services/frame_grabber/opencv_sources.hpp"
#include "services/frame_grabber/publisher.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::frame_grabber {
namespace {

// A 64x48 frame whose pixel (x, y) is base + x (mod 256) in every channel.
cv::Mat pattern(int base, int type = CV_8UC1) {
  cv::Mat m(48, 64, CV_8UC1);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(base + x + y);
  if (type == CV_8UC3) cv::cvtColor(m, m, cv::COLOR_GRAY2BGR);
  if (type == CV_16UC1) m.convertTo(m, CV_16U, 256.0);
  return m;
}

std::vector<std::uint8_t> buffer(std::size_t n = 64 * 48) {
  return std::vector<std::uint8_t>(n);
}

TEST(ImageSequence, FolderInNameOrderConvertedToMono8) {
  const test::TempDir dir("frame_grabber");
  ASSERT_TRUE(cv::imwrite(dir.file("b.png"), pattern(20, CV_8UC3)));  // colour
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), pattern(10)));
  ASSERT_TRUE(cv::imwrite(dir.file("c.png"), pattern(30, CV_16UC1)));  // 16 bit
  std::ofstream(dir.file("notes.txt")) << "not an image";
  ImageSequenceSource src(dir.str(), Roi{}, false);
  ASSERT_EQ(src.files().size(), 3U);
  auto out = buffer();
  FrameInfo info;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(src.grab(out, info), GrabStatus::kOk) << src.error();
    EXPECT_EQ(info.width, 64);
    EXPECT_EQ(info.height, 48);
    EXPECT_EQ(info.sensor_width, 64);
    EXPECT_EQ(info.index, static_cast<std::uint64_t>(k));
    EXPECT_GT(info.capture_ns, 0U);
    // a, b, c in order: pixel (5, 2) is base + 7.
    EXPECT_NEAR(out[2 * 64 + 5], 10 * (k + 1) + 7, 1) << "file " << k;
  }
  EXPECT_EQ(src.grab(out, info), GrabStatus::kEnd);
}

TEST(ImageSequence, GlobPatternCropAndLoop) {
  const test::TempDir dir("frame_grabber");
  ASSERT_TRUE(cv::imwrite(dir.file("f0.pgm"), pattern(0)));
  ASSERT_TRUE(cv::imwrite(dir.file("f1.pgm"), pattern(100)));
  ASSERT_TRUE(cv::imwrite(dir.file("other.png"), pattern(200)));
  ImageSequenceSource src(dir.file("f*.pgm"), Roi{8, 4, 16, 10}, true);
  ASSERT_EQ(src.files().size(), 2U);
  auto out = buffer();
  FrameInfo info;
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(src.grab(out, info), GrabStatus::kOk) << src.error();
    EXPECT_EQ(info.width, 16);
    EXPECT_EQ(info.height, 10);
    EXPECT_EQ(info.roi_x, 8);
    EXPECT_EQ(info.roi_y, 4);
    // ROI pixel (0, 0) is source pixel (8, 4); stride == ROI width.
    const int base = (k % 2) * 100;
    EXPECT_EQ(out[0], base + 12);
    EXPECT_EQ(out[1 * 16 + 3], base + 11 + 5);
  }
}

TEST(ImageSequence, CorruptFileFailsItsGrabAndTheNextOneWorks) {
  const test::TempDir dir("frame_grabber");
  ASSERT_TRUE(cv::imwrite(dir.file("0.png"), pattern(0)));
  std::ofstream(dir.file("1.png")) << "\x89PNG\r\n garbage";
  ASSERT_TRUE(cv::imwrite(dir.file("2.png"), pattern(50)));
  ImageSequenceSource src(dir.str(), Roi{}, false);
  auto out = buffer();
  FrameInfo info;
  EXPECT_EQ(src.grab(out, info), GrabStatus::kOk);
  EXPECT_EQ(src.grab(out, info), GrabStatus::kError);
  EXPECT_NE(src.error().find("1.png"), std::string::npos) << src.error();
  EXPECT_EQ(src.grab(out, info), GrabStatus::kOk);
  EXPECT_EQ(out[0], 50);
  EXPECT_EQ(src.grab(out, info), GrabStatus::kEnd);
}

TEST(ImageSequence, BadRoiTooSmallBufferAndNoFilesAreErrors) {
  const test::TempDir dir("frame_grabber");
  ASSERT_TRUE(cv::imwrite(dir.file("0.png"), pattern(0)));
  ImageSequenceSource wide(dir.str(), Roi{50, 0, 32, 10}, true);
  auto out = buffer();
  FrameInfo info;
  EXPECT_EQ(wide.grab(out, info), GrabStatus::kError);
  EXPECT_NE(wide.error().find("roi"), std::string::npos) << wide.error();
  ImageSequenceSource whole(dir.str(), Roi{}, true);
  auto small = buffer(100);
  EXPECT_EQ(whole.grab(small, info), GrabStatus::kError);
  EXPECT_NE(whole.error().find("buffer"), std::string::npos) << whole.error();
  EXPECT_THROW(ImageSequenceSource(dir.file("*.tif"), Roi{}, false), SourceError);
}

TEST(VideoFile, FramesAreReadInOrderThenEnd) {
  const test::TempDir dir("frame_grabber");
  const std::string path = dir.file("clip.avi");
  {
    cv::VideoWriter w(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30,
                      cv::Size(64, 48), true);
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 5; ++k) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(40 + 30 * k)));
  }
  CaptureSource src(CaptureSource::Kind::kVideoFile, path, Roi{0, 0, 32, 24}, false);
  auto out = buffer();
  FrameInfo info;
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(src.grab(out, info), GrabStatus::kOk) << src.error();
    EXPECT_EQ(info.width, 32);
    EXPECT_EQ(info.sensor_width, 64);
    EXPECT_NEAR(out[100], 40 + 30 * k, 3);  // JPEG: nearly exact on a flat frame
  }
  EXPECT_EQ(src.grab(out, info), GrabStatus::kEnd);
  EXPECT_THROW(CaptureSource(CaptureSource::Kind::kVideoFile, dir.file("none.avi"), Roi{}, false),
               SourceError);
}

TEST(Camera, MissingDeviceIsAClearError) {
  try {
    CaptureSource src(CaptureSource::Kind::kCamera, "/dev/video_missing_97", Roi{}, false);
    FAIL() << "opened a missing camera";
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/video_missing_97"), std::string::npos) << e.what();
  }
}

TEST(FrameGrabberConfig, ParsesResolvesAndRefuses) {
  auto parse = [](const std::string& text) {
    return parse_frame_grabber_config(common::ConfigMap::load_string(text, "/etc/fg/grab.yaml"));
  };
  const auto c = parse("source: {type: video, location: clip.avi, loop: true}\nrate_hz: 500\n");
  EXPECT_EQ(c.source.type, SourceType::kVideo);
  EXPECT_EQ(c.source.location, "/etc/fg/clip.avi");
  EXPECT_TRUE(c.source.loop);
  EXPECT_DOUBLE_EQ(c.rate_hz, 500.0);
  EXPECT_EQ(parse("source: {type: camera, location: '0'}\n").source.location, "0");
  EXPECT_THROW(parse("source: {type: gige, location: x}\n"), common::ConfigError);
  EXPECT_THROW(parse("source: {type: camera, location: '0'}\nrate: 5\n"), common::ConfigError);
  EXPECT_THROW(parse("source: {type: camera, location: '0'}\nroi: {width: 4000}\n"),
               common::ConfigError);
  EXPECT_THROW(parse("rate_hz: 5\n"), common::ConfigError);  // no source
  const auto shipped =
      load_frame_grabber_config(tweezers::test::source_path("config/services/frame_grabber.yaml"));
  EXPECT_EQ(shipped.source.type, SourceType::kImages);
  auto src = make_source(shipped.source);  // the shipped file points at real frames
  auto out = buffer(1280 * 1024);
  FrameInfo info;
  EXPECT_EQ(src->grab(out, info), GrabStatus::kOk) << src->error();
}

TEST(SlotClock, CountsLateFramesAndSkippedSlots) {
  SlotClock clock(1000, 100);  // slots [1000, 1100), [1100, 1200), ...
  auto o = clock.finish(1050);
  EXPECT_FALSE(o.late);
  EXPECT_EQ(o.dropped, 0U);
  EXPECT_EQ(o.next_slot_ns, 1100U);
  o = clock.finish(1180);  // within slot 1
  EXPECT_FALSE(o.late);
  EXPECT_EQ(o.next_slot_ns, 1200U);
  o = clock.finish(1450);  // slot 2's frame ended in slot 4: late, slots 3 and 4 skipped
  EXPECT_TRUE(o.late);
  EXPECT_EQ(o.dropped, 2U);
  EXPECT_EQ(o.next_slot_ns, 1500U);
}

}  // namespace
}  // namespace tweezers::frame_grabber
