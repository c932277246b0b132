#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/rng.hpp"

namespace tweezers::sim {
namespace {

TEST(Rng, EngineIsTheStandardOne) {
  // The standard fixes mt19937_64's 10000th output for the default seed, so our draws
  // are portable as long as the transforms on top are ours.
  SimRng r(5489u);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = r.next_u64();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

TEST(Rng, SameSeedSameSequenceOtherSeedOtherSequence) {
  SimRng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    if (i == 0) {
      EXPECT_NE(x, c.normal());
    }
  }
}

TEST(Rng, UniformAndNormalHaveTheirMoments) {
  SimRng r(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform(-1.0, 3.0);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 3.0);
    su += u;
    const double g = r.normal(1.0, 2.0);
    sn += g;
    sn2 += g * g;
  }
  EXPECT_NEAR(su / n, 1.0, 0.01);
  const double mean = sn / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sn2 / n - mean * mean), 2.0, 0.02);
}

}  // namespace
}  // namespace tweezers::sim
