// Each film geometry pass gives bitwise the same value for a particle whatever the local storage
// order and whichever particles are owned or ghosts, as long as the inputs agree: the property that
// makes results independent of the rank count (neighbours are summed in ascending global id).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/random.hpp"
#include "film/curvature.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "film_test_support.hpp"
#include "geometry/analytic_surfaces.hpp"

namespace {

using namespace tfsph;
using namespace tfsph::testing_support;

struct PassResults {
  std::vector<double> first_normals, normals, h, two_kappa;
};

// The first-step geometry passes over local arrays (owned first); inputs of ghosts come from
// `reference` (what a ghost exchange would deliver) via their global id.
PassResults run_passes(const std::vector<double>& x, const std::vector<std::uint64_t>& ids, size_t n_owned,
                       const std::vector<double>& side, double H, const PassResults* reference) {
  const size_t n = ids.size();
  const NeighborList list = build_neighbor_list(x, n_owned, ids, H);
  auto from_reference = [&](std::vector<double>& field, const std::vector<double>& ref, int components) {
    for (size_t i = n_owned; i < n; ++i)
      for (int k = 0; k < components; ++k) field[components * i + k] = ref[components * ids[i] + k];
  };
  PassResults out;
  out.first_normals.assign(3 * n, 0.0);
  compute_normals(n_owned, x.data(), list, FilmNeighborRule{H, -1.0}, out.first_normals.data());
  for (size_t i = 0; i < n_owned; ++i)
    if (vec3::dot(&out.first_normals[3 * i], &side[3 * i]) < 0)
      for (int k = 0; k < 3; ++k) out.first_normals[3 * i + k] *= -1;
  if (reference) from_reference(out.first_normals, reference->first_normals, 3);
  out.normals = out.first_normals;
  compute_normals(n_owned, x.data(), list, FilmNeighborRule{H, 0.2}, out.normals.data());
  if (reference) from_reference(out.normals, reference->normals, 3);
  const std::vector<double> V(n, 1e-9);
  out.h.assign(n, 0.0);
  compute_numerical_height(n_owned, x.data(), out.normals.data(), V.data(), list, FilmNeighborRule{H, 0.2},
                           out.h.data());
  if (reference) from_reference(out.h, reference->h, 1);
  out.two_kappa.assign(n, 0.0);
  compute_mean_curvature(n_owned, x.data(), out.normals.data(), V.data(), out.h.data(), list,
                         FilmNeighborRule{H, 0.2}, out.two_kappa.data());
  return out;
}

TEST(FilmRankIndependence, PassesAreBitwiseIndependentOfOwnershipAndOrder) {
  const SurfacePoints s = sample_random(AnalyticSurface::kTorus, 1500, 4);
  const size_t n = s.size();
  const double H = 4 * s.mean_spacing();
  const PassResults full = run_passes(s.position, sequential_ids(n), n, s.normal, H, nullptr);

  // Three "ranks": slabs in x, each with its owned particles and every other particle as a ghost,
  // both in a shuffled local order.
  const CounterRandom rng(99);
  for (int rank = 0; rank < 3; ++rank) {
    std::vector<std::uint64_t> owned, ghosts;
    for (std::uint64_t id = 0; id < n; ++id) {
      const int slab = std::clamp(static_cast<int>((s.position[3 * id] + 1.1) / 2.2 * 3), 0, 2);
      (slab == rank ? owned : ghosts).push_back(id);
    }
    auto shuffle = [&](std::vector<std::uint64_t>& v) {
      std::sort(v.begin(), v.end(), [&](std::uint64_t a, std::uint64_t b) {
        return rng.bits(a, rank, RandomStream::kTest)[0] < rng.bits(b, rank, RandomStream::kTest)[0];
      });
    };
    ASSERT_GT(owned.size(), 300u);
    shuffle(owned);
    shuffle(ghosts);
    std::vector<std::uint64_t> ids = owned;
    ids.insert(ids.end(), ghosts.begin(), ghosts.end());
    std::vector<double> x, side;
    for (std::uint64_t id : ids) {
      x.insert(x.end(), &s.position[3 * id], &s.position[3 * id] + 3);
      side.insert(side.end(), &s.normal[3 * id], &s.normal[3 * id] + 3);
    }
    const PassResults part = run_passes(x, ids, owned.size(), side, H, &full);
    for (size_t i = 0; i < owned.size(); ++i) {
      const std::uint64_t id = ids[i];
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(part.first_normals[3 * i + k], full.first_normals[3 * id + k]) << "id " << id;
        ASSERT_EQ(part.normals[3 * i + k], full.normals[3 * id + k]) << "id " << id;
      }
      ASSERT_EQ(part.h[i], full.h[id]) << "id " << id;
      ASSERT_EQ(part.two_kappa[i], full.two_kappa[id]) << "id " << id;
    }
  }
}

}  // namespace
