// The elastic fingertip: Eq. 5 against the integral of Eqs. 3-4, its inverse, Eq. 6's
// refusals, Gent's relation, and the paper's design trends.
#include <gtest/gtest.h>

#include <cmath>

#include "model/finger_skin.hpp"
#include "model/model_error.hpp"

namespace tweezers::model {
namespace {

// Eqs. 3-4 integrated over the contact disc by composite Simpson: the radially distributed
// springs of Fig. 3, each compressed by a - sqrt(r^2 + (a-d)^2), projected on the normal.
double integrate_eq3(double e, double a, double b, double d) {
  const double h = a - d;
  const double c = std::sqrt(a * a - h * h);
  const int n = 2000;
  const auto integrand = [&](double r) {
    const double s = std::sqrt(r * r + h * h);
    return (a - s) * h / s * r;
  };
  double sum = integrand(0.0) + integrand(c);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(c * i / n);
  return e * 2.0 * M_PI / b * sum * c / (3.0 * n);
}

TEST(Eq5, MatchesTheIntegralOfEqs3And4) {
  for (const double e : {0.5e6, 1.14e6, 2.46e6}) {
    for (const double a : {0.006, 0.008, 0.012}) {
      const double b = 0.4 * a;
      const FingerSkin skin(e, a, b);
      for (const double frac : {0.05, 0.3, 0.7, 0.95}) {
        const double d = frac * skin.max_deformation();
        const double closed = skin.normal_force(d);
        const double numeric = integrate_eq3(e, a, b, d);
        EXPECT_NEAR(closed / numeric, 1.0, 1e-9) << "E " << e << " a " << a << " d " << d;
      }
    }
  }
}

TEST(Eq5, DeformationInvertsTheForce) {
  const FingerSkin skin(1.14e6, 0.008, 0.003);
  for (const double f : {0.0, 0.01, 0.5, 2.0, 10.0, 0.999 * skin.max_force()}) {
    const double d = skin.deformation(f);
    EXPECT_NEAR(skin.normal_force(d), f, 1e-9 * std::max(1.0, f)) << f;
    EXPECT_LT(d, skin.thickness());
  }
}

TEST(Eq5, ContactRadius) {
  const FingerSkin skin(1.14e6, 0.008, 0.003);
  EXPECT_DOUBLE_EQ(skin.contact_radius(0.0), 0.0);
  EXPECT_NEAR(skin.contact_radius(0.001), std::sqrt(0.008 * 0.008 - 0.007 * 0.007), 1e-15);
}

TEST(Eq6, RefusesASkinThickerThanTheFinger) {
  EXPECT_THROW(FingerSkin(1e6, 0.003, 0.003), ModelError);
  EXPECT_THROW(FingerSkin(1e6, 0.002, 0.003), ModelError);
  EXPECT_THROW(FingerSkin(1e6, 0.008, 0.0), ModelError);
  EXPECT_THROW(FingerSkin(0.0, 0.008, 0.003), ModelError);
  try {
    FingerSkin(1e6, 0.002, 0.003);
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("Eq. 6"), std::string::npos) << e.what();
  }
}

TEST(Eq6, RefusesADeformationThroughTheSkin) {
  const FingerSkin skin(1.14e6, 0.008, 0.003);
  EXPECT_THROW(skin.normal_force(0.003), ModelError);
  EXPECT_THROW(skin.normal_force(0.004), ModelError);
  EXPECT_THROW(skin.normal_force(-1e-6), ModelError);
  EXPECT_THROW(skin.deformation(skin.max_force()), ModelError);
  EXPECT_THROW(skin.deformation(-0.1), ModelError);
  EXPECT_TRUE(std::isnan(skin.deformation_or_nan(2.0 * skin.max_force())));
  EXPECT_TRUE(std::isnan(skin.rotational_friction(2.0 * skin.max_force(), 0.8)));
}

TEST(Eq6, ThickSkinStopsAtTheTopOfTheForceCurve) {
  // b > 2a/3: F(d) peaks at d = 2a/3 inside the skin; beyond it Eq. 5 would fall.
  const FingerSkin skin(1e6, 0.009, 0.0075);
  EXPECT_DOUBLE_EQ(skin.max_deformation(), 0.006);
  EXPECT_THROW(skin.normal_force(0.0065), ModelError);
}

TEST(Gent, ShoreAToYoungsModulus) {
  EXPECT_NEAR(youngs_modulus_from_shore_a(30.0) / 1e6, 1.1424, 1e-3);
  EXPECT_NEAR(youngs_modulus_from_shore_a(50.0) / 1e6, 2.4558, 1e-3);
  EXPECT_LT(youngs_modulus_from_shore_a(30.0), youngs_modulus_from_shore_a(50.0));
  EXPECT_THROW(youngs_modulus_from_shore_a(5.0), ModelError);
  EXPECT_THROW(youngs_modulus_from_shore_a(95.0), ModelError);
  EXPECT_THROW(youngs_modulus_from_shore_a(std::nan("")), ModelError);
}

TEST(Torsion, HertzianLimitMoment) {
  const FingerSkin skin(1.14e6, 0.008, 0.003);
  const double f = 2.0;
  const double c = skin.contact_radius(skin.deformation(f));
  EXPECT_NEAR(skin.rotational_friction(f, 0.8), 3.0 * M_PI / 16.0 * 0.8 * c, 1e-15);
  EXPECT_NEAR(skin.max_moment(f, 0.8), skin.rotational_friction(f, 0.8) * f, 1e-15);
}

TEST(Torsion, RadialSpringMomentMatchesItsIntegral) {
  const FingerSkin skin(1.14e6, 0.008, 0.003);
  const double mu = 0.8;
  for (const double f : {0.1, 1.0, 3.0, 20.0}) {
    const double d = skin.deformation(f);
    const double h = 0.008 - d;
    const double c = skin.contact_radius(d);
    const int n = 4000;
    const auto r_df = [&](double r) {  // r * dF/dr of Eqs. 3-4
      const double s = std::sqrt(r * r + h * h);
      return r * (1.14e6 * 2.0 * M_PI * r / 0.003) * (0.008 - s) * h / s;
    };
    double sum = r_df(0.0) + r_df(c);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * r_df(c * i / n);
    const double numeric = mu * sum * c / (3.0 * n);
    EXPECT_NEAR(skin.max_moment_radial_springs(f, mu) / numeric, 1.0, 1e-8) << f;
    // Same order as the Hertzian limit (both are mu F times a fraction of c).
    const double ratio = skin.max_moment_radial_springs(f, mu) / skin.max_moment(f, mu);
    EXPECT_GT(ratio, 0.5) << f;
    EXPECT_LT(ratio, 2.0) << f;
  }
  EXPECT_EQ(skin.max_moment_radial_springs(0.0, mu), 0.0);
  EXPECT_TRUE(std::isnan(skin.max_moment_radial_springs(1e6, mu)));
}

// The paper's trends (Sec. II-B): softer, larger, thicker-skinned fingers deform more,
// touch over a larger area and so have more rotational friction at the same grip force.
TEST(Trends, SofterLargerThickerGiveMoreRotationalFriction) {
  const double f = 1.0;
  const double mu = 0.8;
  const FingerSkin base(2.0e6, 0.008, 0.003);
  const FingerSkin softer(1.0e6, 0.008, 0.003);
  const FingerSkin larger(2.0e6, 0.012, 0.003);
  const FingerSkin thicker(2.0e6, 0.008, 0.005);
  const double r0 = base.rotational_friction(f, mu);
  EXPECT_GT(softer.rotational_friction(f, mu), r0);
  EXPECT_GT(larger.rotational_friction(f, mu), r0);
  EXPECT_GT(thicker.rotational_friction(f, mu), r0);
  EXPECT_GT(softer.deformation(f), base.deformation(f));
  // And more grip gives more friction moment.
  EXPECT_GT(base.rotational_friction(2.0 * f, mu), r0);
}

}  // namespace
}  // namespace tweezers::model
