#pragma once
// Renders a Scene into a caller's mono8 buffer (e.g. Frame.data, stride == ROI width).
//
//   sim_render::Renderer renderer(sensor);        // validates, precomputes noise rows
//   renderer.render(scene, std::span(frame.data()));  // per frame, no allocation
//
// Cost is a copy per background row plus shading work only inside each primitive's
// per-row extent, so a full 1280x1024 frame stays far below a 1 ms frame period.
// A Renderer owns scratch rows: use one per thread.
#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/coverage.hpp"
#include "sim/render/noise_table.hpp"
#include "sim/render/scene.hpp"
#include "sim/render/scene_check.hpp"

namespace tweezers::sim_render {

class RenderError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Renderer {
 public:
  explicit Renderer(const SensorConfig& sensor);  // throws RenderError

  // Another noise level on the same sensor (a trial's draw): rescales the noise table,
  // far cheaper than building a renderer. Throws RenderError outside
  // [0, 50] grey levels.
  void set_noise_sigma(double sigma);

  // Throws RenderError (naming the field) when check_scene() refuses the scene or out is
  // smaller than roi.width * roi.height; writes exactly that many bytes otherwise.
  void render(const Scene& scene, std::span<std::uint8_t> out);

  // Blur samples the last render() used (1 without motion): the grain's and the
  // tweezers' (each layer is sampled by its own travel), and the larger of the two.
  int last_disc_samples() const noexcept { return disc_samples_; }
  int last_tweezers_samples() const noexcept { return tweezers_samples_; }
  int last_sample_count() const noexcept { return std::max(disc_samples_, tweezers_samples_); }
  const SensorConfig& sensor() const noexcept { return sensor_; }

 private:
  struct DiscSample {
    double u = 0.0;
    double v = 0.0;
  };
  struct Span {
    int lo = 0;  // first pixel column, inclusive
    int hi = 0;  // last pixel column, exclusive; lo >= hi means empty
  };

  void prepare(const Scene& scene);
  void render_row(const Scene& scene, int y, std::uint8_t* out_row);
  // Each sample's span of the row for the grain and the tweezers (into disc_spans_,
  // tweezers_spans_), and the columns anything but the flat backdrop touches.
  Span row_spans(const Scene& scene, int y) noexcept;
  // The dirty columns: backdrop, grain and tweezers blurred over their samples, noise.
  void composite(const Scene& scene, int y, Span dirty, std::uint32_t offset,
                 std::uint8_t* out) noexcept;
  Span disc_span(int k, int y) const noexcept;
  Span tweezers_span(int k, int y) noexcept;  // also notes the edges the row meets
  void shade_disc(int k, int y, Span span) noexcept;
  void shade_tweezers(int k, int y, Span span) noexcept;

  SensorConfig sensor_;
  NoiseTable noise_;
  std::vector<std::uint8_t> background_row_;  // clamp(background + noise), per table entry
  std::vector<std::uint8_t> table_row_;       // clamp(table grey + noise)

  // Per-frame state, sized at construction.
  int disc_samples_ = 1;
  int tweezers_samples_ = 1;
  int roi_lo_ = 0;
  int roi_hi_ = 0;
  DiscSample disc_[kMaxBlurSamples];
  ConvexPolygon tweezers_[kMaxBlurSamples];
  // Vertical extent of each sample's outline, so rows away from it skip the span search.
  double tweezers_top_[kMaxBlurSamples] = {};
  double tweezers_bottom_[kMaxBlurSamples] = {};
  double tweezers_top_all_ = 0.0;  // over all samples
  double tweezers_bottom_all_ = 0.0;
  double disc_top_ = 0.0;  // rows the grain can touch during the exposure
  double disc_bottom_ = 0.0;
  int tweezers_edges_[kMaxBlurSamples][ConvexPolygon::kMaxVertices];
  int tweezers_edge_count_[kMaxBlurSamples];
  double disc_radius_ = 0.0;
  double lit_grey_ = 0.0;
  double shadow_grey_ = 0.0;
  float tweezers_grey_ = 0.0f;
  double light_[3] = {0.0, 0.0, 1.0};
  ConvexPolygon::Edge table_edge_{};
  Span disc_spans_[kMaxBlurSamples];
  Span tweezers_spans_[kMaxBlurSamples];
  // Scratch rows, indexed by sensor column.
  std::vector<float> base_;       // the backdrop (background / table)
  std::vector<float> disc_sum_;   // sum over samples of grain coverage * (grain - backdrop)
  std::vector<float> cover_sum_;  // sum over samples of tweezers coverage
};

}  // namespace tweezers::sim_render
