// Numerical half-height, eq. (11).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "film_test_support.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "kernels/kernels2d.hpp"

namespace {

using namespace tfsph;
using namespace tfsph::testing_support;

// Largest |h/h0 − 1| over the lattice particles at least H from the patch's edge.
double flat_lattice_error(double kernel_radius, bool hexagonal, const double normal[3]) {
  const double dx = 0.01, h0 = 4e-7;
  const double origin[3] = {0.2, -0.7, 1.3};
  const int m = static_cast<int>(std::ceil(2 * kernel_radius)) + 2;
  const std::vector<double> x = plane_lattice(m, dx, hexagonal, origin, normal);
  const size_t n = x.size() / 3;
  const double H = kernel_radius * dx;
  const double cell_area = hexagonal ? std::sqrt(3.0) / 2 * dx * dx : dx * dx;
  const std::vector<double> V(n, h0 * cell_area);
  std::vector<double> normals;
  for (size_t i = 0; i < n; ++i) normals.insert(normals.end(), normal, normal + 3);
  const NeighborList list = all_owned_list(x, H);
  std::vector<double> h(n);
  compute_numerical_height(n, x.data(), normals.data(), V.data(), list, FilmNeighborRule{H, 0.2}, h.data());
  double worst = 0;
  const double reach = (m - 0.5) * dx * (hexagonal ? std::sqrt(3.0) / 2 : 1.0) - H;
  for (size_t i = 0; i < n; ++i)
    if (in_plane_distance_from_origin(&x[3 * i], origin) <= reach) worst = std::max(worst, std::fabs(h[i] / h0 - 1));
  return worst;
}

TEST(FilmHeight, FlatLatticeGivesRestHeight) {
  // On a lattice, h/h0 = cell_area · Σ_lattice W(|r|): by Poisson summation its error is the sum of
  // the kernel's Fourier transform over the non-zero reciprocal lattice vectors, which is not
  // monotone in H. Measured (the same at every interior particle, for any orientation):
  //   kernel radius    3        4        6      (units of dx)
  //   square         6.3e-5   5.6e-6   7.7e-7
  //   hexagonal      1.3e-4   2.3e-4   3.0e-6   (nearest-neighbour distance dx)
  // Bounds: 1.5× these.
  double tilted[3] = {0.2, 0.3, -0.93};
  vec3::normalize(tilted);
  const double up[3] = {0, 0, 1};
  const struct {
    double k, square, hexagonal;
  } cases[] = {{3, 6.3e-5, 1.3e-4}, {4, 5.6e-6, 2.3e-4}, {6, 7.7e-7, 3.0e-6}};
  for (const auto& c : cases)
    for (const double* n : {up, static_cast<const double*>(tilted)}) {

      EXPECT_LT(flat_lattice_error(c.k, false, n), 1.5 * c.square) << "square, k=" << c.k;
      EXPECT_LT(flat_lattice_error(c.k, true, n), 1.5 * c.hexagonal) << "hexagonal, k=" << c.k;
    }
}

TEST(FilmHeight, RandomPointsAreBiasedByTheSelfTerm) {
  // For independent uniform points at mean density 1/dx², E[h_i]/h0 = 1 + dx² W(0): the neighbours
  // alone average h0 and the self term adds V_i W(0). At k = 4 that is 1 + 63·66/(478π·16) = 1.173.
  // This is why eq. (21) as written is biased on random particles (docs/validation/curvature.md).
  const size_t n = 8000;
  const CounterRandom rng(21);
  std::vector<double> x(3 * n), normals(3 * n);
  for (size_t i = 0; i < n; ++i) {
    x[3 * i] = rng.uniform(i, 0, RandomStream::kTest, 0);
    x[3 * i + 1] = rng.uniform(i, 0, RandomStream::kTest, 1);
    x[3 * i + 2] = 0;
    normals[3 * i + 2] = 1;
  }
  const double dx = std::sqrt(1.0 / n), H = 4 * dx, h0 = 1e-6;
  const std::vector<double> V(n, h0 * dx * dx);
  const NeighborList list = all_owned_list(x, H);
  std::vector<double> h(n);
  compute_numerical_height(n, x.data(), normals.data(), V.data(), list, FilmNeighborRule{H, 0.2}, h.data());
  double sum = 0, sum2 = 0;
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (std::min({x[3 * i], 1 - x[3 * i], x[3 * i + 1], 1 - x[3 * i + 1]}) < H) continue;
    sum += h[i] / h0;
    sum2 += std::pow(h[i] / h0, 2);
    ++count;
  }
  const double mean = sum / count, sd = std::sqrt(sum2 / count - mean * mean);
  EXPECT_NEAR(mean, 1 + dx * dx * kernels::quintic2d(0, H), 5 * sd / std::sqrt(count / 50.0))
      << "5σ, counting ~50 neighbours per independent sample";
}

