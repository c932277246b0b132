#include "model/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tweezers::model {

namespace {
// load / coefficient, with a coefficient <= 0 holding nothing: any load at all overcomes it.
double ratio(double load, double coefficient) noexcept {
  if (coefficient > 0.0) return load / coefficient;
  return load > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}
}  // namespace

std::string_view to_string(ContactState state) noexcept {
  switch (state) {
    case ContactState::kSoftFinger:
      return "soft_finger";
    case ContactState::kPoint:
      return "point";
    case ContactState::kSliding:
      return "sliding";
  }
  return "unknown";
}

ContactState classify_contact(double tangential_force, double normal_force, double normal_moment,
                              double mu_ts, double mu_rs) noexcept {
  if (!std::isfinite(tangential_force) || !std::isfinite(normal_force) ||
      !std::isfinite(normal_moment) || !std::isfinite(mu_ts) || !std::isfinite(mu_rs)) {
    return ContactState::kSliding;
  }
  const double translational = ratio(std::abs(tangential_force), mu_ts);
  const double rotational = ratio(std::abs(normal_moment), mu_rs);
  if (std::max(translational, rotational) < normal_force) return ContactState::kSoftFinger;
  if (translational < normal_force && normal_force < rotational) return ContactState::kPoint;
  return ContactState::kSliding;
}

double friction_force(double tangential_force, double normal_force, double mu_ts,
                      double mu_td) noexcept {
  if (tangential_force < mu_ts * normal_force) return tangential_force;
  return mu_td * normal_force;
}

double friction_moment(double normal_moment, double normal_force, double mu_rs,
                       double mu_rd) noexcept {
  if (normal_moment < mu_rs * normal_force) return normal_moment;
  return mu_rd * normal_force;
}

}  // namespace tweezers::model
