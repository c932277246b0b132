#pragma once
// The downward case as a planned intercept (Sec. III-B-3: start at once in all directions,
// relative speed at closing as low as possible). A falling grain gains speed all the way,
// so chasing it (Eq. 8's exponential) meets it at full relative speed. Instead:
//
//   1. predict: fit the grain's image path with gravity known (the camera model gives
//      gravity in pixels at the grain's depth): v(t) = v0 + vd0 t + g t^2 / 2, u(t) = u0 +
//      ud0 t, least squares over every frame seen;
//   2. meet: the meeting row is low in the view (meet_v), reached at t_m;
//   3. plan: the tip waits, then accelerates down at a constant rate so that at t_m it is
//      at the grain's predicted point moving at the grain's predicted speed (constant
//      acceleration from rest covers half of speed x time: tau = 2 d / vd(t_m));
//   4. the servo tracks the planned point and velocity (the image law's reference), u
//      following the grain's prediction; from t_m on, the grain itself.
//
// Image coordinates [px], times [s] on the camera's clock from the first sample. Plain
// data, no allocation.
#include <array>
#include <cstdint>

namespace tweezers::servo {

struct InterceptParams {
  double gravity_px_s2 = 0.0;  // image acceleration of a free fall (v grows downward)
  double meet_v_px = 0.0;      // image row of the meeting point
  int min_samples = 3;         // fit only from this many frames
};

struct InterceptRef {
  bool valid = false;  // false: not enough frames to predict
  double u = 0.0, v = 0.0, du = 0.0, dv = 0.0;
  double t_meet = 0.0;   // [s] from the first sample
  double t_start = 0.0;  // [s]: when the tip starts down
  double accel = 0.0;    // [px/s^2]: the tip's planned acceleration
};

class InterceptPlanner {
 public:
  explicit InterceptPlanner(InterceptParams p) noexcept : p_(p) { reset(); }
  void reset() noexcept;

  // One frame's grain (image position) at t [s].
  void add(double u, double v, double t) noexcept;

  // The grain's predicted position and velocity at t (valid after min_samples).
  bool predict(double t, double& u, double& v, double& du, double& dv) const noexcept;

  // Reference for the tip at t given where it started (u0, v0: its position when the plan
  // was first made, at rest). The plan is refreshed with every new sample.
  InterceptRef reference(double t, double tip_v0) const noexcept;

  int samples() const noexcept { return n_; }

 private:
  bool fit() noexcept;
  InterceptParams p_;
  int n_ = 0;
  // Running sums for the two straight-line fits (u and v - g t^2 / 2 against t).
  double st_ = 0.0, stt_ = 0.0, su_ = 0.0, stu_ = 0.0, sw_ = 0.0, stw_ = 0.0;
  bool fitted_ = false;
  double u0_ = 0.0, ud_ = 0.0, v0_ = 0.0, vd_ = 0.0;
};

}  // namespace tweezers::servo
