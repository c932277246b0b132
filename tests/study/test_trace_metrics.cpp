#include "services/study/trace_metrics.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
namespace ts = tweezers::study;

namespace {

const char* kHeader =
    "t,visible,true_target_u,true_target_v,true_tip_u,true_tip_v,tip_on_table,contact,grasp,"
    "tip_gap,target_y,tip_y,target_vx,target_vy,target_vz,tip_vx,tip_vy,tip_vz,tip_z\n";

// 51 frames at 2 ms. The tips touch the table at 20 ms with a constant 5 px image error
// and a constant jerk of 1000 m/s^3 (v = 500 t^2); two slips and one turn in the air;
// the servo closes at 60 ms, the gap reaches the grain (10 mm) at 70 ms, the grain
// 0.1 m/s faster than the tips all along.
std::string synthetic(const fs::path& dir) {
  const fs::path p = dir / "trace.csv";
  std::ofstream f(p);
  f << kHeader;
  const int contact[] = {0, 0, 2, 2, 0, 2, 0, 1, 0};
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.002 * i;
    const bool table = t >= 0.02 - 1e-9;
    const int c = i < 9 ? contact[i] : 0;
    const int grasp = t >= 0.06 - 1e-9 ? 2 : 1;
    const double gap = t >= 0.07 - 1e-9 ? 0.009 : 0.015;
    const double v = 500.0 * t * t;
    f << t << ",1,103,204,100,200," << table << ',' << c << ',' << grasp << ',' << gap
      << ",0.001,0.001," << v + 0.1 << ",0,0," << v << ",0,0," << 0.03 - t << "\n";
  }
  return p.string();
}

class TraceMetrics : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("study_trace_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(TraceMetrics, ComputesEveryMetricFromTheRows) {
  const auto m = ts::trace_metrics(synthetic(dir_), {});
  EXPECT_NEAR(m.touchdown_error_px, 5.0, 1e-9);
  EXPECT_NEAR(m.touchdown_jerk_m_s3, 1000.0, 1e-3);
  // Contact 0,0,2,2,0,2,0,1(point, t = 14 ms: in the air): two slips, one turn.
  EXPECT_EQ(m.slip_events, 2.0);
  EXPECT_EQ(m.turn_events_air, 1.0);
  EXPECT_NEAR(m.close_rel_speed_m_s, 0.1, 1e-9);
  EXPECT_NEAR(m.touch_rel_speed_m_s, 0.1, 1e-9);
  EXPECT_NEAR(m.flip_margin_m_s, 0.2, 1e-9);
}

TEST_F(TraceMetrics, MetricsThatDoNotApplyAreNaN) {
  const fs::path p = dir_ / "air.csv";
  std::ofstream f(p);
  f << kHeader << "0,1,1,1,1,1,0,0,1,0.015,0,0,0,0,0,0,0,0,0.03\n";
  f.close();
  const auto m = ts::trace_metrics(p.string(), {});
  EXPECT_NEAR(m.touchdown_error_px, 0.0, 1e-12);  // one frame: the end of the descent
  EXPECT_TRUE(std::isnan(m.close_rel_speed_m_s));
  EXPECT_TRUE(std::isnan(m.flip_margin_m_s));
  EXPECT_EQ(m.slip_events, 0.0);
}

TEST_F(TraceMetrics, MalformedTracesNameFileAndLine) {
  const fs::path p = dir_ / "bad.csv";
  {
    std::ofstream f(p);
    f << kHeader << "0,1,1\n";
  }
  try {
    ts::trace_metrics(p.string(), {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ":2: 3 cells, the header has 19");
  }
  {
    std::ofstream f(p);
    f << "t,visible\n0,x\n";
  }
  EXPECT_THROW(ts::trace_metrics(p.string(), {}), std::runtime_error);
  EXPECT_THROW(ts::trace_metrics((dir_ / "none.csv").string(), {}), std::runtime_error);
}
