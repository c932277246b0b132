// The video's drawing, the filmstrip, the frame queue and the MP4 files, on frames drawn
// here (a grey backdrop and a bright disc), not on anything the overlay rendered itself.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/clock.hpp"
#include "services/trials/filmstrip.hpp"
#include "services/trials/frame_overlay.hpp"
#include "services/trials/frame_queue.hpp"
#include "services/trials/video_output.hpp"
#include "services/trials/video_sink.hpp"

using namespace tweezers::trials;

namespace {

// A camera-like frame: mid-grey with noise-free bright grain at (u, v).
cv::Mat scene(int w, int h, cv::Point grain, int radius = 12) {
  cv::Mat m(h, w, CV_8UC1, cv::Scalar(90));
  cv::circle(m, grain, radius, cv::Scalar(220), cv::FILLED);
  return m;
}

bool near_colour(const cv::Vec3b& p, const cv::Scalar& c, int tol = 40) {
  return std::abs(p[0] - c[0]) < tol && std::abs(p[1] - c[1]) < tol && std::abs(p[2] - c[2]) < tol;
}

// Pixels of colour c within the box.
int count_colour(const cv::Mat& bgr, const cv::Rect& box, const cv::Scalar& c) {
  int n = 0;
  const cv::Rect r = box & cv::Rect(0, 0, bgr.cols, bgr.rows);
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) n += near_colour(bgr.at<cv::Vec3b>(y, x), c);
  return n;
}

FrameState tracked(double tu, double tv, double pu, double pv) {
  FrameState s;
  s.t_s = 0.1;
  s.target = {true, tu, tv};
  s.target_radius_px = 12.0;
  s.tip = {true, pu, pv};
  s.features_known = true;
  s.servo_known = true;
  s.strategy = "upward";
  s.phase = 2;
  s.grasp = "close";
  return s;
}

}  // namespace

TEST(FrameOverlay, RingsTheTargetAndCrossesTheTipWhereTheyAre) {
  const cv::Mat gray = scene(320, 256, {200, 150});
  const cv::Mat out = draw_video_frame(gray, {}, tracked(200, 150, 100, 120), "upward  trial 0");
  ASSERT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(out.size(), gray.size());
  // The ring lies just outside the 12 px grain; the grain's own pixels stay as drawn.
  EXPECT_GT(count_colour(out, {180, 130, 41, 41}, kTargetColour), 40);
  EXPECT_EQ(out.at<cv::Vec3b>(150, 200), cv::Vec3b(220, 220, 220));
  EXPECT_GT(count_colour(out, {90, 110, 21, 21}, kTipColour), 15);
  EXPECT_EQ(count_colour(out, {150, 40, 60, 40}, kTipColour), 0) << "cross drawn elsewhere";
}

TEST(FrameOverlay, PlacementMapsSensorPointsIntoADownscaledRoi) {
  // The image is a region at (400, 300) of the sensor, box-averaged by 2.
  const Placement place{400.5, 300.5, 0.5};
  const cv::Point2d p = place.to_image(600.5, 500.5);
  EXPECT_DOUBLE_EQ(p.x, 100.0);
  EXPECT_DOUBLE_EQ(p.y, 100.0);
  const cv::Mat out =
      draw_video_frame(scene(320, 256, {100, 100}, 6), place, tracked(600.5, 500.5, 0, 0), "t");
  EXPECT_GT(count_colour(out, {80, 80, 41, 41}, kTargetColour), 20);
}

TEST(FrameOverlay, UntrackedPointsDrawNoMarkers) {
  FrameState s;
  const cv::Mat out = draw_video_frame(scene(320, 256, {200, 150}), {}, s, "plane_slide");
  EXPECT_EQ(count_colour(out, {0, 0, 320, 256}, kTargetColour), 0);
  EXPECT_EQ(count_colour(out, {0, 0, 320, 256}, kTipColour), 0);
  // The text boxes darken the top and bottom corners; the middle is the frame untouched.
  EXPECT_EQ(out.at<cv::Vec3b>(128, 160), cv::Vec3b(90, 90, 90));
  auto dark = [&](const cv::Rect& box) {
    cv::Mat g;
    cv::cvtColor(out(box), g, cv::COLOR_BGR2GRAY);
    return cv::countNonZero(g < 60);
  };
  EXPECT_GT(dark({0, 0, 60, 16}), 200) << "no title box";
  EXPECT_GT(dark({0, 240, 60, 16}), 200) << "no servo-state box";
  EXPECT_EQ(servo_text(s), "servo: no status yet; no features");
}

