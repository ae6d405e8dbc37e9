#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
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

namespace {
// The accumulator as it was before add() read the IEEE-754 fields (frexp/ldexp), kept as an
// independent reference: both are exact, so every sum must round to the same bits.
class FrexpAccumulator {
 public:
  void add(double x) {
    if (!std::isfinite(x)) {
      special_ |= std::isnan(x) ? 1 : (x > 0 ? 2 : 4);
      return;
    }
    if (x == 0.0) return;
    int exponent = 0;
    double fraction = std::frexp(std::fabs(x), &exponent);
    auto mantissa = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
    int low_bit = exponent - 53;
    if (low_bit < kLowBit) {
      mantissa >>= (kLowBit - low_bit);
      low_bit = kLowBit;
    }
    int position = low_bit - kLowBit;
    int k = position / 32, shift = position % 32;
    Wide v = static_cast<Wide>(mantissa) << shift;
    std::int64_t sign = x < 0 ? -1 : 1;
    limb_[k] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(v) & 0xffffffffu);
    limb_[k + 1] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(v >> 32) & 0xffffffffu);
    limb_[k + 2] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(v >> 64));
  }
  double value() const {
    if (special_ & 1 || (special_ & 6) == 6) return std::numeric_limits<double>::quiet_NaN();
    if (special_ & 2) return std::numeric_limits<double>::infinity();
    if (special_ & 4) return -std::numeric_limits<double>::infinity();
    FrexpAccumulator a = *this;
    a.normalise();
    bool negative = a.limb_[kLimbs - 1] < 0;
    if (negative) {
      for (auto& l : a.limb_) l = -l;
      a.normalise();
    }
    int top = kLimbs - 1;
    while (top >= 0 && a.limb_[top] == 0) --top;
    if (top < 0) return 0.0;
    Wide head = 0;
    int lowest = top - 2;
    for (int k = top; k >= lowest; --k) head = (head << 32) | (k >= 0 ? static_cast<std::uint64_t>(a.limb_[k]) : 0u);
    bool sticky = false;
    for (int k = lowest - 1; k >= 0; --k) sticky |= a.limb_[k] != 0;
    int nbits = 0;
    for (Wide t = head; t; t >>= 1) ++nbits;
    int drop = nbits > 64 ? nbits - 64 : 0;
    Wide dropped = drop ? head & ((static_cast<Wide>(1) << drop) - 1) : 0;
    auto kept = static_cast<std::uint64_t>(head >> drop);
    if (dropped != 0 || sticky) kept |= 1u;
    double result = static_cast<double>(std::ldexp(static_cast<long double>(kept), drop + 32 * lowest + kLowBit));
    return negative ? -result : result;
  }

 private:
  __extension__ typedef unsigned __int128 Wide;
  static constexpr int kLimbs = 68;
  static constexpr int kLowBit = -1074;
  void normalise() {
    for (int k = 0; k < kLimbs - 1; ++k) {
      std::int64_t carry = limb_[k] >> 32;
      limb_[k] -= carry * (1ll << 32);
      limb_[k + 1] += carry;
    }
  }
  std::array<std::int64_t, kLimbs> limb_{};
  std::int32_t special_ = 0;
};

double from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

// A double of random sign and mantissa whose biased exponent is drawn by `kind`: any, subnormal
// (0), near 1, the largest, the smallest normals, or ±0.
double random_double(std::mt19937_64& rng, int kind) {
  const std::uint64_t r = rng();
  const std::uint64_t sign = r & (std::uint64_t{1} << 63), mantissa = r & ((std::uint64_t{1} << 52) - 1);
  std::uint64_t biased = 0;
  switch (kind) {
    case 0: biased = rng() % 2047; break;                 // every finite exponent
    case 1: biased = 0; break;                            // subnormal
    case 2: biased = 1023 - 30 + rng() % 60; break;       // |x| near 1
    case 3: biased = 2046 - rng() % 8; break;             // huge
    case 4: biased = 1 + rng() % 8; break;                // smallest normals
    default: return sign ? -0.0 : 0.0;
  }
  return from_bits(sign | (biased << 52) | mantissa);
}
}  // namespace

// Randomised against the frexp implementation: random lengths and exponent mixes, with
// cancellation (values added again negated), partial sums read as the sequence grows, and
// specials. Every value() must have the same bits (both are exact, so this cannot be loosened).
TEST(ExactSum, BitManipulationAddMatchesFrexpReference) {
  std::mt19937_64 rng(20261213);
  size_t compared = 0;
  for (int sequence = 0; sequence < 20000; ++sequence) {
    ExactAccumulator fast;
    FrexpAccumulator reference;
    const int length = 1 + static_cast<int>(rng() % 64);
    const int mix = static_cast<int>(rng() % 7);  // 0..5: one kind; 6: every kind mixed
    std::vector<double> added;
    for (int i = 0; i < length; ++i) {
      double x;
      if (!added.empty() && rng() % 4 == 0) {
        x = -added[rng() % added.size()];  // cancellation
      } else {
        x = random_double(rng, mix == 6 ? static_cast<int>(rng() % 6) : mix);
      }
      added.push_back(x);
      fast.add(x);
      reference.add(x);
      if (rng() % 8 == 0 || i + 1 == length) {
        ASSERT_EQ(bits(fast.value()), bits(reference.value())) << "sequence " << sequence << " after " << i + 1;
        ++compared;
      }
    }
    // The exact negation of everything added cancels to +0.
    for (double x : added) fast.add(-x);
    ASSERT_EQ(bits(fast.value()), bits(0.0));
  }
  EXPECT_GT(compared, 20000u);
  // Specials: the same precedence (NaN, then +inf and −inf together give NaN).
  for (double s : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()}) {
    ExactAccumulator fast;
    FrexpAccumulator reference;
    for (double x : {1.0, s, -3.0}) {
      fast.add(x);
      reference.add(x);
    }
    EXPECT_EQ(bits(fast.value()), bits(reference.value()));
  }
  ExactAccumulator both;
  both.add(std::numeric_limits<double>::infinity());
  both.add(-std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(both.value()));
}

// Sums of huge values overflow the double range only at value(); and long sums of the largest
// double stay exact in the limbs (the top limb has room for the carries).
TEST(ExactSum, HugeSumsAndMerge) {
  const double big = std::numeric_limits<double>::max();
  ExactAccumulator a, b;
  FrexpAccumulator ra;
  for (int i = 0; i < 1000; ++i) {
    a.add(big);
    ra.add(big);
    b.add(-big);
  }
  EXPECT_EQ(bits(a.value()), bits(ra.value()));
  EXPECT_TRUE(std::isinf(a.value()));
  a.add(2.5);
  a.merge(b);
  EXPECT_EQ(a.value(), 2.5);
}
