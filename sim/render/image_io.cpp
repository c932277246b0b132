#include "sim/render/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace tweezers::sim_render {
namespace {

std::string extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void write_image(const std::string& path, std::span<const std::uint8_t> pixels, int width,
                 int height) {
  const std::string ext = extension(path);
  if (ext != ".png" && ext != ".pgm") {
    throw ImageWriteError("cannot write '" + path + "': the extension must be .png or .pgm");
  }
  if (width < 1 || height < 1) {
    throw ImageWriteError("cannot write '" + path + "': bad size " + std::to_string(width) + "x" +
                          std::to_string(height));
  }
  const auto needed = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (pixels.size() < needed) {
    throw ImageWriteError("cannot write '" + path + "': " + std::to_string(pixels.size()) +
                          " bytes given for a " + std::to_string(width) + "x" +
                          std::to_string(height) + " image");
  }
  // The Mat only borrows the pixels; imwrite does not modify them.
  const cv::Mat image(height, width, CV_8UC1, const_cast<std::uint8_t*>(pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw ImageWriteError("cannot write '" + path + "': " + e.what());
  }
  if (!ok) {
    throw ImageWriteError("cannot write '" + path +
                          "': the encoder failed (does the folder exist and is it writable?)");
  }
}

void write_png(const std::string& path, std::span<const std::uint8_t> pixels, int width,
               int height) {
  if (extension(path) != ".png") {
    throw ImageWriteError("cannot write '" + path + "': write_png needs a .png path");
  }
  write_image(path, pixels, width, height);
}

}  // namespace tweezers::sim_render