TEST(FrameOverlay, OutcomeIsWrittenInItsColour) {
  FrameState s = tracked(200, 150, 190, 150);
  const cv::Mat running = draw_video_frame(scene(640, 512, {200, 150}), {}, s, "t");
  s.outcome = "grasped";
  s.grasped = true;
  const cv::Mat caught = draw_video_frame(scene(640, 512, {200, 150}), {}, s, "t");
  const cv::Rect banner(160, 30, 320, 80);
  EXPECT_EQ(count_colour(running, banner, kCatchColour), 0);
  EXPECT_GT(count_colour(caught, banner, kCatchColour), 100);
  s.outcome = "flipped";
  s.grasped = false;
  const cv::Mat failed = draw_video_frame(scene(640, 512, {200, 150}), {}, s, "t");
  EXPECT_GT(count_colour(failed, banner, kFailColour), 100);
  EXPECT_EQ(servo_text(s), "upward, phase 2, grasp close");
}

TEST(FrameOverlay, RefusesAColourOrEmptyImage) {
  EXPECT_THROW(draw_video_frame(cv::Mat(), {}, {}, "t"), std::invalid_argument);
  EXPECT_THROW(draw_video_frame(cv::Mat(10, 10, CV_8UC3), {}, {}, "t"), std::invalid_argument);
}

TEST(Filmstrip, KeepsAFrameEvery33MsFromFirstSightAndEndsOnTheOutcome) {
  FilmstripOptions o;
  o.columns = 4;
  o.panel_px = 100;
  Filmstrip strip(o);
  // 500 fps; the grain enters at 0.05 s and moves right; grasped at 0.2 s.
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.002;
    const int u = 100 + i * 3;
    FrameState s = tracked(u, 200, 260, 210);
    s.t_s = t;
    s.target.valid = t >= 0.05;
    if (i == 100) {
      s.outcome = "grasped";
      s.grasped = true;
    }
    strip.offer(scene(640, 512, {u, 200}), {}, s);
  }
  ASSERT_TRUE(strip.first_sight().has_value());
  EXPECT_NEAR(*strip.first_sight(), 0.05, 1e-9);
  // 0.05 .. 0.2 s: slots at +0, 33, ..., 132 ms and the outcome's frame at +150 ms.
  EXPECT_EQ(strip.panels(), 6u);
  const cv::Mat img = strip.compose("test strip");
  // Title line, then two rows of four 100 px panels with 4 px gaps.
  EXPECT_EQ(img.cols, 4 * 104 + 4);
  EXPECT_EQ(img.rows, 30 + 2 * 104);
  // Every panel shows the grain ring (cropped round grain and tip).
  for (int k = 0; k < 6; ++k) {
    const cv::Rect panel(4 + (k % 4) * 104, 30 + (k / 4) * 104, 100, 100);
    EXPECT_GT(count_colour(img, panel, kTargetColour), 5) << "panel " << k;
    EXPECT_GT(count_colour(img, panel, kTipColour), 3) << "panel " << k;
  }
  // The last panel names the outcome in green; the empty cells stay white.
  EXPECT_GT(count_colour(img, {4 + 104, 30 + 104, 100, 100}, kCatchColour), 10);
  EXPECT_EQ(img.at<cv::Vec3b>(30 + 104 + 50, 4 + 3 * 104 + 50), cv::Vec3b(255, 255, 255));
}

