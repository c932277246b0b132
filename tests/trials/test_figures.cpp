// The run's figures: data files, then scripts/plot_trials.py (SVG, PDF, PNG), and the
// OpenCV previews where the script cannot run.
#include "services/trials/figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_env.hpp"

namespace tweezers::trials {
namespace {

namespace fs = std::filesystem;

Trajectory falling_grain() {
  Trajectory tr;
  for (int i = 0; i < 100; ++i) {
    const double t = 0.002 * i;
    const bool seen = i >= 5;
    tr.t.push_back(t);
    tr.target_u.push_back(seen ? 600.0 + 100.0 * t : std::nan(""));
    tr.target_v.push_back(seen ? 500.0 + 300.0 * t : std::nan(""));
    tr.tip_u.push_back(620.0 + 80.0 * t);
    tr.tip_v.push_back(520.0 + 280.0 * t);
    tr.target_x.push_back(0.01 - 0.02 * t);
    tr.target_z.push_back(-0.1 - 4.9 * t * t);
    tr.tip_x.push_back(0.012 - 0.02 * t);
    tr.tip_z.push_back(-0.1 - 4.9 * t * t + 0.001);
    tr.visible.push_back(seen ? 1 : 0);
    tr.on_table.push_back(i >= 40 ? 1 : 0);
    tr.outcome.push_back(i == 99 ? 1 : 0);
  }
  return tr;
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_report(const std::string& dir) {
  std::ofstream(dir + "/report.json")
      << R"({"seed":1,"mode":"lockstep","trials":[{"scenario":"upward","trial_id":7,)"
      << R"("outcome":"grasped"}],"provenance":{"commit":"abc","dirty":false,"host":"h"}})";
}

TEST(Figures, WritesTheDataBehindTheFigures) {
  const std::string dir = fresh_dir("figures_data");
  const auto files = write_figure_data(dir, {{"upward", falling_grain()}}, {120.5, 130.25});
  ASSERT_EQ(files.size(), 2u);
  std::ifstream f(dir + "/upward_trajectory.csv");
  std::string header, first;
  std::getline(f, header);
  std::getline(f, first);
  EXPECT_EQ(header.rfind("t,true_target_u,true_target_v,visible,", 0), 0u) << header;
  // The target out of view: its pixel is empty, not "nan".
  EXPECT_EQ(first.find("nan"), std::string::npos) << first;
  EXPECT_EQ(first.rfind("0,,,0,", 0), 0u) << first;
  std::stringstream latency;
  latency << std::ifstream(dir + "/latency_us.csv").rdbuf();
  EXPECT_EQ(latency.str(), "e2e_us\n120.5\n130.25\n");
}

TEST(Figures, DrawsVectorAndPngFiguresWithTheScript) {
  const std::string script = tweezers::test::source_path("scripts/plot_trials.py");
  if (!fs::exists("/usr/bin/python3"))
    GTEST_SKIP() << "needs /usr/bin/python3 (python3-matplotlib)";
  const std::string dir = fresh_dir("figures_script");
  write_report(dir);
  std::vector<double> latency;
  for (int i = 1; i <= 500; ++i) latency.push_back(100.0 + i);
  write_figure_data(dir, {{"upward", falling_grain()}}, latency);
  common::Logger log("test", common::LogLevel::kWarn);
  const auto figures = write_figures(dir, script, {{"upward", falling_grain()}}, latency, log);
  for (const char* name :
       {"fig_upward.svg", "fig_upward.pdf", "fig_upward.png", "latency_histogram.svg",
        "latency_histogram.pdf", "latency_histogram.png"}) {
    const std::string path = dir + "/" + name;
    EXPECT_NE(std::find(figures.begin(), figures.end(), path), figures.end()) << path;
    EXPECT_GT(fs::file_size(path), 1000u) << path;
  }
  std::stringstream svg;
  svg << std::ifstream(dir + "/fig_upward.svg").rdbuf();
  // Text stays text, and the events the trajectory holds are in the legend.
  EXPECT_NE(svg.str().find("first sight"), std::string::npos);
  EXPECT_NE(svg.str().find("touchdown"), std::string::npos);
  EXPECT_NE(svg.str().find("grasped"), std::string::npos);
}

TEST(Figures, FallsBackToPlainPreviewsWithoutTheScript) {
  const std::string dir = fresh_dir("figures_fallback");
  common::Logger log("test", common::LogLevel::kOff);
  const auto figures =
      write_figures(dir, dir + "/no_such_script.py", {{"upward", falling_grain()}}, {1.0}, log);
  ASSERT_EQ(figures.size(), 3u);
  for (const auto& f : figures) {
    EXPECT_EQ(f.substr(f.size() - 4), ".png") << f;
    EXPECT_GT(fs::file_size(f), 1000u) << f;
  }
}

}  // namespace
}  // namespace tweezers::trials
