// Even sampling of closed meshes: count, spacing, normals, enclosed volume, determinism, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "geometry/mesh_sampling.hpp"
#include "geometry/vec3.hpp"
#include "neighbors/cell_list.hpp"

namespace {

using namespace tfsph;

const std::string kBubble = std::string(TFSPH_SOURCE_DIR) + "/input/meshes/irregular_bubble.obj";

struct Spacing {
  double min = 1e300, max = 0, mean = 0;
};

Spacing nearest_neighbour_distances(const MeshSample& s) {
  const size_t n = s.size();
  std::vector<std::uint64_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  const NeighborList list = build_neighbor_list(s.position, n, ids, 3 * s.spacing);
  Spacing out;
  for (size_t i = 0; i < n; ++i) {
    double nearest = 1e300;
    for (std::uint32_t j : list.of(i)) {
      double d[3];
      vec3::sub(&s.position[3 * j], &s.position[3 * i], d);
      nearest = std::min(nearest, vec3::norm(d));
    }
    out.min = std::min(out.min, nearest);
    out.max = std::max(out.max, nearest);
    out.mean += nearest / static_cast<double>(n);
  }
  return out;
}

TEST(MeshSampling, IrregularBubbleIsEvenAndEnclosesTheMeshVolume) {
  const TriangleMesh mesh = read_obj(kBubble);
  const double mesh_volume = mesh_signed_volume(mesh);
  const double spacing = 0.06;
  const MeshSample s = sample_mesh(mesh, spacing, 17);
  EXPECT_EQ(s.size(), static_cast<size_t>(std::round(mesh_area(mesh) / (spacing * spacing))));

  // Even spacing. Measured: nearest-neighbour distance min 0.747, mean 0.848, max 1.19 (× spacing).
  // Independent uniform points would give min → 0 and mean 0.5; a perfect hexagonal lattice 1.07
  // everywhere. The bounds leave ~0.03 (0.06 for the max, a single extreme) around the measurement.
  const Spacing nn = nearest_neighbour_distances(s);
  EXPECT_GT(nn.min / spacing, 0.72);
  EXPECT_GT(nn.mean / spacing, 0.82);
  EXPECT_LT(nn.max / spacing, 1.25);

  // Outward unit normals; the pyramid sum Σ (A/N)/3 n·(x − c) about the centroid c (paper §7.2,
  // decisions.md item 3) recovers the mesh volume. Its error is sampling noise of relative size
  // ~ spread(n·(x−c))/mean/√N ≈ 0.2/√3560 ≈ 0.3% for independent points, less for even ones;
  // measured 0.05%. Bound 0.5%.
  double centroid[3] = {0, 0, 0};
  for (size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) centroid[k] += s.position[3 * i + k] / static_cast<double>(s.size());
  double volume = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(vec3::norm(&s.normal[3 * i]), 1.0, 1e-14);
    double d[3];
    vec3::sub(&s.position[3 * i], centroid, d);
    EXPECT_GT(vec3::dot(d, &s.normal[3 * i]), 0.0) << "normal must point outward (star-shaped mesh)";
    volume += s.area / static_cast<double>(s.size()) / 3.0 * vec3::dot(d, &s.normal[3 * i]);
  }
  EXPECT_NEAR(volume / mesh_volume, 1.0, 5e-3);
}

TEST(MeshSampling, DeterministicAndOrientationIndependent) {
  TriangleMesh mesh = read_obj(kBubble);
  const MeshSample a = sample_mesh(mesh, 0.1, 3), b = sample_mesh(mesh, 0.1, 3), c = sample_mesh(mesh, 0.1, 4);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_NE(a.position, c.position);
  // An inside-out mesh still gets outward normals (the star-shaped bubble: n·x > 0 about its centre).
  for (size_t f = 0; f < mesh.n_triangles(); ++f) std::swap(mesh.triangles[3 * f + 1], mesh.triangles[3 * f + 2]);
  const MeshSample flipped = sample_mesh(mesh, 0.1, 3);
  EXPECT_EQ(flipped.size(), a.size());
  for (size_t i = 0; i < flipped.size(); ++i) EXPECT_GT(vec3::dot(&flipped.normal[3 * i], &flipped.position[3 * i]), 0.0);
}

TEST(MeshSampling, BadInput) {
  TriangleMesh mesh = read_obj(kBubble);
  EXPECT_THROW(sample_mesh(mesh, 0.0, 1), Error);
  EXPECT_THROW(sample_mesh(mesh, std::nan(""), 1), Error);
  EXPECT_THROW(sample_mesh(mesh, 10.0, 1), Error);   // fewer than 4 points
  EXPECT_THROW(sample_mesh(mesh, 1e-5, 1), Error);   // more than 1e8 points
  mesh.triangles.resize(mesh.triangles.size() - 3);  // open
  EXPECT_THROW(sample_mesh(mesh, 0.1, 1), Error);
}

}  // namespace
