// The AVX2 neighbour loops (film_simd.hpp) against the scalar loops: every film pass that has
// them must give the same bits, on a film that exercises the rule's rejections (tilted normals,
// candidates beyond H), near-zero r~ (a particle stacked over another) and list tails that are not
// a multiple of four.
#include <gtest/gtest.h>

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "core/random.hpp"
#include "film_pass_arrays.hpp"
#include "film/curvature.hpp"
#include "film/film_forces.hpp"
#include "film/film_operators.hpp"
#include "film/film_simd.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "film/pressure.hpp"
#include "film/transport.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "neighbors/active_prefix.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

using Film = FilmPassArrays;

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
  f.ids.resize(f.n);
  for (size_t i = 0; i < f.n; ++i) f.ids[i] = (i * 7919) % f.n;  // list order differs from memory order
  f.list = build_neighbor_list(f.x, f.n, f.ids, 1.25 * f.rule.support);
  f.h.resize(f.n);
  compute_numerical_height(f.n, f.x.data(), f.normal.data(), f.V.data(), f.list, f.rule, f.h.data());
  return f;
}

// Runs `pass` with the vector loops in their AVX-512VL build (where the CPU has it), in their
// AVX2 build and off; the outputs must be equal bit for bit.
void expect_same_bits(const char* name, size_t size, const std::function<void(double*)>& pass) {
  std::vector<double> wide_out(size, 0.0), vector_out(size, 0.0), scalar_out(size, 0.0);
  const bool avx512 = avx512_loops_allowed();
  static const bool told = [&] {  // once per binary: say when the wide leg compares AVX2 with itself
    if (!avx512) std::printf("note: no AVX-512F/VL here (or TFSPH_FILM_SIMD=2): the AVX-512VL build is not exercised\n");
    return true;
  }();
  (void)told;
  simd::avx2_enabled() = true;
  simd::avx512_enabled() = avx512;
  pass(wide_out.data());
  simd::avx512_enabled() = false;
  pass(vector_out.data());
  simd::avx2_enabled() = false;
  pass(scalar_out.data());
  simd::avx2_enabled() = true;
  simd::avx512_enabled() = avx512;
  size_t differ = 0, differ_wide = 0;
  for (size_t k = 0; k < size; ++k) {
    differ += std::memcmp(&vector_out[k], &scalar_out[k], sizeof(double)) != 0;
    differ_wide += std::memcmp(&wide_out[k], &scalar_out[k], sizeof(double)) != 0;
  }
  EXPECT_EQ(differ, 0u) << name << " (AVX2): " << differ << " of " << size << " values differ";
  EXPECT_EQ(differ_wide, 0u) << name << " (AVX-512VL): " << differ_wide << " of " << size << " values differ";
  // Not all zero, so the comparison means something.
  size_t nonzero = 0;
  for (double v : scalar_out) nonzero += v != 0.0;
  EXPECT_GT(nonzero, size / 2) << name;
}

