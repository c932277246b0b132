// The renderer's promises: sub-pixel-true discs, exact silhouettes, determinism, ROI as a
// crop, motion blur that conserves intensity, requested noise, and refusals that say why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "sim/render/renderer.hpp"
#include "tests/sim_render/test_scenes.hpp"

namespace tweezers::sim_render {
namespace {

using test_scenes::full_frame;
using test_scenes::small_sensor;
using test_scenes::typical_tweezers;

struct Moments {
  double mass = 0.0;
  double u = 0.0;
  double v = 0.0;
};

// Moments of (pixel - background) over a window of a full-sensor frame (stride = width).
Moments moments(const std::vector<std::uint8_t>& img, int width, int x0, int y0, int x1, int y1,
                double background) {
  Moments m;
  double su = 0.0;
  double sv = 0.0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const double w = img[static_cast<std::size_t>(y * width + x)] - background;
      m.mass += w;
      su += w * x;
      sv += w * y;
    }
  }
  m.u = su / m.mass;
  m.v = sv / m.mass;
  return m;
}

std::vector<std::uint8_t> render(Renderer& r, const Scene& sc) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(sc.roi.width * sc.roi.height));
  r.render(sc, img);
  return img;
}

TEST(Renderer, DiscCentroidIsTheTrueCentreToAFiftiethOfAPixel) {
  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(80.0, 180.0);
  std::uniform_real_distribution<double> rad(5.0, 30.0);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    Scene sc = full_frame(sensor);
    sc.disc.enabled = true;
    sc.disc.u = pos(rng);
    sc.disc.v = pos(rng);
    sc.disc.radius = rad(rng);
    const auto img = render(renderer, sc);
    const int r = static_cast<int>(sc.disc.radius) + 3;
    const int cu = static_cast<int>(sc.disc.u);
    const int cv = static_cast<int>(sc.disc.v);
    const Moments m = moments(img, sensor.width, cu - r, cv - r, cu + r + 1, cv + r + 1, 90.0);
    const double err = std::hypot(m.u - sc.disc.u, m.v - sc.disc.v);
    worst = std::max(worst, err);
    ASSERT_LT(err, 0.05) << "disc r=" << sc.disc.radius << " at (" << sc.disc.u << ", " << sc.disc.v
                         << "): centroid (" << m.u << ", " << m.v << ")";
  }
  RecordProperty("worst_centroid_error_px", std::to_string(worst));
}

TEST(Renderer, DiscIsShadedBrightAtTheCentreAndDarkerAtTheLimb) {
  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.disc.enabled = true;
  sc.disc.u = 100.0;
  sc.disc.v = 100.0;
  sc.disc.radius = 20.0;
  const auto img = render(renderer, sc);
  const auto at = [&](int x, int y) { return img[static_cast<std::size_t>(y * 320 + x)]; };
  EXPECT_EQ(at(100, 100), 220);
  EXPECT_LT(at(118, 100), 180);
  EXPECT_GT(at(118, 100), 120);
  EXPECT_EQ(at(130, 100), 90);  // background
  // An off-axis light brightens the side that faces it.
  sc.disc.light_x = -1.0;
  sc.disc.light_z = 1.0;
  const auto lit_left = render(renderer, sc);
  EXPECT_GT(lit_left[100 * 320 + 88], lit_left[100 * 320 + 112]);
}

TEST(Renderer, SilhouetteIsExactAreaCoverageEndingAtTheTip) {
  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.tweezers = typical_tweezers();
  const auto img = render(renderer, sc);
  ConvexPolygon poly;
  ASSERT_TRUE(tweezers_outline(sc.tweezers, {sc.tweezers.tip_u, sc.tweezers.tip_v},
                               {sc.tweezers.grip_u, sc.tweezers.grip_v}, poly));
  const double area = polygon_box_area(poly, -1000, 1000, -1000, 1000);
  double darkness = 0.0;
  for (std::uint8_t p : img) darkness += (90.0 - p) / (90.0 - 25.0);
  EXPECT_NEAR(darkness, area, 0.002 * area + 1.0);

  // Nothing lies beyond the tip along the axis; the pixel holding the tip is partly dark.
  const double ax = sc.tweezers.tip_u - sc.tweezers.grip_u;
  const double ay = sc.tweezers.tip_v - sc.tweezers.grip_v;
  const double len = std::hypot(ax, ay);
  double extreme = -1e9;
  for (int y = 0; y < sensor.height; ++y) {
    for (int x = 0; x < sensor.width; ++x) {
      if (img[static_cast<std::size_t>(y * sensor.width + x)] < 90) {
        extreme = std::max(extreme,
                           ((x - sc.tweezers.grip_u) * ax + (y - sc.tweezers.grip_v) * ay) / len);
      }
    }
  }
  EXPECT_GT(extreme, len - 1.0);
  EXPECT_LT(extreme, len + 0.75);  // a pixel centre at most half a diagonal past the tip
  EXPECT_LT(img[121 * sensor.width + 150], 90);
}

