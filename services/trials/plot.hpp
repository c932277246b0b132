#pragma once
// Small PNG plots for the trial report (OpenCV drawing; no plotting library in Debian's
// C++ stack that we would rather depend on): line plots with axes, ticks and a legend,
// and histograms.
#include <string>
#include <vector>

namespace tweezers::trials {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  int color_bgr = 0x1f77b4;  // 0xRRGGBB
  bool dashed = false;
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool invert_y = false;  // image plane: v grows downward
  bool equal_aspect = false;
  int width = 900;
  int height = 600;
};

// Writes the plot; throws std::runtime_error naming the path if it cannot.
void write_line_plot(const std::string& path, const PlotSpec& spec,
                     const std::vector<Series>& series);
void write_histogram(const std::string& path, const PlotSpec& spec,
                     const std::vector<double>& values, int bins);

}  // namespace tweezers::trials
