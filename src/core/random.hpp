#pragma once
// Counter-based random numbers: a value is a pure function of (seed, particle id, step, stream),
// so results do not depend on which rank draws them, in what order, or after a restart.
// The generator is Philox-4x32-10 (Salmon et al., SC'11, "Parallel random numbers: as easy as
// 1, 2, 3"), with the key taken from the seed and the counter from (id, step, stream, draw).
#include <array>
#include <cstdint>

namespace tfsph {

// Purposes of random draws; each has its own stream so adding one never shifts another.
enum class RandomStream : std::uint32_t {
  kTest = 0,
  kInitialJitter = 1,
  kVortexSeeding = 2,
  kReseeding = 3,
  kPerlin = 4,
  kTransition = 5,
};

class CounterRandom {
 public:
  explicit CounterRandom(std::uint64_t seed) : seed_(seed) {}

  // Four independent 32-bit words for (id, step, stream, draw).
  std::array<std::uint32_t, 4> bits(std::uint64_t id, std::uint64_t step, RandomStream stream,
                                    std::uint32_t draw = 0) const;

  // Uniform double in [0, 1) with 53 random bits; `draw` selects the pair of words used.
  double uniform(std::uint64_t id, std::uint64_t step, RandomStream stream, std::uint32_t draw = 0) const;

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
};

// The raw Philox-4x32-10 bijection, exposed for the known-answer test.
std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter, std::array<std::uint32_t, 2> key);

}  // namespace tfsph
