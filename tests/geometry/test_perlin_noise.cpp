// Perlin gradient noise: deterministic from the seed, zero on the lattice, bounded, smooth.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/perlin_noise.hpp"

namespace {

using tfsph::PerlinNoise;

TEST(PerlinNoise, DeterministicFromSeedAndChannel) {
  const PerlinNoise a(7), b(7), c(8), d(7, 1);
  int differ_seed = 0, differ_channel = 0;
  for (int k = 0; k < 200; ++k) {
    const double x = 0.37 * k, y = 0.11 * k + 0.5, z = 0.23 * k - 3.0;
    EXPECT_EQ(a(x, y, z), b(x, y, z));  // bitwise: a pure function of (seed, channel, x)
    differ_seed += a(x, y, z) != c(x, y, z);
    differ_channel += a(x, y, z) != d(x, y, z);
  }
  // Another seed or channel gives another table, so almost every value differs (values at
  // exact lattice points are 0 for all tables; these sample points avoid them).
  EXPECT_GT(differ_seed, 190);
  EXPECT_GT(differ_channel, 190);
}

TEST(PerlinNoise, ZeroOnLatticePointsAndPeriodic) {
  const PerlinNoise n(3);
  for (int i = -3; i < 4; ++i)
    for (int j = -3; j < 4; ++j) EXPECT_EQ(n(i, j, 2 * i - j), 0.0);  // every gradient dotted with d = 0
  // The table repeats every 256 lattice cells; dyadic fractions keep x − floor(x) exact, so the
  // shifted values are bitwise equal.
  EXPECT_EQ(n(0.25, 0.625, 0.875), n(256.25, 0.625 - 512.0, 0.875 + 256.0));
  EXPECT_NE(n(0.25, 0.625, 0.875), 0.0);
}

TEST(PerlinNoise, BoundedAndNotTrivial) {
  const PerlinNoise n(2021);
  double lo = 0.0, hi = 0.0, sum2 = 0.0;
  const int m = 40;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const double v = n(0.173 * i, 0.191 * j, 0.157 * k);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum2 += v * v;
      }
  // Rigorous bound: each corner term |g·d| <= |g||d| <= √2·√3 and the weights sum to 1.
  EXPECT_LE(hi, std::sqrt(6.0));
  EXPECT_GE(lo, -std::sqrt(6.0));
  // Classic 3D Perlin noise stays within about ±1.04 in practice; ±1.1 leaves margin.
  EXPECT_LT(hi, 1.1);
  EXPECT_GT(lo, -1.1);
  // And it is not flat: the RMS of gradient noise is about 0.2–0.3 (> 0.1 asserted), with both signs.
  EXPECT_GT(std::sqrt(sum2 / (m * m * m)), 0.1);
  EXPECT_GT(hi, 0.4);
  EXPECT_LT(lo, -0.4);
}

TEST(PerlinNoise, SmoothSecondDifferences) {
  // C² noise: the central second difference is O(δ²) with a bounded second derivative, so
  // halving δ divides the largest second difference by about 4 (the ratio is near 4; > 3 asserted),
  // and first differences shrink linearly (no jumps across cell faces, which these lines cross).
  const PerlinNoise n(11);
  auto max_second = [&](double delta) {
    double worst = 0.0, worst_first = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double x = 0.0031 * k, y = 0.5 + 0.0017 * k, z = 0.25 + 0.0023 * k;
      const double c = n(x, y, z);
      const double p = n(x + delta, y + delta, z + delta), m = n(x - delta, y - delta, z - delta);
      worst = std::max(worst, std::fabs(p - 2.0 * c + m));
      worst_first = std::max(worst_first, std::fabs(p - c));
    }
    return std::pair<double, double>(worst, worst_first);
  };
  const auto [s1, f1] = max_second(1e-3);
  const auto [s2, f2] = max_second(5e-4);
  EXPECT_GT(s1 / s2, 3.0);
  EXPECT_LT(s1 / s2, 5.0);
  EXPECT_GT(f1 / f2, 1.7);  // first differences linear in δ: ratio about 2
  EXPECT_LT(f1 / f2, 2.3);
  EXPECT_LT(f1, 1e-3 * 10.0);  // a gradient below about 10 per lattice unit along (1,1,1)
}

}  // namespace
