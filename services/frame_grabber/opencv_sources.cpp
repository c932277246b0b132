#include "services/frame_grabber/opencv_sources.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/clock.hpp"
#include "services/frame_grabber/convert.hpp"

namespace tweezers::frame_grabber {
namespace {

bool is_number(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

bool is_image_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  });
  return ext == ".png" || ext == ".pgm" || ext == ".ppm" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff" || ext == ".jpg" || ext == ".jpeg";
}

}  // namespace

CaptureSource::CaptureSource(Kind kind, const std::string& device_or_path, const Roi& roi,
                             bool loop)
    : kind_(kind), name_(device_or_path), roi_(roi), loop_(loop) {
  bool opened = false;
  try {
    if (kind_ == Kind::kCamera) {
      opened = is_number(name_) ? capture_.open(std::stoi(name_), cv::CAP_V4L2)
                                : capture_.open(name_, cv::CAP_V4L2);
    } else {
      if (!std::filesystem::is_regular_file(name_))
        throw SourceError("video " + name_ + ": no such file");
      opened = capture_.open(name_, cv::CAP_ANY);
    }
  } catch (const cv::Exception& e) {
    throw SourceError(describe() + ": " + e.what());
  }
  if (!opened || !capture_.isOpened()) {
    throw SourceError(describe() + ": cannot open" +
                      (kind_ == Kind::kCamera ? " (no such device, busy, or not a V4L2 camera)"
                                              : " (unsupported or corrupt video)"));
  }
}

std::string CaptureSource::describe() const {
  return (kind_ == Kind::kCamera ? "camera " : "video ") + name_;
}

GrabStatus CaptureSource::grab(std::span<std::uint8_t> out, FrameInfo& info) {
  bool got = false;
  try {
    got = capture_.read(frame_);
    if (!got && kind_ == Kind::kVideoFile && loop_) {
      capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
      got = capture_.read(frame_);
    }
  } catch (const cv::Exception& e) {
    error_ = describe() + ": " + e.what();
    return GrabStatus::kError;
  }
  const std::uint64_t captured = common::monotonic_ns();
  if (!got || frame_.empty()) {
    if (kind_ == Kind::kVideoFile) return GrabStatus::kEnd;
    error_ = describe() + ": no frame (device stopped delivering)";
    return GrabStatus::kError;
  }
  std::string why;
  if (!to_mono8(frame_, roi_, out, scratch_, info, why)) {
    error_ = describe() + " frame " + std::to_string(index_) + ": " + why;
    return GrabStatus::kError;
  }
  info.capture_ns = captured;
  info.seq = index_;
  info.index = index_++;
  return GrabStatus::kOk;
}

ImageSequenceSource::ImageSequenceSource(const std::string& folder_or_glob, const Roi& roi,
                                         bool loop)
    : spec_(folder_or_glob), roi_(roi), loop_(loop) {
  std::error_code ec;
  if (std::filesystem::is_directory(spec_, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(spec_, ec)) {
      if (entry.is_regular_file() && is_image_file(entry.path()))
        files_.push_back(entry.path().string());
    }
  } else {
    glob_t g{};
    if (::glob(spec_.c_str(), 0, nullptr, &g) == 0) {
      for (std::size_t i = 0; i < g.gl_pathc; ++i) files_.emplace_back(g.gl_pathv[i]);
    }
    globfree(&g);
  }
  std::sort(files_.begin(), files_.end());
  if (files_.empty()) throw SourceError("images " + spec_ + ": no image files match");
}

std::string ImageSequenceSource::describe() const {
  return "images " + spec_ + " (" + std::to_string(files_.size()) + " files)";
}

GrabStatus ImageSequenceSource::grab(std::span<std::uint8_t> out, FrameInfo& info) {
  if (next_ >= files_.size()) {
    if (!loop_) return GrabStatus::kEnd;
    next_ = 0;
  }
  const std::string& file = files_[next_++];
  cv::Mat img;
  try {
    img = cv::imread(file, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    error_ = file + ": cannot decode: " + e.what();
    return GrabStatus::kError;
  }
  const std::uint64_t captured = common::monotonic_ns();
  if (img.empty()) {
    error_ = file + ": cannot decode (corrupt, truncated or not an image)";
    return GrabStatus::kError;
  }
  std::string why;
  if (!to_mono8(img, roi_, out, scratch_, info, why)) {
    error_ = file + ": " + why;
    return GrabStatus::kError;
  }
  info.capture_ns = captured;
  info.seq = index_;
  info.index = index_++;
  return GrabStatus::kOk;
}

}  // namespace tweezers::frame_grabber
