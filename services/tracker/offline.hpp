#pragma once
// Offline mode: the tracker run over image files or a video, one JSON object per frame,
// so thresholds can be tuned on recordings and tests run without DDS. A file that cannot
// be decoded is reported (naming it) and skipped; the rest of the sequence still runs.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "services/tracker/tracker.hpp"

namespace tweezers::tracker {

struct OfflineFrame {
  std::size_t index = 0;
  std::string source;  // file name, or "video:N"
  bool ok = false;
  std::string error;  // why the frame could not be processed
  std::uint64_t stamp_ns = 0;
  int width = 0;
  int height = 0;
  TrackerOutput output;
};

// One line of JSON for a frame (ok or not).
std::string to_json(const OfflineFrame& frame);
// A short human-readable line.
std::string to_text(const OfflineFrame& frame);

struct OfflineSummary {
  std::size_t frames = 0;
  std::size_t failed = 0;  // frames that could not be read
};

// Decodes one image file's bytes (PNG, PGM: OpenCV's decoders) and runs it through the
// tracker, setting frame.ok or frame.error and the size. run_images reads each file and
// calls this; the fuzz target fuzz/tracker_image feeds it raw bytes.
void process_encoded(Tracker& tracker, std::span<const std::uint8_t> bytes,
                     std::uint32_t exposure_us, OfflineFrame& frame);

// Frame i's exposure starts at i * period_ns and lasts exposure_us (motion blur puts
// measurements at mid-exposure). sink gets every frame in order.
OfflineSummary run_images(Tracker& tracker, const std::vector<std::string>& paths,
                          std::uint64_t period_ns,
                          const std::function<void(const OfflineFrame&)>& sink,
                          std::uint32_t exposure_us = 0);
// A video that cannot be opened counts as one failed frame.
OfflineSummary run_video(Tracker& tracker, const std::string& path, std::uint64_t period_ns,
                         const std::function<void(const OfflineFrame&)>& sink,
                         std::uint32_t exposure_us = 0);

}  // namespace tweezers::tracker
