// The dashboard's parts on plain data and real sockets on 127.0.0.1 (no DDS): the state
// the page is drawn from, the camera view's copy-and-encode, and the HTTP server with
// several clients at once (two event streams and a scraper).
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/clock.hpp"
#include "services/monitor/camera_view.hpp"
#include "services/monitor/dashboard_state.hpp"
#include "services/monitor/web_server.hpp"

namespace m = tweezers::monitor;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;

namespace {

m::Report report_at(double uptime_s, double rate_hz, std::uint64_t missed) {
  m::Report r;
  r.uptime_s = uptime_s;
  r.stamp_ns = 1'000'000'000'000ULL + static_cast<std::uint64_t>(uptime_s * 1e9);
  m::TopicReport t;
  t.topic = "vision/features";
  t.rate_hz = rate_hz;
  t.deadline_missed_period = missed;
  t.total.deadline_missed = missed;
  r.topics.push_back(t);
  m::StageReport s;
  s.stage = "end_to_end";
  s.period.count = 3;
  s.period_buckets = {0, 0, 0, 1, 2, 0, 0, 0, 0, 0, 0, 0};
  r.stages.push_back(s);
  m::NodeReport n;
  n.node = "tracker";
  n.topics.push_back({"camera/frame", false, 100, 7, 0, 1, 0, 0});
  r.nodes.push_back(n);
  m::MissLog log({"vision/features"}, 0);
  log.record(0, {1'000'000, 9'000'000, 1, 3'000'000, m::MissCause::kDeliveryLate});
  r.misses = log.summary();
  r.readers = m::ReaderMissTable{}.update(r.misses, r.nodes);
  return r;
}

bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

}  // namespace

TEST(DashboardState, KeepsABoundedHistoryAndTheLatestReport) {
  m::DashboardState state(3);
  for (int i = 1; i <= 5; ++i) state.on_report(report_at(i, 100.0 * i, i == 4 ? 9 : 0));
  const std::string snap = state.snapshot_json(monotonic_ns());
  EXPECT_NE(snap.find("\"topics\":[\"vision/features\"]"), std::string::npos) << snap;
  // Only the last three points, oldest first.
  const auto history = nlohmann::json::parse(snap).at("history");
  ASSERT_EQ(history.size(), 3u) << snap;
  EXPECT_EQ(history.front().at("uptime_s").get<double>(), 3.0) << snap;
  EXPECT_EQ(history.back().at("uptime_s").get<double>(), 5.0) << snap;
  EXPECT_NE(snap.find("\"missed\":[9]"), std::string::npos) << snap;
  EXPECT_EQ(state.versions().report, 5u);
  const std::string report = state.report_json();
  EXPECT_EQ(nlohmann::json::parse(report).at("point").at("rate_hz").at(0).get<double>(), 500.0)
      << report;
  // Per-reader misses by cause, the monitor's and each node's (the tracker's before the
  // monitor's first look: unexplained), and the monitor's misses one by one.
  const auto parsed = nlohmann::json::parse(report);
  const auto& readers = parsed.at("report").at("readers");
  ASSERT_EQ(readers.size(), 2u) << report;
  EXPECT_EQ(readers[0].at("causes").at("delivery_late").get<int>(), 1) << report;
  EXPECT_EQ(readers[1].at("reader").get<std::string>(), "tracker") << report;
  EXPECT_EQ(readers[1].at("missed").get<int>(), 7) << report;
  EXPECT_EQ(readers[1].at("causes").at("unexplained").get<int>(), 7) << report;
  const auto& recent = parsed.at("report").at("misses").at("recent");
  ASSERT_EQ(recent.size(), 1u) << report;
  EXPECT_EQ(recent[0].at("cause").get<std::string>(), "delivery_late") << report;
  EXPECT_EQ(recent[0].at("topic").get<std::string>(), "vision/features") << report;
  EXPECT_NE(report.find("\"buckets\":[0,0,0,1,2,0,0,0,0,0,0,0]"), std::string::npos) << report;
}