TEST(Renderer, TweezersHideTheGrainAndTheTableLiesBehindBoth) {
  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.table = {true, 0.0, 200.0, 320.0, 210.0};
  sc.disc.enabled = true;
  sc.disc.u = 140.0;
  sc.disc.v = 112.0;
  sc.disc.radius = 12.0;
  sc.tweezers = typical_tweezers();
  const auto img = render(renderer, sc);
  const auto at = [&](int x, int y) { return img[static_cast<std::size_t>(y * 320 + x)]; };
  // On the tweezers' axis inside the disc: the tweezers' grey, not the grain's.
  EXPECT_EQ(at(140, 112), 25);
  EXPECT_GT(at(140, 121), 150);  // grain below the axis, clear of the silhouette
  EXPECT_EQ(at(10, 250), 70);    // table surface
  EXPECT_EQ(at(300, 150), 90);   // backdrop above the table edge
  // The edge passes v = 205 at u = 160: the row there is a blend.
  EXPECT_GT(at(160, 205), 70);
  EXPECT_LT(at(160, 205), 90);
}

TEST(Renderer, SameInputsAndSeedGiveTheSameBytes) {
  const SensorConfig sensor = small_sensor(3.0);
  Scene sc = full_frame(sensor);
  sc.disc = {true, 100.3, 80.6, 9.0, 3000.0, -1500.0};
  sc.tweezers = typical_tweezers();
  sc.tweezers.tip_du = 800.0;
  sc.exposure_s = 0.001;
  sc.frame_seed = 42;
  Renderer a(sensor);
  Renderer b(sensor);
  const auto first = render(a, sc);
  EXPECT_EQ(first, render(b, sc));
  EXPECT_EQ(first, render(a, sc));
  sc.frame_seed = 43;
  EXPECT_NE(first, render(a, sc));  // a new frame draws new noise
}

// A renderer moved to another noise level renders what one built at that level does
// (the sim keeps one renderer and changes the level per trial).
TEST(Renderer, ANewNoiseLevelRendersAsARendererBuiltWithIt) {
  Scene sc = full_frame(small_sensor());
  sc.disc = {true, 100.3, 80.6, 9.0, 3000.0, -1500.0};
  sc.tweezers = typical_tweezers();
  sc.exposure_s = 0.001;
  sc.frame_seed = 42;
  sc.table = {true, 0.0, 200.0, 319.0, 205.0};
  Renderer moved(small_sensor(1.2));
  const auto before = render(moved, sc);
  moved.set_noise_sigma(3.7);
  Renderer built(small_sensor(3.7));
  const auto after = render(moved, sc);
  EXPECT_EQ(after, render(built, sc));
  EXPECT_NE(after, before);
  EXPECT_DOUBLE_EQ(moved.sensor().noise_sigma, 3.7);
  EXPECT_THROW(moved.set_noise_sigma(51.0), RenderError);
  EXPECT_DOUBLE_EQ(moved.sensor().noise_sigma, 3.7);  // a refused level changes nothing
  EXPECT_EQ(render(moved, sc), after);
}

TEST(Renderer, RoiIsTheCropOfTheFullFrame) {
  const SensorConfig sensor = small_sensor(4.0);
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.table = {true, 0.0, 190.0, 320.0, 215.0};
  sc.disc = {true, 101.7, 90.2, 14.0, 2000.0, 500.0};
  sc.tweezers = typical_tweezers();
  sc.exposure_s = 0.002;
  sc.frame_seed = 7;
  const auto full = render(renderer, sc);
  for (const Roi roi :
       {Roi{90, 70, 64, 48}, Roi{0, 180, 320, 40}, Roi{143, 115, 17, 9}, Roi{319, 255, 1, 1}}) {
    sc.roi = roi;
    const auto crop = render(renderer, sc);
    for (int y = 0; y < roi.height; ++y) {
      for (int x = 0; x < roi.width; ++x) {
        ASSERT_EQ(crop[static_cast<std::size_t>(y * roi.width + x)],
                  full[static_cast<std::size_t>((y + roi.y) * sensor.width + x + roi.x)])
            << "ROI " << roi.width << "x" << roi.height << " at " << roi.x << "," << roi.y
            << " pixel " << x << "," << y;
      }
    }
  }
}

