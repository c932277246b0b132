#include "services/tracker/offline.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <utility>

#include "common/file_check.hpp"
#include "common/json.hpp"

namespace tweezers::tracker {
namespace {

void feature_json(common::JsonWriter& j, const FeatureEstimate& f) {
  j.begin_object();
  j.key("valid").value(f.valid);
  j.key("acquired").value(f.acquired);
  j.key("quality").value(f.quality);
  j.key("u").value(f.u);
  j.key("v").value(f.v);
  j.key("du").value(f.du);
  j.key("dv").value(f.dv);
  j.key("measured_u").value(f.measured_u);
  j.key("measured_v").value(f.measured_v);
  j.key("sd_px").value(f.sd_px);
}

// Runs one decoded image through the tracker, filling frame.
void process(Tracker& tracker, const cv::Mat& decoded, std::uint32_t exposure_us,
             OfflineFrame& frame) {
  cv::Mat gray;
  if (decoded.channels() == 3) {
    cv::cvtColor(decoded, gray, cv::COLOR_BGR2GRAY);
  } else if (decoded.channels() == 4) {
    cv::cvtColor(decoded, gray, cv::COLOR_BGRA2GRAY);
  } else if (decoded.channels() == 2) {
    cv::extractChannel(decoded, gray, 0);  // gray + alpha: the alpha plane is no image
  } else {
    gray = decoded;
  }
  if (gray.depth() != CV_8U) {
    frame.error = "not an 8-bit image (depth " + std::to_string(gray.depth()) + ")";
    return;
  }
  if (!gray.isContinuous()) gray = gray.clone();
  frame.width = gray.cols;
  frame.height = gray.rows;
  const ImageView view{gray.ptr<std::uint8_t>(0),      gray.cols, gray.rows,
                       static_cast<int>(gray.step[0]), 0,         0};
  const StepStatus st = tracker.step(view, frame.stamp_ns, frame.output, exposure_us);
  if (st != StepStatus::kOk) {
    frame.error = std::string(to_string(st)) + " (" + std::to_string(gray.cols) + "x" +
                  std::to_string(gray.rows) + ")";
    return;
  }
  frame.ok = true;
}

}  // namespace

std::string to_json(const OfflineFrame& f) {
  common::JsonWriter j;
  j.begin_object();
  j.key("frame").value(f.index);
  j.key("source").value(f.source);
  j.key("ok").value(f.ok);
  if (!f.ok) {
    j.key("error").value(f.error);
    j.end_object();
    return j.str();
  }
  j.key("stamp_ns").value(f.stamp_ns);
  j.key("width").value(f.width);
  j.key("height").value(f.height);
  j.key("processing_ns").value(f.output.processing_ns);
  j.key("acquisition_ran").value(f.output.acquisition_ran);
  j.key("background").value(f.output.background);
  j.key("target");
  feature_json(j, f.output.target);
  j.key("radius_px").value(f.output.target_radius_px);
  j.end_object();
  j.key("tip");
  feature_json(j, f.output.tip);
  j.key("axis_u").value(f.output.tip_axis_u);
  j.key("axis_v").value(f.output.tip_axis_v);
  j.end_object();
  j.end_object();
  return j.str();
}

std::string to_text(const OfflineFrame& f) {
  char buf[512];
  if (!f.ok) {
    std::snprintf(buf, sizeof buf, "%zu %s: error: %s", f.index, f.source.c_str(), f.error.c_str());
    return buf;
  }
  const auto& t = f.output.target;
  const auto& p = f.output.tip;
  std::snprintf(
      buf, sizeof buf,
      "%zu %s: target %s (%.3f, %.3f) r %.2f q %.2f | tip %s (%.3f, %.3f) q %.2f | %.1f us",
      f.index, f.source.c_str(), t.valid ? "ok  " : "lost", t.measured_u, t.measured_v,
      f.output.target_radius_px, t.quality, p.valid ? "ok  " : "lost", p.measured_u, p.measured_v,
      p.quality, static_cast<double>(f.output.processing_ns) * 1e-3);
  return buf;
}

namespace {

// PNG or PGM by their signatures, before any decoder sees the bytes: OpenCV would try
// every format it knows, and some of its decoders crash on crafted input (a DICOM file
// does, see fuzz/tracker_image), so only the two formats the tool reads reach it.
bool png_or_pgm(std::span<const std::uint8_t> b) {
  static constexpr std::uint8_t kPng[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= sizeof kPng && std::equal(std::begin(kPng), std::end(kPng), b.begin()))
    return true;
  return b.size() >= 3 && b[0] == 'P' && (b[1] == '2' || b[1] == '5') &&
         (b[2] == ' ' || b[2] == '\t' || b[2] == '\n' || b[2] == '\r' || b[2] == '#');
}

// Width and height as the header states them, before decoding: a PNG's IHDR (always the
// first chunk) or a PGM's "P5 W H". Nothing (0, 0) when the header is too short or
// malformed there, which the decoder then refuses. OpenCV would otherwise allocate for
// whatever the header claims (up to 2^30 pixels) before the tracker could refuse it.
std::pair<std::uint64_t, std::uint64_t> header_size(std::span<const std::uint8_t> b) {
  if (b.size() >= 24 && b[0] == 0x89) {
    const auto be32 = [&](std::size_t at) {
      return (std::uint64_t{b[at]} << 24) | (std::uint64_t{b[at + 1]} << 16) |
             (std::uint64_t{b[at + 2]} << 8) | std::uint64_t{b[at + 3]};
    };
    return {be32(16), be32(20)};
  }
  std::uint64_t values[2] = {0, 0};
  std::size_t i = 2;
  for (auto& v : values) {
    // Whitespace and '#' comments to the end of their line, then a decimal number.
    for (;;) {
      while (i < b.size() && std::isspace(b[i])) ++i;
      if (i < b.size() && b[i] == '#') {
        while (i < b.size() && b[i] != '\n' && b[i] != '\r') ++i;
        continue;
      }
      break;
    }
    int digits = 0;
    while (i < b.size() && b[i] >= '0' && b[i] <= '9' && digits < 12) {
      v = v * 10 + static_cast<std::uint64_t>(b[i] - '0');
      ++i;
      ++digits;
    }
    if (digits == 0) return {0, 0};
  }
  return {values[0], values[1]};
}

}  // namespace

void process_encoded(Tracker& tracker, std::span<const std::uint8_t> bytes,
                     std::uint32_t exposure_us, OfflineFrame& frame) {
  if (bytes.empty()) {
    frame.error = "empty file";
    return;
  }
  if (!png_or_pgm(bytes)) {
    frame.error = "not a PNG or PGM image (no PNG signature or P2/P5 header)";
    return;
  }
  const auto [w, h] = header_size(bytes);
  const TrackerConfig& c = tracker.config();
  if (w > static_cast<std::uint64_t>(c.max_width) || h > static_cast<std::uint64_t>(c.max_height)) {
    frame.error = "the header says " + std::to_string(w) + "x" + std::to_string(h) +
                  ", larger than the tracker's max_width x max_height (" +
                  std::to_string(c.max_width) + "x" + std::to_string(c.max_height) + ")";
    return;
  }
  cv::Mat decoded;
  try {
    // imdecode only reads the buffer; the Mat header needs a non-const pointer.
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U,
                         const_cast<std::uint8_t*>(bytes.data()));
    decoded = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    frame.error = std::string("cannot decode: ") + e.what();
    return;
  }
  if (decoded.empty()) {
    frame.error = "cannot decode (corrupt, truncated or not a PNG/PGM image)";
    return;
  }
  process(tracker, decoded, exposure_us, frame);
}

