#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/random.hpp"

using namespace tfsph;

namespace {
double serial_exact(const std::vector<double>& v) {
  ExactAccumulator a;
  for (double x : v) a.add(x);
  return a.value();
}
std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
// Values spanning 40 decades with both signs: a naive sum depends on the order.
std::vector<double> wide_values(size_t n) {
  CounterRandom r(9);
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) {
    double u = r.uniform(i, 0, RandomStream::kTest), s = r.uniform(i, 0, RandomStream::kTest, 1);
    v[i] = (s < 0.5 ? -1 : 1) * std::pow(10.0, 40 * u - 20);
  }
  return v;
}
}  // namespace

TEST(ExactSum, CancellationIsExact) {
  EXPECT_EQ(serial_exact({1e100, 1.0, -1e100}), 1.0);
  // 0.1 + 0.2 - 0.3 of the three doubles is exactly representable in long double's 64 bits.
  long double exact = static_cast<long double>(0.1) + static_cast<long double>(0.2) - static_cast<long double>(0.3);
  EXPECT_EQ(serial_exact({0.1, 0.2, -0.3}), static_cast<double>(exact));
  EXPECT_EQ(serial_exact({}), 0.0);
  EXPECT_EQ(serial_exact({-2.5}), -2.5);
  EXPECT_EQ(serial_exact({5e-324, 5e-324}), 1e-323);  // subnormals
  EXPECT_EQ(serial_exact({1.7976931348623157e308, -1.7976931348623157e308, 3.0}), 3.0);
  EXPECT_TRUE(std::isnan(serial_exact({1.0, NAN})));
  EXPECT_TRUE(std::isinf(serial_exact({1.0, INFINITY})));
}

TEST(ExactSum, CorrectlyRounded) {
  // 1 + 2^-53 + 2^-106: the exact sum lies just above the halfway point, so it rounds up.
  EXPECT_EQ(serial_exact({1.0, std::ldexp(1.0, -53), std::ldexp(1.0, -106)}), 1.0 + std::ldexp(1.0, -52));
  // Exactly halfway: ties to even (down to 1.0).
  EXPECT_EQ(serial_exact({1.0, std::ldexp(1.0, -53)}), 1.0);
  // Integers: the exact sum is known.
  std::vector<double> ints(1000);
  std::iota(ints.begin(), ints.end(), -400.0);
  EXPECT_EQ(serial_exact(ints), 1000.0 * (-400 + 599) / 2);
}

TEST(ExactSum, IndependentOfOrder) {
  auto v = wide_values(5000);
  double forward = serial_exact(v);
  std::reverse(v.begin(), v.end());
  EXPECT_EQ(bits(serial_exact(v)), bits(forward));
  std::sort(v.begin(), v.end());
  EXPECT_EQ(bits(serial_exact(v)), bits(forward));
}

// The global sum is bitwise equal to the serial exact sum whatever the rank count and however
// the data are split across ranks.
TEST(ExactSum, GlobalSumIsRankCountIndependent) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  auto all = wide_values(20000);
  const double expected = serial_exact(all);
  for (int split = 0; split < 2; ++split) {
    std::vector<double> mine;
    for (size_t i = 0; i < all.size(); ++i) {
      // split 0: contiguous slabs; split 1: round robin
      int owner = split == 0 ? static_cast<int>(i * static_cast<size_t>(size) / all.size()) : static_cast<int>(i % static_cast<size_t>(size));
      if (owner == rank) mine.push_back(all[i]);
    }
    EXPECT_EQ(bits(exact_global_sum(MPI_COMM_WORLD, mine)), bits(expected));
  }
  ExactAccumulator a, b;
  a.add(rank + 1.0);
  b.add(-(rank + 1.0) * 0.5);
  ExactAccumulator both[] = {a, b};
  allreduce_accumulators(MPI_COMM_WORLD, both);
  EXPECT_EQ(both[0].value(), size * (size + 1) / 2.0);
  EXPECT_EQ(both[1].value(), -size * (size + 1) / 4.0);
}
