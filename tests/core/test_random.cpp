#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/random.hpp"

using namespace tfsph;

// Known-answer vectors of Philox-4x32-10 published with Random123 (kat_vectors).
TEST(Philox, KnownAnswers) {
  auto zero = philox4x32_10({0, 0, 0, 0}, {0, 0});
  EXPECT_EQ(zero[0], 0x6627e8d5u);
  EXPECT_EQ(zero[1], 0xe169c58du);
  EXPECT_EQ(zero[2], 0xbc57ac4cu);
  EXPECT_EQ(zero[3], 0x9b00dbd8u);
  auto ones = philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu});
  EXPECT_EQ(ones[0], 0x408f276du);
  EXPECT_EQ(ones[1], 0x41c83b0eu);
  EXPECT_EQ(ones[2], 0xa20bc7c6u);
  EXPECT_EQ(ones[3], 0x6d5451fdu);
  auto pi = philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u});
  EXPECT_EQ(pi[0], 0xd16cfe09u);
  EXPECT_EQ(pi[1], 0x94fdccebu);
  EXPECT_EQ(pi[2], 0x5001e420u);
  EXPECT_EQ(pi[3], 0x24126ea1u);
}

TEST(CounterRandom, PureFunctionOfKey) {
  CounterRandom a(42), b(42), c(43);
  EXPECT_EQ(a.uniform(7, 3, RandomStream::kTest), b.uniform(7, 3, RandomStream::kTest));
  EXPECT_NE(a.uniform(7, 3, RandomStream::kTest), c.uniform(7, 3, RandomStream::kTest));
  EXPECT_NE(a.uniform(7, 3, RandomStream::kTest), a.uniform(7, 3, RandomStream::kReseeding));
  EXPECT_NE(a.uniform(7, 3, RandomStream::kTest, 0), a.uniform(7, 3, RandomStream::kTest, 1));
  EXPECT_NE(a.uniform(7, 3, RandomStream::kTest), a.uniform(8, 3, RandomStream::kTest));
  EXPECT_NE(a.uniform(7, 3, RandomStream::kTest), a.uniform(7, 4, RandomStream::kTest));
}

// Mean and variance of U[0,1) over 10^5 draws: standard errors are 0.29/sqrt(n) ~ 9e-4 for the
// mean and ~3e-4 for the variance; 5 sigma bounds.
TEST(CounterRandom, UniformMoments) {
  CounterRandom r(1);
  const int n = 100000;
  double sum = 0, sum2 = 0;
  std::set<double> distinct;
  for (int i = 0; i < n; ++i) {
    double u = r.uniform(static_cast<std::uint64_t>(i), 0, RandomStream::kTest);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    distinct.insert(u);
  }
  double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * 0.2887 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0 / 12, 5 * 0.0745 / std::sqrt(n));
  EXPECT_EQ(distinct.size(), static_cast<size_t>(n));
}