TEST(Filmstrip, KeepsOnlyTheLastPanelsAndIgnoresFramesAfterTheOutcome) {
  FilmstripOptions o;
  o.max_panels = 3;
  Filmstrip strip(o);
  for (int i = 0; i <= 200; ++i) {
    FrameState s = tracked(300, 200, 280, 200);
    s.t_s = i * 0.002;
    if (i == 150) s.outcome = "dropped";
    strip.offer(scene(640, 512, {300, 200}), {}, s);
  }
  EXPECT_EQ(strip.panels(), 3u);
  const cv::Mat img = strip.compose("t");
  EXPECT_EQ(img.cols, std::max(3 * 204 + 4, img.cols));
  EXPECT_GT(count_colour(img, {4 + 2 * 204, 30, 200, 200}, kFailColour), 10);
}

TEST(Filmstrip, NothingOfferedIsAnError) {
  Filmstrip strip;
  EXPECT_THROW(strip.compose("t"), std::logic_error);
  EXPECT_THROW(Filmstrip(FilmstripOptions{.step_s = 0.0}), std::invalid_argument);
}

TEST(FrameQueue, DropsAndCountsWhenFullAndHandsFramesOverInOrder) {
  FrameQueue q(2, 16);
  FrameSlot* a = q.acquire();
  FrameSlot* b = q.acquire();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(q.acquire(), nullptr);
  EXPECT_EQ(q.dropped(), 1u);
  a->frame_seq = 1;
  b->frame_seq = 2;
  q.commit(a);
  q.commit(b);
  EXPECT_EQ(q.pop(std::chrono::milliseconds(0))->frame_seq, 1u);
  EXPECT_EQ(q.pop(std::chrono::milliseconds(0))->frame_seq, 2u);
  EXPECT_EQ(q.pop(std::chrono::milliseconds(1)), nullptr);
  q.release(a);
  EXPECT_NE(q.acquire(), nullptr);
  EXPECT_EQ(q.peak_in_use(), 2u);
}

TEST(FrameQueue, DownscaleAveragesBoxes) {
  // 4x2 image, stride 5: boxes of 2x2 average to 10 and 30 (rounded).
  const std::uint8_t src[] = {0, 20, 20, 40, 99, 20, 0, 40, 20, 99};
  std::uint8_t dst[2] = {};
  int w = 0, h = 0;
  ASSERT_TRUE(downscale_mono8(src, 4, 2, 5, 2, dst, sizeof dst, w, h));
  EXPECT_EQ(w, 2);
  EXPECT_EQ(h, 1);
  EXPECT_EQ(dst[0], 10);
  EXPECT_EQ(dst[1], 30);
  EXPECT_FALSE(downscale_mono8(src, 4, 2, 5, 1, dst, sizeof dst, w, h)) << "dst too small";
  EXPECT_EQ(downscale_factor(1280, 1024, 640, 1 << 20), 2);
  EXPECT_EQ(downscale_factor(640, 480, 640, 1 << 20), 1);
  EXPECT_EQ(downscale_factor(640, 1024, 640, 640 * 512), 2) << "too many bytes at 1";
}

TEST(VideoOutput, WritesAnMp4ThatOpensAgainWithItsFramesAndSize) {
  const std::string path = ::testing::TempDir() + "trials_video_test.mp4";
  {
    Mp4File f(path, "mp4v", 25.0, cv::Size(160, 128));
    for (int i = 0; i < 20; ++i) {
      cv::Mat bgr;
      cv::cvtColor(scene(160, 128, {20 + 5 * i, 64}), bgr, cv::COLOR_GRAY2BGR);
      f.write(bgr);
    }
    f.close();
    EXPECT_EQ(f.frames(), 20u);
  }
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 160);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 128);
  int n = 0;
  cv::Mat frame;
  while (cap.read(frame)) ++n;
  EXPECT_EQ(n, 20);
  std::filesystem::remove(path);
}

