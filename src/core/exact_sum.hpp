#pragma once
// Exact summation of doubles: every double is added into a long fixed-point integer that
// covers the whole double range, so the sum is exact and independent of order. A global
// sum is then bitwise the same for any rank count and any partition of the data.
#include <mpi.h>

#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

namespace tfsph {

class ExactAccumulator {
 public:
  // Inline and branch-light (it runs several times per particle and step): the IEEE-754 fields
  // give the integer mantissa and the position of its lowest bit directly.
  void add(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const auto biased = static_cast<unsigned>(bits >> 52) & 0x7ffu;
    std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
    if (biased == 0x7ffu) return add_special(x);
    if (biased == 0) {
      if (mantissa == 0) return;  // ±0
    } else {
      mantissa |= std::uint64_t{1} << 52;  // normal: the implicit bit
    }
    // |x| = mantissa · 2^(position + kLowBit): normals have their lowest bit at 2^(biased − 1075),
    // subnormals at 2^−1074.
    const unsigned position = biased == 0 ? 0u : biased - 1u;
    const unsigned k = position >> 5, shift = position & 31u;
    const std::uint64_t low = mantissa << shift;                                   // bits 0..63 of the shifted value
    const std::uint64_t high = shift == 0 ? 0 : mantissa >> (64u - shift);         // bits 64..83
    const auto negate = -static_cast<std::int64_t>(bits >> 63);                      // 0 or −1
    // Limbs take 32-bit digits; (d ^ negate) − negate is d or −d.
    limb_[k] += (static_cast<std::int64_t>(low & 0xffffffffu) ^ negate) - negate;
    limb_[k + 1] += (static_cast<std::int64_t>(low >> 32) ^ negate) - negate;
    limb_[k + 2] += (static_cast<std::int64_t>(high) ^ negate) - negate;
    // Each limb grows by less than 2^32 per add; normalise long before int64 could overflow.
    if (++adds_since_normalise_ >= (std::int64_t{1} << 30)) normalise();
  }
  // The exact sum, rounded once to the nearest double (ties to even).
  double value() const;
  // Add another accumulator's exact value into this one.
  void merge(const ExactAccumulator& other);
  // Replace this accumulator by the sum over all ranks of `comm` (collective).
  void allreduce(MPI_Comm comm);

 private:
  static constexpr int kLimbs = 68;     // 32-bit digits: 2^-1074 .. 2^1101
  static constexpr int kLowBit = -1074;
  void normalise();
  void add_special(double x);  // NaN or ±inf
  std::array<std::int64_t, kLimbs> limb_{};
  std::int64_t adds_since_normalise_ = 0;
  std::int32_t special_ = 0;  // bit 0: NaN seen, bit 1: +inf, bit 2: -inf
  friend void allreduce_accumulators(MPI_Comm, std::span<ExactAccumulator>);
};

// One collective for several accumulators.
void allreduce_accumulators(MPI_Comm comm, std::span<ExactAccumulator> accumulators);

// Exact global sum of local values (collective).
double exact_global_sum(MPI_Comm comm, std::span<const double> local_values);

}  // namespace tfsph
