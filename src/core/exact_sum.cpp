#include "core/exact_sum.hpp"

#include <cmath>
#include <limits>

namespace tfsph {

namespace {
__extension__ typedef unsigned __int128 uint128;  // GCC/Clang extension; exact 128-bit shifts
}  // namespace

void ExactAccumulator::add_special(double x) { special_ |= std::isnan(x) ? 1 : (x > 0 ? 2 : 4); }

void ExactAccumulator::normalise() {
  // Canonical form: limbs 0..n-2 in [0, 2^32), the top limb carries the sign.
  for (int k = 0; k < kLimbs - 1; ++k) {
    std::int64_t carry = limb_[k] >> 32;  // arithmetic shift: floor division
    limb_[k] -= carry * (1ll << 32);
    limb_[k + 1] += carry;
  }
  adds_since_normalise_ = 0;
}

void ExactAccumulator::merge(const ExactAccumulator& other) {
  ExactAccumulator o = other;
  o.normalise();
  normalise();
  for (int k = 0; k < kLimbs; ++k) limb_[k] += o.limb_[k];
  special_ |= o.special_;
  normalise();
}

double ExactAccumulator::value() const {
  if (special_ & 1 || (special_ & 6) == 6) return std::numeric_limits<double>::quiet_NaN();
  if (special_ & 2) return std::numeric_limits<double>::infinity();
  if (special_ & 4) return -std::numeric_limits<double>::infinity();
  ExactAccumulator a = *this;
  a.normalise();
  bool negative = a.limb_[kLimbs - 1] < 0;
  if (negative) {  // negate the whole number so the digits are a plain magnitude
    for (auto& l : a.limb_) l = -l;
    a.normalise();
  }
  int top = kLimbs - 1;
  while (top >= 0 && a.limb_[top] == 0) --top;
  if (top < 0) return 0.0;
  // Take the top 3 digits (>= 65 significant bits) exactly, fold the rest into a sticky bit,
  // then round once: gives the correctly rounded sum for normal results.
  uint128 head = 0;
  int lowest = top - 2;
  for (int k = top; k >= lowest; --k) head = (head << 32) | (k >= 0 ? static_cast<std::uint64_t>(a.limb_[k]) : 0u);
  bool sticky = false;
  for (int k = lowest - 1; k >= 0; --k) sticky |= a.limb_[k] != 0;
  // head has up to 96 bits; keep 64 and fold the rest (and the sticky bit) into the lowest bit.
  int bits = 0;
  for (uint128 t = head; t; t >>= 1) ++bits;
  int drop = bits > 64 ? bits - 64 : 0;
  uint128 dropped = drop ? head & ((static_cast<uint128>(1) << drop) - 1) : 0;
  auto kept = static_cast<std::uint64_t>(head >> drop);
  if (dropped != 0 || sticky) kept |= 1u;  // round-to-odd: exact for the final rounding to 53 bits
  long double scaled = static_cast<long double>(kept);
  double result = static_cast<double>(std::ldexp(scaled, drop + 32 * lowest + kLowBit));
  return negative ? -result : result;
}

void allreduce_accumulators(MPI_Comm comm, std::span<ExactAccumulator> accumulators) {
  const int n = static_cast<int>(accumulators.size());
  std::vector<std::int64_t> buffer(static_cast<size_t>(n) * ExactAccumulator::kLimbs);
  std::vector<std::int32_t> special(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    accumulators[i].normalise();
    for (int k = 0; k < ExactAccumulator::kLimbs; ++k)
      buffer[static_cast<size_t>(i) * ExactAccumulator::kLimbs + k] = accumulators[i].limb_[k];
    special[i] = accumulators[i].special_;
  }
  // Integer sums are exact and associative; normalised limbs are < 2^32, so no overflow.
  MPI_Allreduce(MPI_IN_PLACE, buffer.data(), static_cast<int>(buffer.size()), MPI_INT64_T, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, special.data(), n, MPI_INT32_T, MPI_BOR, comm);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < ExactAccumulator::kLimbs; ++k)
      accumulators[i].limb_[k] = buffer[static_cast<size_t>(i) * ExactAccumulator::kLimbs + k];
    accumulators[i].special_ = special[i];
    accumulators[i].normalise();
  }
}

void ExactAccumulator::allreduce(MPI_Comm comm) { allreduce_accumulators(comm, std::span<ExactAccumulator>(this, 1)); }

double exact_global_sum(MPI_Comm comm, std::span<const double> local_values) {
  ExactAccumulator a;
  for (double x : local_values) a.add(x);
  a.allreduce(comm);
  return a.value();
}

}  // namespace tfsph
