// write_image/write_png round-trip through OpenCV and refuse what they cannot write.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "sim/render/image_io.hpp"

namespace tweezers::sim_render {
namespace {

std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir =
      std::filesystem::temp_directory_path() / (std::string("tweezers_sim_render_") + info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(ImageIo, PngAndPgmRoundTrip) {
  const int w = 37;
  const int h = 11;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w * h));
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 7);
  const auto dir = temp_dir();
  for (const char* name : {"frame.png", "frame.pgm"}) {
    const std::string path = (dir / name).string();
    write_image(path, pixels, w, h);
    const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), CV_8UC1) << path;
    ASSERT_EQ(back.cols, w);
    ASSERT_EQ(back.rows, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        ASSERT_EQ(back.at<std::uint8_t>(y, x), pixels[static_cast<std::size_t>(y * w + x)]);
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, RefusesWhatItCannotWrite) {
  std::vector<std::uint8_t> pixels(100, 90);
  const auto dir = temp_dir();
  EXPECT_THROW(write_image((dir / "frame.jpg").string(), pixels, 10, 10), ImageWriteError);
  EXPECT_THROW(write_png((dir / "frame.pgm").string(), pixels, 10, 10), ImageWriteError);
  EXPECT_THROW(write_png((dir / "frame.png").string(), pixels, 20, 10), ImageWriteError);
  EXPECT_THROW(write_png((dir / "frame.png").string(), pixels, 0, 10), ImageWriteError);
  try {
    write_png((dir / "no" / "such" / "folder.png").string(), pixels, 10, 10);
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const ImageWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("folder.png"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tweezers::sim_render
