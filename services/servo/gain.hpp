#pragma once
// Gains of the law qdot_d = J^+ (k (xi_d - xi) + xidot_d).
//
// Plane case (Eq. 10): k -> k + a (b - |dxi/dx|). |dxi/dx| is how many pixels the tip
// moves in the image per metre the kinematics say it moved. In soft-finger contact the
// tweezers move rigidly with the fingers and the ratio is the camera's scale; after
// touchdown (point contact) the tweezers pivot at the grip and the tip drags on the
// table, so the image moves less per commanded metre, and the gain rises to keep the
// tracking speed. The ratio is estimated online from successive steps.
//
// Downward case: the error decays as e(t) = e0 exp(-k t), so at closing (|e| = tol) the
// tip-grain relative image speed is k * tol. The smallest k that still reaches the
// tolerance in the time left therefore gives the lowest relative speed at impact (the
// paper's "as low as possible", so the grain is not flipped): k = ln(e0 / tol) / T.
#include <cstdint>

namespace tweezers::servo {

struct Eq10Params {
  double a = 0.0;  // [1/s per px/m]
  double b = 0.0;  // [px/m]: nominal |dxi/dx|
  double k_min = 0.0;
  double k_max = 0.0;
};

// k + a (b - rate), clamped to [k_min, k_max].
double eq10_gain(double k, double rate, const Eq10Params& p) noexcept;

struct RateEstimatorParams {
  double min_motion = 0.0;  // [m]: tip displacement below this is not used (noise)
  double smoothing = 0.0;   // in (0, 1]: weight of a new sample (first-order filter)
};

// |dxi/dx| from successive (image tip, kinematic tip) pairs.
class ImageRateEstimator {
 public:
  explicit ImageRateEstimator(RateEstimatorParams p) noexcept : p_(p) {}
  void reset() noexcept;
  // xi: measured tip [px]; x: kinematic tip position [m]. Returns the current estimate
  // (0 until the first usable displacement).
  double update(double u, double v, double x, double y, double z) noexcept;
  double rate() const noexcept { return rate_; }
  bool has_rate() const noexcept { return has_rate_; }

 private:
  RateEstimatorParams p_;
  bool has_ref_ = false;
  bool has_rate_ = false;
  double ref_u_ = 0.0, ref_v_ = 0.0, ref_x_ = 0.0, ref_y_ = 0.0, ref_z_ = 0.0;
  double rate_ = 0.0;
};

struct DownwardGainParams {
  double tolerance = 0.0;  // [px]: image error at which the grasp closes
  double time_left = 0.0;  // [s]: time to reach it (budget minus closing time)
  double k_min = 0.0;
  double k_max = 0.0;
};

// ln(e0 / tol) / T clamped to [k_min, k_max]; k_min when e0 <= tol.
double downward_gain(double initial_error, const DownwardGainParams& p) noexcept;

}  // namespace tweezers::servo