TEST(DashboardState, RecordsTrialsAsTheyStartAndEnd) {
  m::DashboardState state;
  state.on_report(report_at(1, 1, 0));
  const std::uint64_t now = monotonic_ns();
  state.on_trial({0, 0, 0, 0.0, -1.0}, now);  // between trials: nothing
  EXPECT_EQ(state.live_json(now).find("\"trial_id\""), std::string::npos);
  state.on_trial({7, 3, 0, 0.1, -1.0}, now);
  state.on_trial({7, 3, 0, 0.2, -1.0}, now);
  EXPECT_NE(state.live_json(now).find("\"outcome\":\"running\""), std::string::npos);
  state.on_trial({7, 3, 1, 0.3, 0.3}, now);  // grasped
  state.on_trial({7, 3, 1, 0.3, 0.3}, now);  // repeated: counted once
  state.on_trial({8, 4, 0, 0.0, -1.0}, now);
  const std::string live = state.live_json(now);
  EXPECT_NE(live.find("\"grasped\":1,"), std::string::npos) << live;
  // Newest first.
  EXPECT_LT(live.find("\"trial_id\":8"), live.find("\"trial_id\":7")) << live;
  m::ServoView s;
  s.grasp = 2;
  s.strategy = 2;
  s.contact = 1;
  s.gain = 0.5;
  state.on_servo(s, now);
  const std::string servo = state.live_json(now);
  EXPECT_NE(servo.find("\"strategy\":\"upward\""), std::string::npos) << servo;
  EXPECT_NE(servo.find("\"grasp\":\"close\",\"contact\":\"point\""), std::string::npos) << servo;
  EXPECT_STREQ(m::outcome_name(99), "unknown");
}

TEST(CameraView, CopiesOnlyWhenWatchedAndAtMostTenTimesASecond) {
  m::CameraView view(640 * 480, 10.0, 320);
  std::vector<std::uint8_t> frame(640 * 480, 40);
  const m::FrameView f{frame.data(), 640, 480, 0, 0, 11};
  std::uint64_t now = monotonic_ns();
  EXPECT_FALSE(view.offer(f, now)) << "nobody is looking: no copy";
  EXPECT_EQ(view.latest(now), nullptr);
  EXPECT_TRUE(view.offer(f, now));
  EXPECT_FALSE(view.offer(f, now + 50'000'000)) << "within 100 ms of the last copy";
  ASSERT_TRUE(wait_until([&] { return view.frames_encoded() == 1; }, 5s));
  view.on_features({true, 320.0, 240.0, 10.0f, true, 100.0, 100.0, 11});
  // The worker counts a frame encoded a moment before it lets the frame go; an offer in
  // that moment is skipped (the worker busy), so the next one is offered until taken.
  EXPECT_TRUE(wait_until([&] { return view.offer(f, now + 150'000'000); }, 5s));
  ASSERT_TRUE(wait_until([&] { return view.frames_encoded() == 2; }, 5s));
  const auto image = view.latest(monotonic_ns());
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->width, 320);  // downsampled to the width cap
  EXPECT_EQ(image->height, 240);
  EXPECT_EQ(image->frame_seq, 11u);
  ASSERT_GT(image->jpeg.size(), 100u);
  EXPECT_EQ(static_cast<unsigned char>(image->jpeg[0]), 0xFF);
  EXPECT_EQ(static_cast<unsigned char>(image->jpeg[1]), 0xD8);
  // The tracked target (green circle) and tip (red cross) are drawn over the frame, at
  // half scale: the target at (160, 120) with radius 10 * 0.5 + 3, the tip at (50, 50).
  const std::vector<uchar> bytes(image->jpeg.begin(), image->jpeg.end());
  const cv::Mat bgr = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_EQ(bgr.cols, 320);
  const cv::Vec3b ring = bgr.at<cv::Vec3b>(120, 168), tip = bgr.at<cv::Vec3b>(50, 50);
  const cv::Vec3b plain = bgr.at<cv::Vec3b>(200, 280);
  EXPECT_GT(ring[1], ring[2] + 40) << "no green ring at the target";
  EXPECT_GT(tip[2], tip[1] + 40) << "no red cross at the tip";
  EXPECT_NEAR(plain[0], plain[2], 8) << "the frame itself stays grey";
  const m::FrameView too_big{frame.data(), 2000, 2000, 0, 0, 12};
  EXPECT_FALSE(view.offer(too_big, now + 400'000'000));
}

