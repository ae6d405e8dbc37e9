#include "bulk/bulk_block.hpp"

#include "core/random.hpp"

namespace tfsph {

std::array<double, 3> BulkBlock::position(std::uint64_t k) const {
  const auto n = static_cast<std::uint64_t>(per_edge);
  const std::uint64_t index[3] = {k % n, (k / n) % n, k / (n * n)};
  std::array<double, 3> x{};
  const CounterRandom random(seed);
  for (int c = 0; c < 3; ++c) {
    x[c] = centre[c] + (static_cast<double>(index[c]) - 0.5 * static_cast<double>(per_edge - 1)) * spacing;
    if (jitter > 0.0)
      x[c] += jitter * spacing * (2.0 * random.uniform(k, 0, RandomStream::kInitialJitter, static_cast<std::uint32_t>(c)) - 1.0);
  }
  return x;
}

}  // namespace tfsph
