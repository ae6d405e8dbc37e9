// The AVX2 neighbour loops (film_simd.hpp) against the scalar loops: every film pass that has
// them must give the same bits, on a film that exercises the rule's rejections (tilted normals,
// candidates beyond H), near-zero r~ (a particle stacked over another) and list tails that are not
// a multiple of four.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "core/random.hpp"
#include "film/curvature.hpp"
#include "film/film_forces.hpp"
#include "film/film_operators.hpp"
#include "film/film_simd.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "film/transport.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

struct Film {
  size_t n = 0;
  std::vector<double> x, normal, velocity, V, h, mass, pressure, gamma, vorticity, surfactant;
  NeighborList list;
  FilmNeighborRule rule{0.0, 0.2};
};

Film make_film() {
  Film f;
  const double centre[3] = {0.0, 0.0, 0.0};
  SurfacePoints s = sample_sphere_even(2000, 0.5, centre);
  const double dx = s.mean_spacing();
  f.x = s.position;
  f.normal = s.normal;
  // A particle stacked 1e-4 dx over particle 7 along its normal: r~ ≈ 0 for that pair.
  for (int k = 0; k < 3; ++k) f.x.push_back(f.x[21 + k] + 1e-4 * dx * f.normal[21 + k]);
  for (int k = 0; k < 3; ++k) f.normal.push_back(f.normal[21 + k]);
  f.n = f.x.size() / 3;
  const CounterRandom random(11);
  for (size_t i = 0; i < 3 * f.n; ++i) {
    f.x[i] += 0.05 * dx * (random.uniform(i, 0, RandomStream::kTest, 0) - 0.5);
    f.normal[i] += 0.3 * (random.uniform(i, 0, RandomStream::kTest, 1) - 0.5);
  }
  for (size_t i = 0; i < f.n; ++i) {
    double* ni = &f.normal[3 * i];
    if (i % 37 == 0)  // some normals flipped: rejected by min_normal_dot
      for (int k = 0; k < 3; ++k) ni[k] = -ni[k];
    const double len = std::sqrt(ni[0] * ni[0] + ni[1] * ni[1] + ni[2] * ni[2]);
    for (int k = 0; k < 3; ++k) ni[k] /= len;
  }
  f.rule.support = 5.0 * dx;
  f.velocity.resize(3 * f.n);
  for (size_t i = 0; i < 3 * f.n; ++i) f.velocity[i] = random.uniform(i, 0, RandomStream::kTest, 2) - 0.5;
  f.V.resize(f.n);
  f.mass.resize(f.n);
  f.pressure.resize(f.n);
  f.gamma.resize(f.n);
  f.vorticity.resize(f.n);
  f.surfactant.resize(f.n);
  for (size_t i = 0; i < f.n; ++i) {
    f.V[i] = 250e-9 * dx * dx * (1.0 + 0.2 * random.uniform(i, 0, RandomStream::kTest, 3));
    f.mass[i] = 1000.0 * f.V[i];
    f.pressure[i] = random.uniform(i, 0, RandomStream::kTest, 4) - 0.3;
    f.gamma[i] = 1e-5 * (1.0 + random.uniform(i, 0, RandomStream::kTest, 5));
    f.vorticity[i] = random.uniform(i, 0, RandomStream::kTest, 6) - 0.5;
    f.surfactant[i] = random.uniform(i, 0, RandomStream::kTest, 7);
  }
  std::vector<std::uint64_t> ids(f.n);
  for (size_t i = 0; i < f.n; ++i) ids[i] = (i * 7919) % f.n;  // list order differs from memory order
  f.list = build_neighbor_list(f.x, f.n, ids, 1.25 * f.rule.support);
  f.h.resize(f.n);
  compute_numerical_height(f.n, f.x.data(), f.normal.data(), f.V.data(), f.list, f.rule, f.h.data());
  return f;
}

// Runs `pass` with the AVX2 loops on and off; the outputs must be equal bit for bit.
void expect_same_bits(const char* name, size_t size, const std::function<void(double*)>& pass) {
  std::vector<double> vector_out(size, 0.0), scalar_out(size, 0.0);
  simd::avx2_enabled() = true;
  pass(vector_out.data());
  simd::avx2_enabled() = false;
  pass(scalar_out.data());
  simd::avx2_enabled() = true;
  size_t differ = 0;
  for (size_t k = 0; k < size; ++k) differ += std::memcmp(&vector_out[k], &scalar_out[k], sizeof(double)) != 0;
  EXPECT_EQ(differ, 0u) << name << ": " << differ << " of " << size << " values differ";
  // Not all zero, so the comparison means something.
  size_t nonzero = 0;
  for (double v : scalar_out) nonzero += v != 0.0;
  EXPECT_GT(nonzero, size / 2) << name;
}

TEST(FilmSimd, EveryPassGivesTheScalarBits) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU: only the scalar loops run";
  const Film f = make_film();
  const size_t n = f.n;
  expect_same_bits("height", n, [&](double* out) {
    compute_numerical_height(n, f.x.data(), f.normal.data(), f.V.data(), f.list, f.rule, out);
  });
  expect_same_bits("normals", 3 * n, [&](double* out) {
    std::copy(f.normal.begin(), f.normal.end(), out);
    compute_normals(n, f.x.data(), f.list, f.rule, out);
  });
  expect_same_bits("divergence", n, [&](double* out) {
    surface_divergence(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(), f.list, f.rule, out);
  });
  expect_same_bits("laplacian", n, [&](double* out) {
    surface_laplacian(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.surfactant.data(), f.list, f.rule, out);
  });
  expect_same_bits("stiffness", 1, [&](double* out) {
    out[0] = laplacian_stiffness(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule);
  });
  expect_same_bits("curvature", n, [&](double* out) {
    compute_mean_curvature(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, out);
  });
  expect_same_bits("diffusion", 2 * n, [&](double* out) {
    // D dt large enough (updates of order the values) that a last-bit change in a flux shows.
    const DiffusedField fields[2] = {{f.surfactant.data(), 1.0, out}, {f.vorticity.data(), 2.0, out + n}};
    diffuse_fields(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, 1e-3, fields);
  });
  for (unsigned terms : {unsigned{kAllTangentialForces}, unsigned{kPressureForce}, unsigned{kMarangoniForce},
                         unsigned{kViscousForce}, unsigned{kVorticityForce}}) {
    expect_same_bits("forces", 3 * n, [&](double* out) {
      FilmForceInput in;
      in.n_owned = n;
      in.x = f.x.data();
      in.normal = f.normal.data();
      in.velocity = f.velocity.data();
      in.half_volume = f.V.data();
      in.mass = f.mass.data();
      in.h = f.h.data();
      in.pressure = f.pressure.data();
      in.gamma = f.gamma.data();
      in.vorticity = f.vorticity.data();
      in.neighbors = &f.list;
      in.rule = f.rule;
      in.viscosity = 1e-3;
      in.vorticity_confinement = 1.0;
      add_tangential_forces(in, terms, out);
    });
  }
}

}  // namespace
}  // namespace tfsph
