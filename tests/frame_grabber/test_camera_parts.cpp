// The camera source's plain-data parts, without a camera: the frame-id tracker (16-bit
// wrap, gaps, restarts), the camera clock mapping (offset at start, one-sided delays
// rejected, drift tracked), the GenICam range checks' messages, the pixel copy, and the
// aravis block of the grabber's configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "services/frame_grabber/camera_clock.hpp"
#include "services/frame_grabber/config.hpp"
#include "services/frame_grabber/frame_ids.hpp"
#include "services/frame_grabber/genicam_checks.hpp"

namespace tweezers::frame_grabber {
namespace {

TEST(FrameIds, ConsecutiveGapsAndThe16BitWrapSkippingZero) {
  FrameIdTracker ids(true);
  EXPECT_EQ(ids.next(65533).seq, 0U);
  auto s = ids.next(65534);
  EXPECT_EQ(s.seq, 1U);
  EXPECT_EQ(s.lost, 0U);
  s = ids.next(65535);
  EXPECT_EQ(s.seq, 2U);
  s = ids.next(1);  // 65535 -> 1: the next id, 0 is reserved
  EXPECT_EQ(s.seq, 3U);
  EXPECT_EQ(s.lost, 0U);
  s = ids.next(4);  // 2 and 3 lost
  EXPECT_EQ(s.seq, 6U);
  EXPECT_EQ(s.lost, 2U);
  s = ids.next(65534);  // far back: the camera restarted its count
  EXPECT_TRUE(s.restarted);
  EXPECT_EQ(s.seq, 7U);
  EXPECT_EQ(s.lost, 0U);
  s = ids.next(2);  // 65534 -> 2 across the wrap: 65535 and 1 lost
  EXPECT_EQ(s.seq, 10U);
  EXPECT_EQ(s.lost, 2U);
}

TEST(FrameIds, SixtyFourBitIdsDoNotWrapAndRebaseContinuesSeq) {
  FrameIdTracker ids(false);
  ids.next(100000);
  EXPECT_EQ(ids.next(100001).seq, 1U);
  ids.rebase();  // a new connection: its counter starts anywhere
  const auto s = ids.next(5);
  EXPECT_EQ(s.seq, 2U);
  EXPECT_EQ(s.lost, 0U);
  EXPECT_EQ(ids.next(7).lost, 1U);
  // A GigE tracker that sees an id above 65535 has extended ids: no wrap from there.
  FrameIdTracker gige(true);
  gige.next(70000);
  gige.next(65535);  // back: a restart, not a wrap
  EXPECT_TRUE(gige.next(1).restarted);
}

// Host stamp = camera stamp + offset + drift * t + a one-sided delay (>= 200 us).
struct Link {
  std::int64_t offset = -1'797'000'000'000'000'000LL;  // a CLOCK_REALTIME camera
  double drift = 0.0;
  std::mt19937 rng{7};
  std::uint64_t camera(std::uint64_t t) const { return 1'797'000'000'000'000'000ULL + t; }
  std::uint64_t host(std::uint64_t cam_ns, std::uint64_t t, std::uint64_t delay) const {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(cam_ns) + offset +
                                      static_cast<std::int64_t>(drift * static_cast<double>(t))) +
           delay;
  }
};

TEST(CameraClock, OffsetFromTheSmallestDelayNotTheAverage) {
  Link link;
  CameraClock clock(1'000'000'000ULL);
  EXPECT_FALSE(clock.ready());
  std::exponential_distribution<double> jitter(1.0 / 2e6);  // mean 2 ms on top of 200 us
  const std::uint64_t period = 2'000'000;                   // 500 Hz
  for (std::uint64_t t = 0; t < 3'000'000'000ULL; t += period) {
    const std::uint64_t cam = link.camera(t);
    clock.observe(cam, link.host(cam, t, 200'000 + static_cast<std::uint64_t>(jitter(link.rng))));
  }
  ASSERT_TRUE(clock.ready());
  const std::uint64_t cam = link.camera(3'000'000'000ULL);
  const auto truth = static_cast<std::int64_t>(link.host(cam, 3'000'000'000ULL, 0));
  const auto err = static_cast<std::int64_t>(clock.to_host(cam)) - truth;
  // Late by about the smallest delay (200 us), not by the mean (2.2 ms).
  EXPECT_GE(err, 150'000);
  EXPECT_LT(err, 300'000);
}

TEST(CameraClock, DriftIsTrackedAndResetMeasuresAgain) {
  Link link;
  link.drift = 80e-6;  // the camera's crystal 80 ppm slow
  CameraClock clock(1'000'000'000ULL);
  std::uniform_int_distribution<std::uint64_t> jitter(0, 1'000'000);
  const std::uint64_t period = 1'000'000;
  std::uint64_t t = 0;
  for (; t < 10'000'000'000ULL; t += period) {
    const std::uint64_t cam = link.camera(t);
    clock.observe(cam, link.host(cam, t, 100'000 + jitter(link.rng)));
  }
  EXPECT_NEAR(clock.drift_ppm(), 80.0, 10.0);
  // 80 ppm over 10 s is 800 us: without tracking the error would be that large.
  const std::uint64_t cam = link.camera(t);
  const auto err = static_cast<std::int64_t>(clock.to_host(cam)) -
                   static_cast<std::int64_t>(link.host(cam, t, 0));
  EXPECT_GE(err, 50'000);
  EXPECT_LT(err, 250'000);
  clock.reset();
  EXPECT_FALSE(clock.ready());
  EXPECT_EQ(clock.to_host(cam), 0U);
}

TEST(GenicamChecks, RefusalsNameCameraFeatureValueAndRange) {
  try {
    check_integer("Aravis-Fake-X", "Width", 3000, {1, 2048, 1});
    FAIL() << "not refused";
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "camera Aravis-Fake-X: Width 3000 is outside the camera's range 1..2048");
  }
  try {
    check_integer("C", "OffsetX", 5, {0, 1024, 4});
    FAIL() << "not refused";
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("OffsetX 5 is not a step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in steps of 4"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_integer("C", "OffsetX", 8, {0, 1024, 4}));
  try {
    check_float("C", "ExposureTime", 5.0, 10.0, 1e7);
    FAIL() << "not refused";
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("ExposureTime 5 is outside the camera's range 10..1e+07"),
              std::string::npos)
        << e.what();
  }
  try {
    check_choice("C", "TriggerSource", "Line1", {"Software"});
    FAIL() << "not refused";
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "camera C: TriggerSource 'Line1' is not one the camera offers (Software)");
  }
  EXPECT_THROW(check_float("C", "AcquisitionFrameRate", std::nan(""), 1, 1000), SourceError);
}

TEST(GenicamChecks, PixelFormatsAndCopy) {
  EXPECT_EQ(pixel_depth("Mono8"), PixelDepth::k8);
  EXPECT_EQ(pixel_depth("Mono12"), PixelDepth::k12);
  EXPECT_THROW(pixel_depth("BayerRG8"), std::invalid_argument);
  EXPECT_THROW(pixel_depth("Mono12Packed"), std::invalid_argument);
  const std::vector<std::uint8_t> mono8 = {1, 2, 3, 4, 5, 6};
  std::vector<std::uint8_t> out(6);
  ASSERT_TRUE(copy_mono(mono8.data(), mono8.size(), PixelDepth::k8, 3, 2, out.data(), out.size()));
  EXPECT_EQ(out, mono8);
  EXPECT_FALSE(copy_mono(mono8.data(), 5, PixelDepth::k8, 3, 2, out.data(), out.size()));
  EXPECT_FALSE(copy_mono(mono8.data(), 6, PixelDepth::k8, 3, 2, out.data(), 5));
  // Mono12 in 16-bit little-endian containers: 4095 -> 255, 0x0100 -> 16.
  const std::vector<std::uint8_t> mono12 = {0xFF, 0x0F, 0x00, 0x01};
  ASSERT_TRUE(copy_mono(mono12.data(), 4, PixelDepth::k12, 2, 1, out.data(), out.size()));
  EXPECT_EQ(out[0], 255);
  EXPECT_EQ(out[1], 16);
  EXPECT_FALSE(copy_mono(mono12.data(), 3, PixelDepth::k12, 2, 1, out.data(), out.size()));
}

FrameGrabberConfig parse(const std::string& yaml) {
  return parse_frame_grabber_config(common::ConfigMap::load_string(yaml, "grabber.yaml"));
}

std::string refusal(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(AravisConfig, ParsedAndRefusedNamingTheKey) {
  const auto c = parse(
      "source: {type: aravis, location: any}\n"
      "roi: {x: 0, y: 0, width: 1280, height: 1024}\n"
      "rate_hz: 500\nexposure_us: 1000\n"
      "aravis: {pixel_format: Mono12, trigger_mode: On, trigger_source: Line1, packet_size: 8192,"
      " packet_delay_ns: 1000, buffers: 16, timestamp_at: exposure_end}\n");
  EXPECT_EQ(c.source.type, SourceType::kAravis);
  EXPECT_EQ(c.source.location, "any");  // not a path: not resolved against the file
  EXPECT_EQ(c.source.aravis.pixel_format, "Mono12");
  EXPECT_EQ(c.source.aravis.trigger_source, "Line1");
  EXPECT_EQ(c.source.aravis.packet_size, 8192);
  EXPECT_EQ(c.source.aravis.buffers, 16);
  EXPECT_TRUE(c.source.aravis.stamp_at_exposure_end);
  EXPECT_DOUBLE_EQ(c.source.rate_hz, 500.0);
  EXPECT_EQ(c.source.exposure_us, 1000U);
  const std::string base = "source: {type: aravis, location: any}\n";
  EXPECT_NE(refusal(base + "aravis: {pixel_format: BayerRG8}\n").find("pixel_format"),
            std::string::npos);
  EXPECT_NE(refusal(base + "aravis: {trigger_mode: On}\n").find("trigger_source"),
            std::string::npos);
  EXPECT_NE(refusal(base + "aravis: {buffers: 1}\n").find("buffers"), std::string::npos);
  EXPECT_NE(refusal(base + "aravis: {packet_sise: 1}\n").find("packet_sise"), std::string::npos);
  EXPECT_NE(refusal("source: {type: images, location: x}\naravis: {}\n").find("aravis"),
            std::string::npos);
}

}  // namespace
}  // namespace tweezers::frame_grabber
