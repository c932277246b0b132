#pragma once
// The elastic fingertip of Sec. II-B: a hemisphere of radius a covered by a skin of
// thickness b and Young's modulus E, pressed by d against a flat (the tweezers' side).
//
//   F(d) = E pi (a - d) d^2 / b          (Eq. 5, the integral of Eqs. 3-4)
//   a > b > d                            (Eq. 6)
//   contact radius c(d) = sqrt(a^2 - (a - d)^2)
//
// Torsional friction (the paper gives none; this is the model we use):
//   M_max = (3 pi / 16) mu c F_n, i.e. mu_r = (3 pi / 16) mu c,
// the limit moment of a Hertzian pressure distribution over a circle of radius c with
// Coulomb friction mu (Howe & Cutkosky, "Practical force-motion models for sliding
// manipulation", IJRR 15(6), 1996; Xydas & Kao, "Modeling of contact mechanics and
// friction limit surfaces for soft fingers in robotics", IJRR 18(9), 1999). It grows with
// c, so a softer, larger or thicker-skinned finger holds a larger moment (the trend the
// paper states).
//
// F(d) rises on [0, 2a/3] and falls after; only the rising branch is physical, so the
// largest usable deformation is min(b, 2a/3) and max_force() is F there.
#include <string_view>

namespace tweezers::model {

// Young's modulus [Pa] from Shore A hardness by Gent's relation (A. N. Gent, "On the
// relation between indentation hardness and Young's modulus", Trans. Inst. Rubber Ind. 34,
// 1958): E [MPa] = 0.0981 (56 + 7.62336 S) / (0.137505 (254 - 2.54 S)). Throws ModelError
// outside 10 <= S <= 90, where the relation is not used.
double youngs_modulus_from_shore_a(double shore_a);

class FingerSkin {
 public:
  // Throws ModelError unless E > 0 and a > b > 0 (Eq. 6), naming the value.
  FingerSkin(double youngs_modulus, double radius, double thickness);

  double youngs_modulus() const { return e_; }
  double radius() const { return a_; }
  double thickness() const { return b_; }

  // Largest deformation on the physical branch, min(b, 2a/3) (exclusive when it is b).
  double max_deformation() const noexcept;
  // F at max_deformation(): grip forces at or above it cannot be held (Eq. 6).
  double max_force() const noexcept;

  // Eq. 5. Throws ModelError when d < 0 or d >= b (Eq. 6) or d > 2a/3.
  double normal_force(double deformation) const;
  // Inverse of Eq. 5 on the rising branch. Throws ModelError when F < 0 or F >= max_force().
  double deformation(double normal_force) const;
  double contact_radius(double deformation) const;  // throws as normal_force

  // Per-cycle forms: NaN instead of throwing.
  double normal_force_or_nan(double deformation) const noexcept;
  double deformation_or_nan(double normal_force) const noexcept;
  double contact_radius_or_nan(double deformation) const noexcept;

  // mu_r = (3 pi / 16) mu c(d(F)) [m]; NaN when F is out of range.
  double rotational_friction(double normal_force, double mu) const noexcept;
  // M_max = mu_r(F) F: the largest moment about the normal held without turning.
  double max_moment(double normal_force, double mu) const noexcept;
  // Cross-check from the paper's own skin model instead of Hertz: Coulomb friction mu under
  // the radially distributed springs of Fig. 3 / Eq. 3, M = mu * integral of r dF over the
  // contact disc (closed form). NaN when F is out of range. Not used by the grip analysis.
  double max_moment_radial_springs(double normal_force, double mu) const noexcept;

 private:
  double e_;
  double a_;
  double b_;
};

}  // namespace tweezers::model
