#include "film/bubble_gas.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "geometry/vec3.hpp"

namespace tfsph {

double BubbleGas::equivalent_radius() const {
  return volume > 0.0 ? std::cbrt(3.0 * volume / (4.0 * std::numbers::pi)) : 0.0;
}

namespace {

bool in_range(long b, size_t n_bubbles) { return b >= 0 && static_cast<size_t>(b) < n_bubbles; }

}  // namespace

void add_bubble_centroid_sums(size_t n_owned, const double* x, const double* bubble, size_t n_bubbles,
                              std::span<ExactAccumulator> sums) {
  // The count in integers, added once per bubble: the same exact sum as adding 1.0 per particle.
  std::vector<std::uint64_t> count(n_bubbles, 0);
  for (size_t i = 0; i < n_owned; ++i) {
    const long b = bubble_of(bubble, i);
    if (!in_range(b, n_bubbles)) continue;
    ExactAccumulator* s = &sums[kCentroidSums * static_cast<size_t>(b)];
    ++count[static_cast<size_t>(b)];
    for (int k = 0; k < 3; ++k) s[1 + k].add(x[3 * i + k]);
  }
  for (size_t b = 0; b < n_bubbles; ++b)
    if (count[b] > 0) sums[kCentroidSums * b].add(static_cast<double>(count[b]));  // exact below 2^53
}

void set_bubble_centroids(std::span<const ExactAccumulator> sums, std::span<BubbleGas> bubbles) {
  for (size_t b = 0; b < bubbles.size(); ++b) {
    const ExactAccumulator* s = &sums[kCentroidSums * b];
    bubbles[b].particles = s[0].value();
    for (int k = 0; k < 3; ++k)
      bubbles[b].centroid[k] = bubbles[b].particles > 0.0 ? s[1 + k].value() / bubbles[b].particles : 0.0;
  }
}

void add_bubble_volume_sums(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                            const double* h, const double* gamma, const double* bubble,
                            std::span<const BubbleGas> bubbles, std::span<ExactAccumulator> sums) {
  for (size_t i = 0; i < n_owned; ++i) {
    const long b = bubble_of(bubble, i);
    if (!in_range(b, bubbles.size())) continue;
    ExactAccumulator* s = &sums[kVolumeSums * static_cast<size_t>(b)];
    double d[3];
    vec3::sub(&x[3 * i], bubbles[static_cast<size_t>(b)].centroid, d);
    const double area = half_volume[i] / h[i];
    s[0].add(area * vec3::dot(&normal[3 * i], d) / 3.0);
    s[1].add(area);
    s[2].add(half_volume[i]);
    s[3].add(area * gamma[i]);
  }
}

void set_bubble_volumes(std::span<const ExactAccumulator> sums, std::span<BubbleGas> bubbles) {
  for (size_t b = 0; b < bubbles.size(); ++b) {
    const ExactAccumulator* s = &sums[kVolumeSums * b];
    BubbleGas& g = bubbles[b];
    g.volume = s[0].value();
    g.area = s[1].value();
    g.half_volume = s[2].value();
    g.mean_gamma = g.area > 0.0 ? s[3].value() / g.area : 0.0;
    g.pressure = g.volume > 0.0 ? g.gas_constant / g.volume : 0.0;
  }
}

void initialise_bubble_gas(double ambient_pressure, std::span<BubbleGas> bubbles) {
  for (size_t b = 0; b < bubbles.size(); ++b) {
    BubbleGas& g = bubbles[b];
    if (!(g.volume > 0.0))
      fail("closed bubble " + std::to_string(b) + " encloses a volume of " + std::to_string(g.volume) +
           " m³ (from " + std::to_string(static_cast<long long>(g.particles)) +
           " particles): its normals must point outward and it must be closed");
    const double jump = 4.0 * g.mean_gamma / g.equivalent_radius();
    g.ambient_pressure = ambient_pressure > 0.0 ? ambient_pressure : 10.0 * jump;
    g.pressure = g.ambient_pressure + jump;
    g.gas_constant = g.pressure * g.volume;
  }
}

void add_gas_pressure_force(size_t n_owned, const double* normal, const double* half_volume, const double* mass,
                            const double* h, const double* bubble, std::span<const BubbleGas> bubbles,
                            double* acceleration) {
  for (size_t i = 0; i < n_owned; ++i) {
    const long b = bubble_of(bubble, i);
    if (!in_range(b, bubbles.size())) continue;
    const double a = bubbles[static_cast<size_t>(b)].pressure_jump() * half_volume[i] / (2.0 * h[i]) / mass[i];
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += a * normal[3 * i + k];
  }
}

double breathing_frequency(const BubbleGas& bubble, double density) {
  const double R = bubble.equivalent_radius(), h = bubble.mean_half_thickness();
  if (!(R > 0.0 && h > 0.0 && bubble.pressure > 0.0)) return 0.0;
  return std::sqrt(3.0 * bubble.pressure / (density * 2.0 * h * R));
}

}  // namespace tfsph