TEST(VideoOutput, UnwritableDirectoryAndUnknownCodecAreClearErrors) {
  VideoOptions o;
  o.video = true;
  o.dir = "/proc/tweezers-no-such-dir";
  try {
    check_video_output(o);
    FAIL() << "no error for " << o.dir;
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find(o.dir), std::string::npos) << e.what();
  }
  o.dir = ::testing::TempDir();
  o.codec = "zzzz";
  try {
    check_video_output(o);
    FAIL() << "no error for codec zzzz";
  } catch (const VideoError& e) {
    EXPECT_NE(std::string(e.what()).find("zzzz"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fourcc_of("h264x"), VideoError);
  o.codec = "mp4v";
  EXPECT_NO_THROW(check_video_output(o));
}

namespace {

// The DDS shell's part, played by the test: side data handed over in the video thread.
struct FakeSide {
  std::mutex mutex;
  SideData pending;
  void poll(SideData& into) {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto& [k, v] : pending.features) into.features[k] = v;
    for (auto& [k, v] : pending.status) into.status[k] = v;
    for (auto& [k, v] : pending.truth) into.truth[k] = v;
    pending = {};
  }
};

void push_frame(FrameQueue& q, std::uint64_t trial, std::uint64_t seq, cv::Point grain) {
  FrameSlot* slot = q.acquire();
  ASSERT_NE(slot, nullptr);
  const cv::Mat img = scene(160, 128, grain, 6);
  std::memcpy(slot->pixels.data(), img.data, img.total());
  slot->width = img.cols;
  slot->height = img.rows;
  slot->trial_id = trial;
  slot->frame_seq = seq;
  slot->exposure_ns = seq * 2'000'000;
  slot->arrived_ns = tweezers::common::monotonic_ns();
  q.commit(slot);
}

}  // namespace

TEST(VideoSink, OneTrialsFramesBecomeAnMp4AndAFilmstripAndStrayFramesAreCounted) {
  const std::string dir = ::testing::TempDir() + "video_sink_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  VideoOptions o;
  o.dir = dir;
  o.video = true;
  o.filmstrip = true;
  o.codec = "mp4v";
  o.fps = 10.0;
  FrameQueue q(64, 160 * 128);
  FakeSide side;
  VideoSink sink(o, q, [&](SideData& d) { side.poll(d); });
  ASSERT_TRUE(sink.begin_trial({7, "upward", 0, 42}, std::chrono::milliseconds(100)));
  EXPECT_TRUE(sink.accepting(7));
  EXPECT_FALSE(sink.accepting(8));
  // Another trial while this one's files are open is not recorded.
  EXPECT_FALSE(sink.begin_trial({8, "upward", 1, 43}, std::chrono::milliseconds(0)));
  constexpr int kFrames = 40;
  for (int i = 1; i <= kFrames; ++i) {
    const cv::Point grain(20 + 2 * i, 64);
    {
      std::lock_guard<std::mutex> lock(side.mutex);
      const TrackedPoint target{true, static_cast<double>(grain.x), 64.0};
      side.pending.features[i] = {target, {true, 100.0, 70.0}, 6.0};
      side.pending.status[i] = {7, "upward", 1, i < kFrames ? "approach" : "done"};
      side.pending.truth[i] = {
          7, i * 0.002, target, {true, 100.0, 70.0}, i == kFrames ? "grasped" : "", i == kFrames};
    }
    push_frame(q, 7, static_cast<std::uint64_t>(i), grain);
  }
  push_frame(q, 9, 99, {50, 50});  // a trial never begun
  sink.end_trial(7, "grasped", true);
  const VideoStats s = sink.stop();
  EXPECT_EQ(s.errors.size(), 0u) << (s.errors.empty() ? "" : s.errors.front());
  EXPECT_EQ(s.trials, 2u);
  EXPECT_EQ(s.trials_skipped, 1u);
  EXPECT_EQ(s.videos, 1u);
  EXPECT_EQ(s.filmstrips, 1u);
  EXPECT_EQ(s.frames_drawn, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(s.frames_late, 1u);
  EXPECT_EQ(s.frames_without_features, 0u);
  cv::VideoCapture cap(dir + "/video_upward_000.mp4");
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  cv::Mat frame;
  while (cap.read(frame)) ++n;
  EXPECT_EQ(n, kFrames + 10) << "the trial's frames and one second held on the outcome";
  const cv::Mat strip = cv::imread(dir + "/filmstrip_upward_000.png");
  ASSERT_FALSE(strip.empty());
  // 2 ms frames from first sight: panels at +0 and +33 ms and the outcome's at +78 ms.
  EXPECT_EQ(strip.rows, 30 + 204);
}