OfflineSummary run_images(Tracker& tracker, const std::vector<std::string>& paths,
                          std::uint64_t period_ns,
                          const std::function<void(const OfflineFrame&)>& sink,
                          std::uint32_t exposure_us) {
  OfflineSummary summary;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    OfflineFrame frame;
    frame.index = i;
    frame.source = paths[i];
    frame.stamp_ns = i * period_ns;
    if (const std::string why = common::not_a_file_reason(paths[i]); !why.empty()) {
      frame.error = why;
    } else {
      std::ifstream in(paths[i], std::ios::binary);
      const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                            std::istreambuf_iterator<char>()};
      if (in.bad()) {
        frame.error = "cannot read the file";
      } else {
        process_encoded(tracker, bytes, exposure_us, frame);
      }
    }
    // A gap in the sequence: the next frame must not be matched to stale tracks.
    if (!frame.ok) tracker.reset();
    ++summary.frames;
    if (!frame.ok) ++summary.failed;
    sink(frame);
  }
  return summary;
}

OfflineSummary run_video(Tracker& tracker, const std::string& path, std::uint64_t period_ns,
                         const std::function<void(const OfflineFrame&)>& sink,
                         std::uint32_t exposure_us) {
  OfflineSummary summary;
  cv::VideoCapture capture;
  const std::string why = common::not_a_file_reason(path);
  const bool exists = why.empty();
  if (exists) capture.open(path);
  if (!exists || !capture.isOpened()) {
    OfflineFrame frame;
    frame.source = path;
    frame.error = exists ? "cannot open video (unsupported or corrupt)" : why;
    summary.frames = summary.failed = 1;
    sink(frame);
    return summary;
  }
  cv::Mat decoded;
  for (std::size_t i = 0; capture.read(decoded); ++i) {
    OfflineFrame frame;
    frame.index = i;
    frame.source = path + ":" + std::to_string(i);
    frame.stamp_ns = i * period_ns;
    if (decoded.empty()) {
      frame.error = "empty frame";
    } else {
      process(tracker, decoded, exposure_us, frame);
    }
    ++summary.frames;
    if (!frame.ok) ++summary.failed;
    sink(frame);
  }
  return summary;
}

}  // namespace tweezers::tracker
