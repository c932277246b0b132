#pragma once
// Whole-frame acquisition: a subsampled scan that labels bright and dark blobs (runs of
// scan samples joined by union-find), picks the target disc and the tweezers silhouette,
// and returns coarse positions for the full-resolution refinement. The frame is read
// once: the scan samples are copied into a small grid (which stays in the L1 cache), and
// the background, the classes and the runs all come from that grid. Workspace is sized
// once for the largest frame, so run() allocates nothing.
#include <cstdint>
#include <vector>

#include "services/tracker/config.hpp"
#include "services/tracker/image.hpp"

namespace tweezers::tracker {

struct Candidate {
  bool found = false;
  double x = 0.0;  // local pixel coordinates of the blob centroid
  double y = 0.0;
  double radius = 0.0;  // equivalent-disc radius from the blob area [px]
  double level = 0.0;   // mean grey level of the blob's samples
};

struct SilhouetteCandidate {
  bool found = false;
  double tip_x = 0.0;  // the scanned sample farthest along the axis (coarse tip)
  double tip_y = 0.0;
  double axis_x = 1.0;  // unit long axis, pointing from the base toward the tip
  double axis_y = 0.0;
  double level = 0.0;  // mean grey level of the blob's samples
};

struct AcquisitionResult {
  double background = 0.0;  // mode of the frame's grey levels
  Candidate target;
  SilhouetteCandidate tweezers;
  bool overflow = false;  // more blobs than the workspace holds: the largest may be missed
};

class Acquirer {
 public:
  Acquirer(const AcquisitionConfig& acq, const TargetConfig& target, const TipConfig& tip,
           int max_width, int max_height);

  // img must be no larger than the sizes given at construction.
  void run(const ImageView& img, AcquisitionResult& out) noexcept;

 private:
  struct Blob {
    std::uint8_t cls = 0;
    int n = 0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sgrey = 0;
    int min_x = 0, max_x = 0, min_y = 0, max_y = 0;
    int root = 0;
  };
  static constexpr std::size_t kMaxBlobs = 4096;

  // Consecutive same-class samples of one scan row (grid coordinates, x1 inclusive).
  struct Run {
    int y = 0;
    int x0 = 0;
    int x1 = 0;
    std::uint8_t cls = 0;
    double sgrey = 0;
  };

  // Labels the grid rows into runs_ and parent_; returns the number of runs.
  int label_runs(int gw, int gh, double bright_thr, double dark_thr,
                 AcquisitionResult& out) noexcept;
  int find(int i) noexcept;
  void unite(int a, int b) noexcept;
  void pick_target(int blobs, AcquisitionResult& out) const noexcept;
  void pick_tweezers(const ImageView& img, int runs, int blobs, AcquisitionResult& out) noexcept;

  AcquisitionConfig acq_;
  TargetConfig target_;
  TipConfig tip_;
  int grid_w_ = 0;
  int grid_h_ = 0;
  std::vector<Run> runs_;
  std::vector<std::int32_t> parent_;  // per run; a root holds -1, or -(blob + 2) once numbered
  std::vector<Blob> blobs_;
  std::vector<std::uint8_t> grid_;     // the scan samples, row-major, gw per row
  std::vector<std::uint8_t> classes_;  // one grid row's classes, padded to whole words
  std::vector<std::uint32_t> histogram_;
};

}  // namespace tweezers::tracker
