#include "services/frame_grabber/config.hpp"

#include <filesystem>
#include <stdexcept>

#include "services/frame_grabber/aravis_factory.hpp"
#include "services/frame_grabber/opencv_sources.hpp"

namespace tweezers::frame_grabber {

using common::Bounds;

SourceType parse_source_type(const std::string& text) {
  if (text == "camera") return SourceType::kCamera;
  if (text == "video") return SourceType::kVideo;
  if (text == "images") return SourceType::kImages;
  if (text == "aravis") return SourceType::kAravis;
  throw std::invalid_argument("source type '" + text + "' is not camera, video, images or aravis");
}

FrameGrabberConfig parse_frame_grabber_config(const common::ConfigMap& root) {
  FrameGrabberConfig c;
  const common::ConfigMap src = root.map("source");
  c.source.type = parse_source_type(src.choice("type", {"camera", "video", "images", "aravis"}));
  c.source.location = src.string("location");
  if (c.source.location.empty()) src.fail("location", "must not be empty");
  // A camera index or device stays as written; files are relative to the config file.
  if (c.source.type != SourceType::kCamera && c.source.type != SourceType::kAravis &&
      std::filesystem::path(c.source.location).is_relative()) {
    c.source.location = (std::filesystem::path(root.directory()) / c.source.location).string();
  }
  c.source.loop = src.boolean_or("loop", false);
  if (auto roi = root.map_if("roi")) {
    const Bounds non_negative{.min = 0, .max = 65535};
    c.source.roi.x = static_cast<int>(roi->integer_or("x", 0, non_negative));
    c.source.roi.y = static_cast<int>(roi->integer_or("y", 0, non_negative));
    c.source.roi.width = static_cast<int>(roi->integer_or("width", 0, {.min = 0, .max = 1280}));
    c.source.roi.height = static_cast<int>(roi->integer_or("height", 0, {.min = 0, .max = 1024}));
  }
  c.rate_hz = root.number_or("rate_hz", c.rate_hz, Bounds{.min = 0.0, .max = 10000.0});
  c.exposure_us =
      static_cast<std::uint32_t>(root.integer_or("exposure_us", 0, Bounds{.min = 0, .max = 1e7}));
  c.stop_at_end = root.boolean_or("stop_at_end", c.stop_at_end);
  if (auto aravis = root.map_if("aravis")) {
    if (c.source.type != SourceType::kAravis)
      root.fail("aravis", "applies to source type aravis only");
    c.source.aravis = parse_aravis_settings(*aravis);
  }
  c.source.rate_hz = c.rate_hz;
  c.source.exposure_us = c.exposure_us;
  root.finish();
  return c;
}

FrameGrabberConfig load_frame_grabber_config(const std::string& path) {
  return parse_frame_grabber_config(common::ConfigMap::load_file(path));
}

std::unique_ptr<FrameSource> make_source(const SourceConfig& config) {
  switch (config.type) {
    case SourceType::kCamera:
      return std::make_unique<CaptureSource>(CaptureSource::Kind::kCamera, config.location,
                                             config.roi, false);
    case SourceType::kVideo:
      return std::make_unique<CaptureSource>(CaptureSource::Kind::kVideoFile, config.location,
                                             config.roi, config.loop);
    case SourceType::kImages:
      return std::make_unique<ImageSequenceSource>(config.location, config.roi, config.loop);
    case SourceType::kAravis:
      return make_aravis_source(config);
  }
  throw SourceError("unknown source type");
}

}  // namespace tweezers::frame_grabber