size_t differing(const std::vector<double>& a, const std::vector<double>& b) {
  size_t differ = 0;
  for (size_t k = 0; k < a.size(); ++k) differ += std::memcmp(&a[k], &b[k], sizeof(double)) != 0;
  return differ;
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
  expect_same_bits("divergence and laplacian in one loop", 2 * n, [&](double* out) {
    // Against the two operators called one by one (with whichever loops are on).
    std::vector<double> both(2 * n);
    surface_divergence_and_laplacian(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(),
                                     f.surfactant.data(), f.list, f.rule, both.data(), both.data() + n);
    surface_divergence(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(), f.list, f.rule, out);
    surface_laplacian(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.surfactant.data(), f.list, f.rule, out + n);
    size_t differ = 0;
    for (size_t k = 0; k < 2 * n; ++k) differ += std::memcmp(&both[k], &out[k], sizeof(double)) != 0;
    EXPECT_EQ(differ, 0u) << "fused divergence and laplacian";
  });
  expect_same_bits("divergence, laplacian and stiffness in one loop", 2 * n + 1, [&](double* out) {
    // Against the three functions called one by one (with whichever loops are on).
    std::vector<double> all(2 * n + 1);
    all[2 * n] = surface_divergence_laplacian_and_stiffness(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(),
                                                            f.velocity.data(), f.surfactant.data(), f.list, f.rule,
                                                            all.data(), all.data() + n);
    surface_divergence(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(), f.list, f.rule, out);
    surface_laplacian(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.surfactant.data(), f.list, f.rule, out + n);
    out[2 * n] = laplacian_stiffness(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule);
    size_t differ = 0;
    for (size_t k = 0; k < 2 * n + 1; ++k) differ += std::memcmp(&all[k], &out[k], sizeof(double)) != 0;
    EXPECT_EQ(differ, 0u) << "fused divergence, laplacian and stiffness";
  });
  // FilmPreliminaries' loop without solids: against compute_divergence_and_kappa_h and the
  // default curvature called one by one (with whichever loops are on), with and without stiffness.
  for (const bool with_stiffness : {true, false}) {
    expect_same_bits("divergence, kappa_h, stiffness and curvature in one loop", 3 * n + 1, [&](double* out) {
      std::vector<double> all(3 * n + 1, 0.0);
      compute_divergence_kappa_h_and_curvature(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(),
                                               f.velocity.data(), f.list, f.rule, all.data(), all.data() + n,
                                               all.data() + 2 * n, with_stiffness ? &all[3 * n] : nullptr);
      compute_divergence_and_kappa_h(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(),
                                     f.list, f.rule, out, out + n, with_stiffness ? &out[3 * n] : nullptr);
      compute_mean_curvature(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, out + 2 * n);
      if (!with_stiffness) out[3 * n] = 0.0;
      EXPECT_EQ(differing(std::vector<double>(out, out + 3 * n + 1), all), 0u)
          << "fused Preliminaries loop" << (with_stiffness ? " with stiffness" : "");
      EXPECT_EQ(all[3 * n], with_stiffness ? laplacian_stiffness(n, f.x.data(), f.normal.data(), f.V.data(),
                                                                 f.h.data(), f.list, f.rule)
                                           : 0.0);
    });
  }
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
  // One field and three fields take other block loops (the sums held in registers for one or two).
  expect_same_bits("diffusion, one field", n, [&](double* out) {
    const DiffusedField fields[1] = {{f.surfactant.data(), 1.0, out}};
    diffuse_fields(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, 1e-3, fields);
  });
  expect_same_bits("diffusion, three fields", 3 * n, [&](double* out) {
    const DiffusedField fields[3] = {
        {f.surfactant.data(), 1.0, out}, {f.vorticity.data(), 2.0, out + n}, {f.pressure.data(), 0.5, out + 2 * n}};
    diffuse_fields(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, 1e-3, fields);
  });
  for (unsigned terms : {unsigned{kAllTangentialForces}, unsigned{kPressureForce}, unsigned{kMarangoniForce},
                         unsigned{kViscousForce}, unsigned{kVorticityForce}}) {
    expect_same_bits("forces", 3 * n, [&](double* out) {
      add_tangential_forces(film_force_input(f, f.list), terms, out);
    });
  }
}


// Every pass's outputs, one after the other, with the given lists.
std::vector<double> all_passes(const Film& f, const NeighborList& list) {
  const size_t n = f.n;
  std::vector<double> out;
  auto take = [&](size_t size, const std::function<void(double*)>& pass) {
    std::vector<double> v(size, 0.0);
    pass(v.data());
    out.insert(out.end(), v.begin(), v.end());
  };
  take(n, [&](double* o) { compute_numerical_height(n, f.x.data(), f.normal.data(), f.V.data(), list, f.rule, o); });
  take(3 * n, [&](double* o) {
    std::copy(f.normal.begin(), f.normal.end(), o);
    compute_normals(n, f.x.data(), list, f.rule, o);
  });
  take(n, [&](double* o) {
    surface_divergence(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(), list, f.rule, o);
  });
  take(n, [&](double* o) {
    surface_laplacian(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.surfactant.data(), list, f.rule, o);
  });
  take(1, [&](double* o) { o[0] = laplacian_stiffness(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), list, f.rule); });
  take(2 * n + 1, [&](double* o) {
    o[2 * n] = surface_divergence_laplacian_and_stiffness(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(),
                                                          f.velocity.data(), f.surfactant.data(), list, f.rule, o, o + n);
  });
  take(n, [&](double* o) { compute_mean_curvature(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), list, f.rule, o); });
  take(3 * n + 1, [&](double* o) {
    compute_divergence_kappa_h_and_curvature(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(),
                                             list, f.rule, o, o + n, o + 2 * n, &o[3 * n]);
  });
  take(2 * n, [&](double* o) {
    const DiffusedField fields[2] = {{f.surfactant.data(), 1.0, o}, {f.vorticity.data(), 2.0, o + n}};
    diffuse_fields(n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), list, f.rule, 1e-3, fields);
  });
  take(3 * n, [&](double* o) {
    add_tangential_forces(film_force_input(f, list), kAllTangentialForces, o);
  });
  return out;
}

