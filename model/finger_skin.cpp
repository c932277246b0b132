#include "model/finger_skin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "model/model_error.hpp"

namespace tweezers::model {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTorsion = 3.0 * M_PI / 16.0;  // Hertzian limit moment factor

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

double youngs_modulus_from_shore_a(double shore_a) {
  if (!(shore_a >= 10.0 && shore_a <= 90.0)) {
    throw ModelError("Shore A hardness " + num(shore_a) +
                     " is outside 10..90, where Gent's relation is used");
  }
  const double mpa = 0.0981 * (56.0 + 7.62336 * shore_a) / (0.137505 * (254.0 - 2.54 * shore_a));
  return mpa * 1e6;
}

FingerSkin::FingerSkin(double youngs_modulus, double radius, double thickness)
    : e_(youngs_modulus), a_(radius), b_(thickness) {
  if (!(e_ > 0.0) || !std::isfinite(e_)) {
    throw ModelError("finger skin: Young's modulus " + num(e_) + " Pa must be > 0");
  }
  if (!(b_ > 0.0) || !std::isfinite(b_)) {
    throw ModelError("finger skin: thickness b = " + num(b_) + " m must be > 0");
  }
  if (!(a_ > b_) || !std::isfinite(a_)) {
    throw ModelError("finger skin: radius a = " + num(a_) +
                     " m must exceed thickness b = " + num(b_) + " m (Eq. 6: a > b > d)");
  }
}

double FingerSkin::max_deformation() const noexcept {
  return std::min(b_, 2.0 * a_ / 3.0);
}

double FingerSkin::max_force() const noexcept {
  const double d = max_deformation();
  return e_ * M_PI * (a_ - d) * d * d / b_;
}

double FingerSkin::normal_force_or_nan(double d) const noexcept {
  if (!(d >= 0.0) || !(d < b_) || d > 2.0 * a_ / 3.0) return kNaN;
  return e_ * M_PI * (a_ - d) * d * d / b_;
}

double FingerSkin::contact_radius_or_nan(double d) const noexcept {
  if (!(d >= 0.0) || !(d < b_) || d > 2.0 * a_ / 3.0) return kNaN;
  return std::sqrt(a_ * a_ - (a_ - d) * (a_ - d));
}

double FingerSkin::deformation_or_nan(double force) const noexcept {
  if (!(force >= 0.0) || !(force < max_force())) return kNaN;
  // F(d) rises on [0, max_deformation]: bisection converges whatever the parameters,
  // to the last bit in under 64 halvings.
  double lo = 0.0;
  double hi = max_deformation();
  for (int i = 0; i < 64 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (e_ * M_PI * (a_ - mid) * mid * mid / b_ < force) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

double FingerSkin::normal_force(double d) const {
  const double f = normal_force_or_nan(d);
  if (std::isnan(f)) {
    throw ModelError("finger skin: deformation d = " + num(d) + " m is outside [0, " +
                     num(max_deformation()) +
                     ") (Eq. 6: a > b > d, and d <= 2a/3 where Eq. 5 rises)");
  }
  return f;
}

double FingerSkin::contact_radius(double d) const {
  normal_force(d);  // same range check, same message
  return contact_radius_or_nan(d);
}

double FingerSkin::deformation(double force) const {
  const double d = deformation_or_nan(force);
  if (std::isnan(d)) {
    throw ModelError("finger skin: grip force " + num(force) + " N is outside [0, " +
                     num(max_force()) + ") N, the most this skin holds before d reaches " +
                     num(max_deformation()) + " m (Eq. 6: a > b > d)");
  }
  return d;
}

double FingerSkin::rotational_friction(double force, double mu) const noexcept {
  return kTorsion * mu * contact_radius_or_nan(deformation_or_nan(force));
}

double FingerSkin::max_moment(double force, double mu) const noexcept {
  return rotational_friction(force, mu) * force;
}

double FingerSkin::max_moment_radial_springs(double force, double mu) const noexcept {
  const double d = deformation_or_nan(force);
  const double c = contact_radius_or_nan(d);
  if (std::isnan(c)) return kNaN;
  if (c == 0.0) return 0.0;
  // dF = (2 pi E / b) (a - s) h / s r dr with s = sqrt(r^2 + h^2), h = a - d (Eq. 3-4), so
  // integral_0^c r dF = (2 pi E / b) h [a (c a / 2 - h^2 / 2 ln((c + a) / h)) - c^3 / 3],
  // using s(c) = a and integral r^2 / s dr = r s / 2 - h^2 / 2 ln(r + s).
  const double h = a_ - d;
  const double integral =
      a_ * (0.5 * c * a_ - 0.5 * h * h * std::log((c + a_) / h)) - c * c * c / 3.0;
  return mu * 2.0 * M_PI * e_ / b_ * h * integral;
}

}  // namespace tweezers::model
