#include "services/trials/video_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fs = std::filesystem;

namespace tweezers::trials {

namespace {

// Makes dir and writes a file into it: access(2) says yes to root on any directory.
void check_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw VideoError("cannot create the video directory '" + dir + "': " + ec.message());
  const std::string probe = dir + "/.video-probe-" + std::to_string(::getpid());
  errno = 0;
  std::ofstream f(probe);
  const int err = errno;
  const bool ok = f.good();
  f.close();
  fs::remove(probe, ec);
  if (!ok) {
    throw VideoError("cannot write into the video directory '" + dir +
                     "': " + std::strerror(err != 0 ? err : EIO));
  }
}

}  // namespace

int fourcc_of(const std::string& codec) {
  if (codec.size() != 4) {
    throw VideoError("video codec '" + codec + "' is not a FourCC (4 characters: avc1, mp4v)");
  }
  return cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]);
}

void check_video_output(const VideoOptions& o) {
  check_dir(o.dir);
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) throw VideoError("video fps must be in (0, 1000]");
  if (o.queue_frames == 0) throw VideoError("the video queue needs at least one frame");
  if (!o.video) return;  // a filmstrip only: the directory taking a file is enough
  const std::string probe = o.dir + "/.video-probe-" + std::to_string(::getpid()) + ".mp4";
  try {
    Mp4File f(probe, o.codec, o.fps, cv::Size(64, 64));
    for (int i = 0; i < 3; ++i) f.write(cv::Mat(64, 64, CV_8UC3, cv::Scalar(i * 80, 90, 90)));
    f.close();
  } catch (const VideoError& e) {
    std::error_code ec;
    fs::remove(probe, ec);
    throw VideoError(std::string(e.what()) + " (probe before the trials)");
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

Mp4File::Mp4File(const std::string& path, const std::string& codec, double fps, cv::Size size)
    : path_(path), size_(size) {
  const int code = fourcc_of(codec);
  try {
    writer_.open(path, cv::CAP_FFMPEG, code, fps, size, true);
  } catch (const cv::Exception& e) {
    throw VideoError("OpenCV cannot open '" + path + "' for codec " + codec + ": " + e.what());
  }
  if (!writer_.isOpened()) {
    throw VideoError("OpenCV's FFmpeg backend cannot encode codec '" + codec + "' into '" + path +
                     "' (a codec missing from this OpenCV/FFmpeg build, or the directory not "
                     "writable; try --video-codec mp4v)");
  }
}

void Mp4File::write(const cv::Mat& bgr) {
  if (bgr.size() == size_) {
    writer_.write(bgr);
  } else if (bgr.cols >= size_.width && bgr.rows >= size_.height && bgr.cols - size_.width <= 1 &&
             bgr.rows - size_.height <= 1) {
    // An odd side trimmed to the even size 4:2:0 encoders need.
    writer_.write(bgr(cv::Rect(0, 0, size_.width, size_.height)).clone());
  } else {
    cv::Mat resized;
    cv::resize(bgr, resized, size_, 0, 0, cv::INTER_AREA);
    writer_.write(resized);
  }
  ++frames_;
}

void Mp4File::close() {
  writer_.release();
  cv::VideoCapture check(path_, cv::CAP_FFMPEG);
  cv::Mat first;
  if (!check.isOpened() || !check.read(first) || first.empty()) {
    throw VideoError("'" + path_ + "' does not open again as a video after " +
                     std::to_string(frames_) + " frames were written (disk full?)");
  }
}

void write_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw VideoError("cannot write '" + path + "': " + e.what());
  }
  if (!ok) throw VideoError("cannot write '" + path + "'");
}

}  // namespace tweezers::trials
