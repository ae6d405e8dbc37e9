#pragma once
// Classic 3D gradient noise (Perlin's "improved noise" construction: a permutation table, twelve
// cube-edge gradients, the quintic fade 6t⁵ − 15t⁴ + 10t³). Used to perturb the volume and
// density of the square-frame film (paper §9, Fig. 8). The permutation table is a Fisher–Yates
// shuffle driven by CounterRandom(seed) with RandomStream::kPerlin, so the noise is a pure
// function of (seed, channel, x): the same on every rank and in every run.
//
// Properties (tests/geometry/test_perlin_noise.cpp): zero at every integer lattice point; C²
// (the fade has zero first and second derivatives at 0 and 1); bounded by |n| <= √6 (each
// corner term |g·d| <= |g||d| <= √2·√3 and the trilinear weights sum to 1); in practice
// |n| < 1.1; period 256 along each axis.
#include <array>
#include <cstdint>

namespace tfsph {

class PerlinNoise {
 public:
  // `channel` selects an independent table for the same seed (e.g. 0 volume, 1 density).
  explicit PerlinNoise(std::uint64_t seed, std::uint64_t channel = 0);

  // Noise at (x, y, z), in lattice units (multiply world coordinates by a frequency first).
  double operator()(double x, double y, double z) const;

 private:
  std::array<std::uint8_t, 512> perm_{};  // the shuffled 0..255, repeated once
};

}  // namespace tfsph
