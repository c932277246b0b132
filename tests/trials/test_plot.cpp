#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "services/trials/plot.hpp"

using namespace tweezers::trials;

TEST(Plot, WritesAReadablePngWithTheCurvesDrawn) {
  const std::string path = ::testing::TempDir() + "plot_test.png";
  std::vector<double> x, y;
  for (int i = 0; i < 100; ++i) {
    x.push_back(i);
    y.push_back(i * i);
  }
  write_line_plot(path, {.title = "t", .x_label = "x", .y_label = "y", .width = 400, .height = 300},
                  {{"curve", x, y, 0xff0000, false}});
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 400);
  EXPECT_EQ(img.rows, 300);
  int red = 0;
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const auto p = img.at<cv::Vec3b>(r, c);
      red += p[2] > 200 && p[1] < 80 && p[0] < 80;
    }
  }
  EXPECT_GT(red, 200) << "the red curve is not in the image";
}

TEST(Plot, UnwritablePathIsAnError) {
  EXPECT_THROW(write_histogram("/nonexistent/dir/h.png", {}, {1.0, 2.0}, 4), std::runtime_error);
}