TEST(CameraView, CopiesForAWaitingClientOnlyWhileItWaits) {
  m::CameraView view(64 * 64, 10.0, 64);
  std::vector<std::uint8_t> frame(64 * 64, 90);
  const m::FrameView f{frame.data(), 64, 64, 0, 0, 3};
  EXPECT_FALSE(view.offer(f, monotonic_ns())) << "nobody waits: no copy";
  std::thread delivery([&] {
    // Frames at 50 Hz for half a second, as a delivery thread would offer them.
    for (int i = 0; i < 25; ++i) {
      view.offer(f, monotonic_ns());
      std::this_thread::sleep_for(20ms);
    }
  });
  const auto image = view.next_after(0, 2000ms);
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->id, 1u);
  delivery.join();
  // Served, the client stopped waiting: at most the picture being encoded followed.
  EXPECT_LE(view.frames_encoded(), 2u);
  EXPECT_FALSE(view.offer(f, monotonic_ns() + 1'000'000'000)) << "nobody waits any more";
}

TEST(WebServer, ServesThePageMetricsAndCamera) {
  m::DashboardState state;
  m::CameraView camera(64 * 64, 10.0, 480);
  m::WebServer server("127.0.0.1", 0, state, &camera);
  ASSERT_GT(server.port(), 0);
  server.publish_metrics("tweezers_x 1\n");
  httplib::Client c("127.0.0.1", server.port());
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("<script src=\"/dashboard.js\"></script>"), std::string::npos);
  EXPECT_EQ(page->body.find("http"), std::string::npos) << "no asset from outside";
  auto js = c.Get("/dashboard.js");
  ASSERT_TRUE(js);
  EXPECT_NE(js->body.find("new EventSource('/events')"), std::string::npos);
  auto cam = c.Get("/camera.js");
  ASSERT_TRUE(cam);
  EXPECT_NE(cam->body.find("/camera.jpg?after="), std::string::npos);
  EXPECT_NE(page->body.find("<script src=\"/camera.js\"></script>"), std::string::npos);
  auto css = c.Get("/dashboard.css");
  ASSERT_TRUE(css);
  EXPECT_EQ(css->get_header_value("Content-Type"), "text/css; charset=utf-8");
  auto metrics = c.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->body, "tweezers_x 1\n");
  EXPECT_EQ(metrics->get_header_value("Content-Type"), "text/plain; version=0.0.4; charset=utf-8");
  auto none = c.Get("/camera.jpg");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 503);  // asked for: the next frame is copied
  std::vector<std::uint8_t> frame(64 * 64, 200);
  ASSERT_TRUE(camera.offer({frame.data(), 64, 64, 0, 0, 5}, monotonic_ns()));
  ASSERT_TRUE(wait_until([&] { return camera.frames_encoded() == 1; }, 5s));
  auto jpeg = c.Get("/camera.jpg");
  ASSERT_TRUE(jpeg);
  EXPECT_EQ(jpeg->status, 200);
  EXPECT_EQ(jpeg->get_header_value("Content-Type"), "image/jpeg");
  EXPECT_EQ(jpeg->get_header_value("X-Frame-Seq"), "5");
  // The next picture after the one a client has: none newer within the wait, so the
  // same one; a newer one as soon as it is encoded.
  auto same = c.Get("/camera.jpg?after=1");
  ASSERT_TRUE(same);
  EXPECT_EQ(same->get_header_value("X-Image-Id"), "1");
  std::thread later([&] {
    std::this_thread::sleep_for(150ms);
    camera.offer({frame.data(), 64, 64, 0, 0, 6}, monotonic_ns());
  });
  auto next = c.Get("/camera.jpg?after=1");
  later.join();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->get_header_value("X-Image-Id"), "2");
  EXPECT_EQ(next->get_header_value("X-Frame-Seq"), "6");
  auto missing = c.Get("/nope");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_THROW(m::WebServer("not-an-address", 0, state, nullptr), std::runtime_error);
  // The port is taken: a clear error, not a silent failure.
  EXPECT_THROW(m::WebServer("127.0.0.1", server.port(), state, nullptr), std::runtime_error);
}

// Two browsers' event streams held open while a scraper reads /metrics: each stream gets
// its snapshot, then the next report, and the scrape is not held up by them.
TEST(WebServer, ServesTwoEventStreamsAndAScraperAtOnce) {
  m::DashboardState state;
  state.on_report(report_at(1, 100, 0));
  m::WebServer server("127.0.0.1", 0, state, nullptr);
  server.publish_metrics("tweezers_x 2\n");
  std::atomic<int> snapshots{0}, reports{0};
  const auto stream = [&] {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(10, 0);
    std::string seen;
    bool counted_snapshot = false;
    c.Get("/events", [&](const char* data, std::size_t n) {
      seen.append(data, n);
      if (!counted_snapshot && seen.find("event: snapshot\ndata: {") != std::string::npos) {
        counted_snapshot = true;
        ++snapshots;
      }
      if (seen.find("event: report\ndata: {") != std::string::npos) {
        ++reports;
        return false;  // done: close the stream
      }
      return true;
    });
  };
  std::thread a(stream), b(stream);
  ASSERT_TRUE(wait_until([&] { return snapshots.load() == 2; }, 10s));
  EXPECT_EQ(server.event_streams(), 2);
  httplib::Client scraper("127.0.0.1", server.port());
  scraper.set_read_timeout(2, 0);
  const auto t0 = std::chrono::steady_clock::now();
  auto metrics = scraper.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->body, "tweezers_x 2\n");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
  state.on_report(report_at(2, 200, 1));
  a.join();
  b.join();
  EXPECT_EQ(reports.load(), 2);
  // The server notices the closed streams at its next write (a heartbeat a second).
  EXPECT_TRUE(wait_until([&] { return server.event_streams() == 0; }, 10s));
}
