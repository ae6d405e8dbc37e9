#include "geometry/perlin_noise.hpp"

#include <cmath>

#include "core/random.hpp"

namespace tfsph {

PerlinNoise::PerlinNoise(std::uint64_t seed, std::uint64_t channel) {
  std::array<std::uint8_t, 256> p{};
  for (int i = 0; i < 256; ++i) p[static_cast<size_t>(i)] = static_cast<std::uint8_t>(i);
  // Fisher–Yates: swap element i with a uniform j in [0, i]; draw (id i, step channel).
  const CounterRandom random(seed);
  for (int i = 255; i > 0; --i) {
    const double u = random.uniform(static_cast<std::uint64_t>(i), channel, RandomStream::kPerlin, 0);
    const int j = static_cast<int>(std::floor(u * static_cast<double>(i + 1)));
    std::swap(p[static_cast<size_t>(i)], p[static_cast<size_t>(j < i ? j : i)]);
  }
  for (size_t i = 0; i < 512; ++i) perm_[i] = p[i & 255u];
}

namespace {

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double lerp(double t, double a, double b) { return a + t * (b - a); }

// Dot product of (x, y, z) with one of the twelve cube-edge gradients (±1, ±1, 0) etc., chosen
// by the low four bits of the hash (16 cases, four repeated, as in Perlin's construction).
double grad(unsigned hash, double x, double y, double z) {
  const unsigned h = hash & 15u;
  const double u = h < 8u ? x : y;
  const double v = h < 4u ? y : (h == 12u || h == 14u ? x : z);
  return ((h & 1u) ? -u : u) + ((h & 2u) ? -v : v);
}

}  // namespace

double PerlinNoise::operator()(double x, double y, double z) const {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const unsigned X = static_cast<unsigned>(static_cast<long long>(fx) & 255);
  const unsigned Y = static_cast<unsigned>(static_cast<long long>(fy) & 255);
  const unsigned Z = static_cast<unsigned>(static_cast<long long>(fz) & 255);
  x -= fx;
  y -= fy;
  z -= fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const auto& P = perm_;
  const unsigned A = P[X] + Y, AA = P[A] + Z, AB = P[A + 1] + Z;
  const unsigned B = P[X + 1] + Y, BA = P[B] + Z, BB = P[B + 1] + Z;
  return lerp(w,
              lerp(v, lerp(u, grad(P[AA], x, y, z), grad(P[BA], x - 1, y, z)),
                   lerp(u, grad(P[AB], x, y - 1, z), grad(P[BB], x - 1, y - 1, z))),
              lerp(v, lerp(u, grad(P[AA + 1], x, y, z - 1), grad(P[BA + 1], x - 1, y, z - 1)),
                   lerp(u, grad(P[AB + 1], x, y - 1, z - 1), grad(P[BB + 1], x - 1, y - 1, z - 1))));
}

}  // namespace tfsph
