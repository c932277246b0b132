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
  const double g = p_.gravity_px_s2;
  // Meeting time: the grain's predicted row reaches meet_v.
  const double c = v0_ - p_.meet_v_px;
  const double disc = vd_ * vd_ - 2.0 * g * c;
  double t_meet = t;
  if (g > 0.0 && disc >= 0.0) {
    t_meet = std::max(t, (-vd_ + std::sqrt(disc)) / g);
  } else if (vd_ > 0.0) {
    t_meet = std::max(t, -c / vd_);
  }
  r.t_meet = t_meet;
  double gu = 0.0, gv = 0.0, gdu = 0.0, gdv = 0.0;
  predict(t_meet, gu, gv, gdu, gdv);
  const double travel = gv - tip_v0;  // [px] down to the meeting point
  double pu = 0.0, pv = 0.0, pdu = 0.0, pdv = 0.0;
  predict(t, pu, pv, pdu, pdv);
  r.u = pu;
  r.du = pdu;
  if (travel <= 0.0 || gdv <= 0.0 || t >= t_meet) {
    r.v = pv;
    r.dv = pdv;
    r.t_start = t;
    return r;
  }
  // From rest at constant acceleration the tip reaches the grain's speed gdv after
  // tau = 2 travel / gdv, having covered the travel.
  const double tau = 2.0 * travel / gdv;
  r.t_start = t_meet - tau;
  r.accel = gdv / tau;
  const double s = std::max(0.0, t - r.t_start);
  r.v = tip_v0 + 0.5 * r.accel * s * s;
  r.dv = r.accel * s;
  return r;
}

}  // namespace tweezers::servo
