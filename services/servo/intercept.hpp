#pragma once
// The downward case as a planned intercept (Sec. III-B-3: start at once in all directions,
// relative speed at closing as low as possible). A falling grain gains speed all the way,
// so chasing it (Eq. 8's exponential) meets it at full relative speed. Instead:
//
//   1. predict: fit the grain's image path with gravity known (the camera model gives
//      gravity in pixels at the grain's depth): v(t) = v0 + vd0 t + g t^2 / 2, u(t) = u0 +
//      ud0 t, least squares over every frame seen;
//   2. meet: the tip can accelerate down at accel_px_s2 up to speed_px_s (what the hand
//      gives it within the grip's held moment and its joint speeds). For each candidate
//      meeting time, the tip's fastest arrival at the grain's predicted row (wait, then
//      accelerate, then cruise) gives its speed there; the meeting is where the relative
//      speed is smallest (earliest on a tie), never below meet_v (kept in view);
//   3. plan: that profile (wait at the tip's row, accelerate, cruise), arriving with the
//      grain at t_m;
//   4. the servo tracks the planned point and velocity (the image law's reference), u
//      following the grain's prediction; from t_m on, the grain itself.
//
// Image coordinates [px], times [s] on the camera's clock from the first sample. Plain
// data, no allocation.

namespace tweezers::servo {

struct InterceptParams {
  double gravity_px_s2 = 0.0;  // image acceleration of a free fall (v grows downward)
  double meet_v_px = 0.0;      // lowest image row of the meeting point
  double accel_px_s2 = 0.0;    // the tip's downward acceleration the plan counts on
  double speed_px_s = 0.0;     // and its top downward speed
  int min_samples = 3;         // fit only from this many frames
};

struct InterceptRef {
  bool valid = false;  // false: not enough frames to predict
  double u = 0.0, v = 0.0, du = 0.0, dv = 0.0;
  double t_meet = 0.0;       // [s] from the first sample
  double t_start = 0.0;      // [s]: when the tip starts down
  double meet_speed = 0.0;   // [px/s]: the tip's planned speed at the meeting
  double grain_speed = 0.0;  // [px/s]: the grain's predicted speed there
};

class InterceptPlanner {
 public:
  explicit InterceptPlanner(InterceptParams p) noexcept : p_(p) { reset(); }
  void reset() noexcept;

  // One frame's grain (image position) at t [s].
  void add(double u, double v, double t) noexcept;

  // The grain's predicted position and velocity at t (valid after min_samples).
  bool predict(double t, double& u, double& v, double& du, double& dv) const noexcept;

  // Reference for the tip at t, which waited at rest on row tip_v0 since the first frame.
  // Re-planned from every call, so it follows the fit as frames come in.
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
