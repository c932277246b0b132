// tweezers-frame-grabber against Aravis's fake GigE Vision camera (arv-fake-gv-camera-0.8,
// the real GVCP/GVSP protocols over UDP on 127.0.0.1), all real processes: frames reach a
// camera/frame reader and tweezers-tracker at the requested rate, size and format with
// consecutive seq; the camera killed gives a diagnostics fault at once; restarted, frames
// come again from the same grabber process.
//
// The fake camera answers on the GVCP port 3956 of the address it is given, and only on
// an address an interface has (127.0.0.1 on loopback): two at once would share it, so
// the test holds a lock file while its camera runs and another run waits.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"
#include "common/clock.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/observer.hpp"
#include "runtime/role.hpp"
#include "services/frame_grabber/aravis_factory.hpp"
#include "services/frame_grabber/config.hpp"
#include "tests/frame_grabber/fake_camera.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::frame_grabber {
namespace {

using namespace std::chrono_literals;
namespace rt = tweezers::runtime;
using common::monotonic_ns;
using fake_camera::find_in_path;
using fake_camera::kFakeCamera;
using fake_camera::PortLock;
using fake_camera::Process;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kRate = 50.0;

std::uint64_t counter(const msgs::Diagnostics& d, const std::string& name) {
  for (const auto& c : d.counters())
    if (c.name().to_string() == name) return c.value();
  return 0;
}

struct Observed {
  int frames = 0;
  int consecutive = 0;  // steps of seq by exactly 1
  int bad_format = 0;
  bool seq_backwards = false;
  std::string first_bad;                // what was wrong with the first bad frame
  std::vector<double> stamp_to_pub_ms;  // frame_pub_ns - exposure_ns
  std::uint64_t first_seq = 0, last_seq = 0;
  std::uint64_t first_ns = 0, last_ns = 0;
};

// Frames for `duration` (or until `enough`): size, the fake camera's diagonal ramp
// (pixel (x, y) = (x + y + frame id) mod 255 at a 10 ms exposure), seq steps.
Observed watch_frames(rt::Reader<msgs::FramePubSubType>& frames, std::chrono::milliseconds duration,
                      int enough) {
  Observed o;
  const std::uint64_t end =
      monotonic_ns() + static_cast<std::uint64_t>(duration.count()) * 1'000'000;
  while (monotonic_ns() < end && o.frames < enough) {
    if (!frames.wait(50ms)) continue;
    frames.take_loaned(
        [&](const msgs::Frame& f, const auto&) {
          const std::uint64_t seq = f.trace().frame_seq();
          if (o.frames == 0) {
            o.first_seq = seq;
            o.first_ns = monotonic_ns();
          } else {
            if (seq == o.last_seq + 1) ++o.consecutive;
            if (seq <= o.last_seq) o.seq_backwards = true;
          }
          o.last_seq = seq;
          o.last_ns = monotonic_ns();
          o.stamp_to_pub_ms.push_back(
              static_cast<double>(f.trace().frame_pub_ns() - f.trace().exposure_ns()) / 1e6);
          ++o.frames;
          const auto* p = f.data().data();
          const bool ramp = p[1] == (p[0] + 1) % 255 && p[kWidth] == (p[0] + 1) % 255 &&
                            p[kWidth + 3] == (p[0] + 4) % 255;
          const bool stamped =
              f.trace().exposure_ns() != 0 && f.trace().exposure_ns() <= f.trace().frame_pub_ns();
          if (f.width() != kWidth || f.height() != kHeight || !ramp || !stamped) {
            if (o.bad_format++ == 0)
              o.first_bad = "seq " + std::to_string(seq) + ": " + std::to_string(f.width()) + "x" +
                            std::to_string(f.height()) + " ramp " + std::to_string(ramp) + " (" +
                            std::to_string(p[0]) + " " + std::to_string(p[1]) + " " +
                            std::to_string(p[kWidth]) + ") exposure_ns - frame_pub_ns " +
                            std::to_string(static_cast<std::int64_t>(f.trace().exposure_ns() -
                                                                     f.trace().frame_pub_ns()));
          }
        },
        16);
  }
  return o;
}

// The samples `node`'s reader of `topic` counted, from its diagnostics, within timeout.
std::uint64_t reader_samples(rt::Reader<msgs::DiagnosticsPubSubType>& diag, const std::string& node,
                             const std::string& topic, std::uint64_t at_least,
                             std::chrono::milliseconds timeout) {
  msgs::Diagnostics d;
  std::uint64_t samples = 0;
  const std::uint64_t end =
      monotonic_ns() + static_cast<std::uint64_t>(timeout.count()) * 1'000'000;
  while (monotonic_ns() < end && samples < at_least) {
    if (!diag.wait(50ms)) continue;
    while (diag.take(d)) {
      if (d.node().to_string() != node) continue;
      for (const auto& t : d.topics())
        if (t.topic().to_string() == "r:" + topic)
          samples = std::max<std::uint64_t>(samples, t.samples());
    }
  }
  return samples;
}

// The newest grabber diagnostics whose camera_fault equals `fault`, within timeout;
// returns when it came (0 if it did not).
std::uint64_t wait_fault(rt::Reader<msgs::DiagnosticsPubSubType>& diag, std::uint64_t fault,
                         std::chrono::milliseconds timeout, msgs::Diagnostics* seen) {
  msgs::Diagnostics d;
  const std::uint64_t end =
      monotonic_ns() + static_cast<std::uint64_t>(timeout.count()) * 1'000'000;
  while (monotonic_ns() < end) {
    if (!diag.wait(20ms)) continue;
    while (diag.take(d)) {
      if (d.node().to_string() != "frame_grabber") continue;
      if (counter(d, "grabber.camera_fault") == fault) {
        if (seen != nullptr) *seen = d;
        return monotonic_ns();
      }
    }
  }
  return 0;
}

// The first run's frames: the rate, size and format asked for, seq consecutive, and
// stamped by the camera a moment before they were published.
void expect_first_frames(const Observed& a, const std::string& log) {
  ASSERT_GE(a.frames, 100) << "frames from the fake camera: " << a.frames << " (" << log << ")";
  EXPECT_EQ(a.bad_format, 0) << a.first_bad;
  EXPECT_FALSE(a.seq_backwards);
  EXPECT_GE(a.consecutive, (a.frames - 1) * 9 / 10) << "seq steps of 1 among " << a.frames;
  // The camera's own rate from its frame ids (frames it sent, lost ones included), and
  // what reached the reader of them.
  const double seconds = static_cast<double>(a.last_ns - a.first_ns) / 1e9;
  const double fps = (a.frames - 1) / seconds;
  const double sent_fps = static_cast<double>(a.last_seq - a.first_seq) / seconds;
  std::printf("camera sent %.1f fps, %.1f reached the reader (requested %.0f)\n", sent_fps, fps,
              kRate);
  EXPECT_GE(fps, 0.85 * sent_fps) << "frames the camera sent did not reach camera/frame";
  // The exposure stamps are the camera's, mapped: the fake camera stamps as it starts
  // sending, so a frame is published a few milliseconds after its stamp, not seconds.
  std::vector<double> lag = a.stamp_to_pub_ms;
  std::sort(lag.begin(), lag.end());
  ASSERT_FALSE(lag.empty());
  std::printf("exposure stamp -> published: median %.2f ms\n", lag[lag.size() / 2]);
  EXPECT_LT(lag[lag.size() / 2], 50.0);
  EXPECT_LT(sent_fps, kRate * 1.2);
  double load = 0.0;
  if (getloadavg(&load, 1) == 1 && load > 2.0 * static_cast<double>(sysconf(_SC_NPROCESSORS_ONLN)))
    std::printf("load average %.1f: the fake camera's own rate is not judged\n", load);
  else
    EXPECT_GT(sent_fps, kRate * 0.6) << "the camera did not run at the requested rate";
}

TEST(AravisFakeCamera, FramesFaultAndReconnectWithoutRestart) {
  const std::string fake = find_in_path(kFakeCamera);
  if (fake.empty()) GTEST_SKIP() << kFakeCamera << " not found on PATH (Debian: aravis-tools)";
  if (!aravis_built()) GTEST_SKIP() << "tweezers-frame-grabber was built without Aravis";
  const std::string grabber_bin = test::bin_path("tweezers-frame-grabber");
  ASSERT_EQ(access(grabber_bin.c_str(), X_OK), 0) << grabber_bin;
  PortLock lock;
  ASSERT_TRUE(lock.locked());

  const int domain = test::test_domain();
  const std::string serial = "TZ" + std::to_string(getpid());
  const std::string id = "Aravis-Fake-" + serial;
  const std::string dir = ::testing::TempDir();
  const std::string config = dir + "aravis_fake_" + serial + ".yaml";
  const std::string log = dir + "aravis_fake_" + serial + ".log";
  std::ofstream(config) << "source: {type: aravis, location: " << id << "}\n"
                        << "roi: {x: 0, y: 0, width: " << kWidth << ", height: " << kHeight << "}\n"
                        << "rate_hz: " << kRate << "\nexposure_us: 10000\n"
                        << "aravis: {pixel_format: Mono8, stall_reconnect_ms: 300,"
                        << " reconnect_initial_ms: 100, reconnect_max_ms: 400}\n";
  auto camera = std::make_unique<Process>(
      std::vector<std::string>{fake, "-i", "127.0.0.1", "-s", serial}, log);
  std::this_thread::sleep_for(500ms);
  ASSERT_TRUE(camera->running()) << "the fake camera did not start: " << log;

  common::Logger test_log("test", common::LogLevel::kWarn);
  rt::Node node({.name = "aravis-test",
                 .domain_id = domain,
                 .qos_file = test::source_path("config/qos/tweezers.xml")},
                test_log);
  auto frames = node.make_reader<msgs::FramePubSubType>(
      rt::topics::kFrame, rt::Role::kFrames,
      rt::observer_overrides(rt::topics::kFrame, rt::Role::kFrames, true, false));
  auto diag = node.make_reader<msgs::DiagnosticsPubSubType>(rt::topics::kDiagnostics,
                                                            rt::Role::kDiagnostics);
  Process grabber({grabber_bin, "--config", config, "--domain", std::to_string(domain),
                   "--camera-rate", std::to_string(kRate), "--log-level", "info"},
                  log);
  Process tracker(
      {test::bin_path("tweezers-tracker"), "--config",
       test::source_path("config/services/tracker.yaml"), "--domain", std::to_string(domain),
       "--camera-rate", std::to_string(kRate), "--log-level", "warn"},
      log);
  ASSERT_TRUE(frames.wait_for_matched(1, 30s)) << "no grabber on camera/frame: " << log;

  // Frames at the requested rate, size and format, seq consecutive.
  const Observed a = watch_frames(frames, 20s, 100);
  expect_first_frames(a, log);
  // The tracker takes them too (its reader's count on system/diagnostics).
  EXPECT_GE(reader_samples(diag, "tracker", rt::topics::kFrame, 50, 10s), 50U);
  tracker.stop(SIGTERM, 10s);

  // Killed: a fault on system/diagnostics within a deadline (3 periods) plus slack for
  // a shared machine, well before the periodic 1 Hz sample would say it.
  const std::uint64_t killed = monotonic_ns();
  camera->stop(SIGKILL, 5s);
  msgs::Diagnostics d;
  const std::uint64_t faulted = wait_fault(diag, 1, 5s, &d);
  ASSERT_NE(faulted, 0U) << "no grabber.camera_fault after the camera was killed";
  const double fault_ms = static_cast<double>(faulted - killed) / 1e6;
  std::printf("fault published %.1f ms after the kill (deadline %.0f ms)\n", fault_ms, 3e3 / kRate);
  EXPECT_LT(fault_ms, 500.0);
  EXPECT_GE(counter(d, "grabber.camera_faults"), 1U);

  // Restarted: frames again from the same grabber process, seq going on.
  camera = std::make_unique<Process>(
      std::vector<std::string>{fake, "-i", "127.0.0.1", "-s", serial}, log);
  const Observed b = watch_frames(frames, 40s, 50);
  ASSERT_GE(b.frames, 50) << "no frames after the camera came back (" << log << ")";
  EXPECT_GT(b.first_seq, a.last_seq);
  EXPECT_EQ(b.bad_format, 0) << b.first_bad;
  EXPECT_TRUE(grabber.running()) << "the grabber exited";
  const std::uint64_t cleared = wait_fault(diag, 0, 5s, &d);
  EXPECT_NE(cleared, 0U) << "grabber.camera_fault not cleared";
  EXPECT_GE(counter(d, "grabber.camera_reconnects"), 1U);

  EXPECT_EQ(grabber.stop(SIGTERM, 30s), 0) << "the grabber did not stop cleanly";
  camera->stop(SIGTERM, 5s);
  std::remove(config.c_str());
}

// The camera's own ranges and choices, in-process: what the fake camera refuses is named
// with its range; --list's source finds it.
TEST(AravisFakeCamera, FeaturesOutsideTheCameraRangeAreRefusedNamingIt) {
  const std::string fake = find_in_path(kFakeCamera);
  if (fake.empty()) GTEST_SKIP() << kFakeCamera << " not found on PATH (Debian: aravis-tools)";
  if (!aravis_built()) GTEST_SKIP() << "tweezers-frame-grabber was built without Aravis";
  PortLock lock;
  ASSERT_TRUE(lock.locked());
  const std::string serial = "TR" + std::to_string(getpid());
  const std::string id = "Aravis-Fake-" + serial;
  const std::string log = ::testing::TempDir() + "aravis_refuse_" + serial + ".log";
  Process camera({fake, "-i", "127.0.0.1", "-s", serial}, log);
  std::this_thread::sleep_for(500ms);
  bool listed = false;
  for (const auto& c : list_cameras())
    listed = listed || (c.id == id && c.vendor == "Aravis" && c.interface == "GigEVision");
  EXPECT_TRUE(listed) << id << " not in list_cameras()";

  const auto refusal = [&](const std::string& yaml) -> std::string {
    const auto c = parse_frame_grabber_config(common::ConfigMap::load_string(
        "source: {type: aravis, location: " + id + "}\n" +
            (yaml.rfind("roi", 0) == 0 ? "" : "roi: {x: 0, y: 0, width: 320, height: 240}\n") +
            yaml,
        "grabber.yaml"));
    try {
      make_source(c.source);
    } catch (const SourceError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(refusal("exposure_us: 5\n"),
            "camera " + id + ": ExposureTimeAbs 5 is outside the camera's range 10..1e+07");
  EXPECT_EQ(refusal("rate_hz: 5000\n"),
            "camera " + id + ": AcquisitionFrameRate 5000 is outside the camera's range 0.1..1000");
  EXPECT_EQ(
      refusal("aravis: {trigger_mode: \"On\", trigger_source: Line1}\n"),
      "camera " + id + ": TriggerSource 'Line1' is not one the camera offers (Line0, Software)");
  EXPECT_EQ(refusal("aravis: {pixel_format: Mono12}\n"),
            "camera " + id +
                ": PixelFormat 'Mono12' is not one the camera offers (BayerBG8, "
                "BayerGB8, BayerGR8, BayerRG8, Mono8, RGB8, Mono16)");
  EXPECT_EQ(refusal("roi: {x: 0, y: 0, width: 0, height: 0}\n"),
            "camera " + id +
                ": an image of 2048x2048 does not fit camera/frame (1280x1024): set "
                "roi.width and roi.height");
  EXPECT_EQ(refusal("aravis: {packet_size: 100}\n"),
            "camera " + id + ": GevSCPSPacketSize 100 is outside the camera's range 220..16404");
  EXPECT_EQ(refusal("roi: {x: 1000, y: 0, width: 1280, height: 1024}\n"),
            "camera " + id + ": the ROI leaves the 2048x2048 sensor");
  const auto ok = parse_frame_grabber_config(common::ConfigMap::load_string(
      "source: {type: aravis, location: any}\nroi: {x: 16, y: 8, width: 320, height: 240}\n"
      "rate_hz: 100\nexposure_us: 10000\n",
      "grabber.yaml"));
  auto source = make_source(ok.source);
  std::vector<std::uint8_t> out(320 * 240);
  FrameInfo info;
  GrabStatus status = GrabStatus::kNone;
  for (int i = 0; i < 200 && status != GrabStatus::kOk; ++i) status = source->grab(out, info);
  ASSERT_EQ(status, GrabStatus::kOk) << source->error();
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.roi_x, 16);
  EXPECT_EQ(info.roi_y, 8);
  EXPECT_EQ(info.sensor_width, 2048);
  EXPECT_EQ(info.exposure_us, 10000U);
  EXPECT_GT(info.camera_ns, 0U);
  // The exposure's start (the fake camera stamps as it sends) is before the buffer was complete.
  EXPECT_LE(info.capture_ns - 10'000'000ULL, info.ready_ns)
      << "ready " << info.ready_ns << " capture " << info.capture_ns << " camera "
      << info.camera_ns;
}

}  // namespace
}  // namespace tweezers::frame_grabber