TEST(FilmHeight, EvenSphereGivesRestHeight) {
  // Fibonacci sphere, V = h0·4πR²/n, n = 4000, k = 4 (H/R = 0.22). Measured |h/h0 − 1|: RMS 2.8e-3,
  // the same away from the poles: the projection onto the tangent plane shortens r~ and raises h by
  // O((H/R)²/16) ≈ 0.3%; max 1.6e-2 at the poles, where the spiral is least even. Bounds: 1.5×.
  const double centre[3] = {0, 0, 0};
  const SurfacePoints s = sample_sphere_even(4000, 1.0, centre);
  const double H = 4 * s.mean_spacing(), h0 = 5e-7;
  const std::vector<double> V(s.size(), h0 * s.area / s.size());
  const NeighborList list = all_owned_list(s.position, H);
  std::vector<double> h(s.size());
  compute_numerical_height(s.size(), s.position.data(), s.normal.data(), V.data(), list, FilmNeighborRule{H, 0.2},
                           h.data());
  double worst = 0, rms = 0;
  for (double value : h) {
    worst = std::max(worst, std::fabs(value / h0 - 1));
    rms += std::pow(value / h0 - 1, 2) / static_cast<double>(h.size());
  }
  EXPECT_LT(std::sqrt(rms), 1.5 * 2.8e-3);
  EXPECT_LT(worst, 1.5 * 1.6e-2);
}

TEST(FilmHeight, OppositeSheetIsNotCounted) {
  // Two parallel sheets 0.3 dx apart with opposite normals (the two sides of a thin neck): the
  // normal rule keeps each sheet's height equal to a lone sheet's; without it, h doubles.
  const double dx = 0.01, H = 4 * dx, h0 = 1e-6;
  const double lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0.3 * dx}, up[3] = {0, 0, 1};
  std::vector<double> x = plane_lattice(10, dx, false, lower, up);
  const size_t half = x.size() / 3;
  const std::vector<double> top = plane_lattice(10, dx, false, upper, up);
  x.insert(x.end(), top.begin(), top.end());
  const size_t n = x.size() / 3;
  std::vector<double> normals;
  for (size_t i = 0; i < n; ++i) normals.insert(normals.end(), {0.0, 0.0, i < half ? -1.0 : 1.0});
  const std::vector<double> V(n, h0 * dx * dx);
  const NeighborList list = all_owned_list(x, H);
  std::vector<double> with_rule(n), without_rule(n);
  compute_numerical_height(n, x.data(), normals.data(), V.data(), list, FilmNeighborRule{H, 0.2}, with_rule.data());
  compute_numerical_height(n, x.data(), normals.data(), V.data(), list, FilmNeighborRule{H, -1.0},
                           without_rule.data());
  // Particle 0 and particle `half` sit at the centres of the two sheets.
  for (size_t i : {size_t{0}, half}) {
    EXPECT_NEAR(with_rule[i] / h0, 1.0, 1e-4);  // the square-lattice error at k = 4 (test above)
    EXPECT_GT(without_rule[i] / h0, 1.9);
  }
}

}  // namespace
