#pragma once
// Contact states at the passive joint (Sec. II-A): Coulomb friction for the tangential
// force (Eq. 1) and, independently, for the moment about the contact normal (Eq. 2); their
// combination gives Table I.
//
// Inputs are magnitudes: F_t >= 0 the tangential force, F_n >= 0 the normal (grip) force,
// M_n >= 0 the moment about the contact normal. mu_ts, mu_td are dimensionless; the
// rotational coefficients mu_rs, mu_rd multiply a force to give a moment, so they are
// lengths [m] (finger_skin.hpp derives them from the contact radius).
#include <string_view>

namespace tweezers::model {

enum class ContactState {
  kSoftFinger,  // tool fixed to the fingers: no slip, no rotation
  kPoint,       // tool rotates about the contact normal, no slip
  kSliding,     // tool slips on the finger
};

std::string_view to_string(ContactState state) noexcept;

// Table I, literally: soft-finger when max(F_t/mu_ts, M_n/mu_rs) < F_n; point when
// F_t/mu_ts < F_n < M_n/mu_rs; sliding otherwise (so every equality is sliding).
// Non-positive coefficients or non-finite inputs give sliding: nothing holds the tool.
ContactState classify_contact(double tangential_force, double normal_force, double normal_moment,
                              double mu_ts, double mu_rs) noexcept;

// Eq. 1: the friction force is F_t while it sticks (F_t < mu_ts F_n), mu_td F_n once it
// slides.
double friction_force(double tangential_force, double normal_force, double mu_ts,
                      double mu_td) noexcept;

// Eq. 2: the friction moment is M_n while it sticks (M_n < mu_rs F_n), mu_rd F_n once it
// turns.
double friction_moment(double normal_moment, double normal_force, double mu_rs,
                       double mu_rd) noexcept;

}  // namespace tweezers::model
