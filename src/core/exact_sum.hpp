#pragma once
// Exact summation of doubles: every double is added into a long fixed-point integer that
// covers the whole double range, so the sum is exact and independent of order. A global
// sum is then bitwise the same for any rank count and any partition of the data.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace tfsph {

class ExactAccumulator {
 public:
  void add(double x);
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