// The partitioned list: same candidates; the prefix is exactly those closer than H, each run in
// ascending id.
void expect_partitioned(const Film& f, const NeighborList& full, const NeighborList& part) {
  ASSERT_EQ(part.active.size(), f.n);
  size_t bad = 0, outside = 0;
  for (size_t i = 0; i < f.n; ++i) {
    auto all = full.of(i), both = part.of(i);
    const size_t p = part.active[i];
    std::vector<std::uint32_t> a(all.begin(), all.end()), b(both.begin(), both.end());
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    bad += a != b;
    for (size_t k = 0; k < both.size(); ++k) {
      const double* xi = &f.x[3 * i];
      const double* xj = &f.x[3 * both[k]];
      const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
      bad += (dx * dx + dy * dy + dz * dz < f.rule.support * f.rule.support) != (k < p);
      if (k + 1 < both.size() && k + 1 != p) bad += !(f.ids[both[k]] < f.ids[both[k + 1]]);
    }
    outside += both.size() - p;
    EXPECT_EQ(part.within(i, f.rule.support).size(), p);
    EXPECT_THROW(part.within(i, 1.01 * f.rule.support), std::logic_error);  // not covered: out of id order
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(outside, f.n);  // the skin holds candidates outside H, so the prefix is shorter
}

// Active prefixes (neighbors/active_prefix.hpp) leave every pass's bits unchanged, after the
// first partition of a fresh list and after the particles moved and the list was partitioned
// again (the merge of the previous prefix and suffix), with the vector and the scalar loops.
TEST(FilmSimd, ActivePrefixGivesTheSameBits) {
  Film f = make_film();
  for (int step = 0; step < 2; ++step) {
    if (step == 1) {
      // Move every particle by up to 0.1 H, so candidates cross H both ways.
      const CounterRandom random(12);
      for (size_t i = 0; i < 3 * f.n; ++i) f.x[i] += 0.2 * f.rule.support * (random.uniform(i, 0, RandomStream::kTest, 8) - 0.5);
    }
    // The whole list in ascending id, as built.
    std::vector<std::uint32_t> offset, index;
    f.list.to_csr(offset, index);
    for (size_t i = 0; i < f.n; ++i)
      std::sort(index.begin() + static_cast<std::ptrdiff_t>(offset[i]),
                index.begin() + static_cast<std::ptrdiff_t>(offset[i + 1]),
                [&](std::uint32_t a, std::uint32_t b) { return f.ids[a] < f.ids[b]; });
    NeighborList full = NeighborList::from_csr(offset, index);
    partition_active(f.list, f.x.data(), f.ids, f.rule.support);
    expect_partitioned(f, full, f.list);
    // The extent the passes size their tables by (set by the list builder, kept by the partition) equals a scan.
    full.index_extent = 0;
    EXPECT_EQ(f.list.index_extent, 1 + *std::max_element(index.begin(), index.end()));
    EXPECT_EQ(neighbor_extent(f.list, f.n), neighbor_extent(full, f.n));
    for (const bool vector : {true, false}) {
      simd::avx2_enabled() = vector && __builtin_cpu_supports("avx2");
      simd::avx512_enabled() = vector && avx512_loops_allowed();
      const std::vector<double> a = all_passes(f, full), b = all_passes(f, f.list);
      EXPECT_EQ(differing(a, b), 0u) << "step " << step << (vector ? " vector" : " scalar");
    }
    simd::avx2_enabled() = __builtin_cpu_supports("avx2");
    simd::avx512_enabled() = avx512_loops_allowed();
  }
}

}  // namespace
}  // namespace tfsph