TEST(Renderer, MotionBlurConservesIntensityAndCentresOnMidExposure) {
  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.disc = {true, 120.25, 110.6, 10.0, 0.0, 0.0};
  const auto still = render(renderer, sc);
  const Moments m0 = moments(still, sensor.width, 60, 60, 260, 200, 90.0);

  sc.disc.du = 12000.0;  // 24 px over 2 ms
  sc.disc.dv = -3000.0;  // -6 px
  sc.exposure_s = 0.002;
  const auto blurred = render(renderer, sc);
  EXPECT_GE(renderer.last_sample_count(), 24);  // one per pixel of travel
  const Moments m1 = moments(blurred, sensor.width, 60, 60, 260, 200, 90.0);
  EXPECT_NEAR(m1.mass, m0.mass, 0.003 * m0.mass);
  EXPECT_NEAR(m1.u, 120.25 + 12.0, 0.05);
  EXPECT_NEAR(m1.v, 110.6 - 3.0, 0.05);
  // The streak is dimmer than the still disc's centre and longer than it.
  EXPECT_LT(blurred[110 * 320 + 132], still[110 * 320 + 120]);
  EXPECT_GT(blurred[108 * 320 + 143], 90);
}

TEST(Renderer, BlurredTweezersKeepTheirDarknessAndCentreOnMidExposure) {
  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.tweezers = typical_tweezers();
  const auto darkness_moments = [&](const std::vector<std::uint8_t>& img) {
    Moments m;
    double su = 0.0;
    double sv = 0.0;
    for (int y = 0; y < sensor.height; ++y) {
      for (int x = 0; x < sensor.width; ++x) {
        const double w = 90.0 - img[static_cast<std::size_t>(y * sensor.width + x)];
        m.mass += w;
        su += w * x;
        sv += w * y;
      }
    }
    m.u = su / m.mass;
    m.v = sv / m.mass;
    return m;
  };
  const Moments still = darkness_moments(render(renderer, sc));
  // A pure translation of 8 px right and 3 px up during a 2 ms exposure.
  sc.tweezers.tip_du = sc.tweezers.grip_du = 4000.0;
  sc.tweezers.tip_dv = sc.tweezers.grip_dv = -1500.0;
  sc.exposure_s = 0.002;
  const Moments moving = darkness_moments(render(renderer, sc));
  EXPECT_GE(renderer.last_sample_count(), 8);
  EXPECT_NEAR(moving.mass, still.mass, 0.002 * still.mass);
  EXPECT_NEAR(moving.u, still.u + 4.0, 0.05);
  EXPECT_NEAR(moving.v, still.v - 1.5, 0.05);
}

TEST(Renderer, EachLayerIsSampledByItsOwnTravel) {
  const SensorConfig sensor = small_sensor(2.0);
  Renderer renderer(sensor);
  Scene sc = full_frame(sensor);
  sc.tweezers = typical_tweezers();
  sc.disc = {true, 250.0, 60.0, 10.0, 0.0, 0.0};
  const auto sharp = render(renderer, sc);
  sc.disc.du = 6000.0;  // 6 px in 1 ms; the tweezers stand still
  sc.exposure_s = 0.001;
  const auto blurred = render(renderer, sc);
  EXPECT_EQ(renderer.last_disc_samples(), 6);
  EXPECT_EQ(renderer.last_tweezers_samples(), 1);
  EXPECT_EQ(renderer.last_sample_count(), 6);
  // Away from the grain the frame is byte for byte the sharp one.
  for (int y = 0; y < sensor.height; ++y) {
    for (int x = 0; x < 220; ++x) {
      const auto i = static_cast<std::size_t>(y * sensor.width + x);
      ASSERT_EQ(blurred[i], sharp[i]) << x << ", " << y;
    }
  }
  EXPECT_NE(blurred, sharp);
}

TEST(Renderer, NoiseHasTheRequestedSigma) {
  for (const double sigma : {1.5, 4.0, 10.0}) {
    const SensorConfig sensor = small_sensor(sigma);
    Renderer renderer(sensor);
    Scene sc = full_frame(sensor);
    sc.frame_seed = 99;
    const auto img = render(renderer, sc);
    double sum = 0.0;
    double sum2 = 0.0;
    for (std::uint8_t p : img) {
      sum += p;
      sum2 += static_cast<double>(p) * p;
    }
    const double n = static_cast<double>(img.size());
    const double mean = sum / n;
    const double measured = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 90.0, 0.1 * sigma);
    EXPECT_NEAR(measured, sigma, 0.1 * sigma) << "requested " << sigma;
  }
}

TEST(Renderer, NoNoiseMeansAFlatBackdrop) {
  const SensorConfig sensor = small_sensor(0.0);
  Renderer renderer(sensor);
  const auto img = render(renderer, full_frame(sensor));
  for (std::uint8_t p : img) ASSERT_EQ(p, 90);
}

}  // namespace
}  // namespace tweezers::sim_render
