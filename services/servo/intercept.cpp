#include "services/servo/intercept.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::servo {

void InterceptPlanner::reset() noexcept {
  n_ = 0;
  st_ = stt_ = su_ = stu_ = sw_ = stw_ = 0.0;
  fitted_ = false;
  u0_ = ud_ = v0_ = vd_ = 0.0;
}

void InterceptPlanner::add(double u, double v, double t) noexcept {
  // v - g t^2 / 2 is a straight line in t for a free fall: both fits are linear.
  const double w = v - 0.5 * p_.gravity_px_s2 * t * t;
  ++n_;
  st_ += t;
  stt_ += t * t;
  su_ += u;
  stu_ += t * u;
  sw_ += w;
  stw_ += t * w;
  fitted_ = fit();
}

bool InterceptPlanner::fit() noexcept {
  if (n_ < std::max(p_.min_samples, 2)) return false;
  const double n = static_cast<double>(n_);
  const double det = n * stt_ - st_ * st_;
  if (!(det > 1e-12)) return false;
  ud_ = (n * stu_ - st_ * su_) / det;
  u0_ = (su_ - ud_ * st_) / n;
  vd_ = (n * stw_ - st_ * sw_) / det;
  v0_ = (sw_ - vd_ * st_) / n;
  return true;
}

bool InterceptPlanner::predict(double t, double& u, double& v, double& du,
                               double& dv) const noexcept {
  if (!fitted_) return false;
  u = u0_ + ud_ * t;
  du = ud_;
  v = v0_ + vd_ * t + 0.5 * p_.gravity_px_s2 * t * t;
  dv = vd_ + p_.gravity_px_s2 * t;
  return true;
}

InterceptRef InterceptPlanner::reference(double t, double tip_v0) const noexcept {
  InterceptRef r;
  if (!fitted_) return r;
  r.valid = true;
  const double acc = p_.accel_px_s2, top = p_.speed_px_s;
  double gu = 0.0, gv = 0.0, gdu = 0.0, gdv = 0.0;
  predict(t, gu, gv, gdu, gdv);
  r.u = gu;
  r.du = gdu;
  // Candidate meetings every millisecond until the grain reaches the lowest row (at most
  // half a second ahead).
  constexpr double kStep = 0.001;
  bool found = false;
  double best_rel = 0.0, best_tm = t, best_ts = t, best_end = 0.0, best_gdv = 0.0;
  if (acc > 0.0 && top > 0.0) {
    for (int i = 0; i <= 500; ++i) {
      const double tm = t + kStep * i;
      double u = 0.0, v = 0.0, du = 0.0, dv = 0.0;
      predict(tm, u, v, du, dv);
      if (v > p_.meet_v_px && found) break;
      const double d = v - tip_v0;  // [px] the tip's way down to the grain's row
      if (d < 0.0) continue;
      double end = 0.0, move = 0.0;
      if (d <= top * top / (2.0 * acc)) {
        end = std::sqrt(2.0 * acc * d);
        move = end / acc;
      } else {
        end = top;
        move = top / acc + (d - top * top / (2.0 * acc)) / top;
      }
      const double ts = tm - move;
      if (ts < 0.0) continue;  // not reachable from rest at the first frame
      const double rel = std::abs(dv - end);
      if (!found || rel < best_rel) {
        found = true;
        best_rel = rel;
        best_tm = tm;
        best_ts = ts;
        best_end = end;
        best_gdv = dv;
      }
      if (v > p_.meet_v_px) break;
    }
  }
  if (!found || t >= best_tm) {
    // Nothing to plan (the grain at or below the tip, or the meeting passed): the grain.
    r.v = gv;
    r.dv = gdv;
    r.t_meet = r.t_start = t;
    r.grain_speed = gdv;
    return r;
  }
  r.t_meet = best_tm;
  r.t_start = best_ts;
  r.meet_speed = best_end;
  r.grain_speed = best_gdv;
  const double s = std::max(0.0, t - best_ts);
  const double ramp = best_end / acc;  // time spent accelerating
  if (s <= ramp) {
    r.v = tip_v0 + 0.5 * acc * s * s;
    r.dv = acc * s;
  } else {
    r.v = tip_v0 + 0.5 * acc * ramp * ramp + best_end * (s - ramp);
    r.dv = best_end;
  }
  return r;
}

}  // namespace tweezers::servo
