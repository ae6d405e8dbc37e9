#include "geometry/mesh_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "core/error.hpp"
#include "core/random.hpp"
#include "geometry/vec3.hpp"

namespace tfsph {

namespace {

constexpr size_t kCandidatesPerPoint = 5;  // Yuksel's recommended ratio
constexpr double kWeightExponent = 8.0;    // Yuksel's α
constexpr double kLimitFraction = 0.65;    // Yuksel's β and γ of the weight limit
constexpr double kLimitExponent = 1.5;     // (measured: raises the smallest gap from 0.68 to 0.75 spacings)

struct Candidate {
  double x[3];
  std::uint32_t triangle;
  double barycentric[3];
};

// Area-weighted vertex normals of the mesh.
std::vector<double> vertex_normals(const TriangleMesh& mesh) {
  std::vector<double> normals(3 * mesh.n_vertices(), 0.0);
  for (size_t f = 0; f < mesh.n_triangles(); ++f) {
    const std::uint32_t* v = &mesh.triangles[3 * f];
    double ab[3], ac[3], n[3];
    vec3::sub(&mesh.vertices[3 * v[1]], &mesh.vertices[3 * v[0]], ab);
    vec3::sub(&mesh.vertices[3 * v[2]], &mesh.vertices[3 * v[0]], ac);
    vec3::cross(ab, ac, n);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) normals[3 * v[k] + c] += n[c];
  }
  for (size_t v = 0; v < mesh.n_vertices(); ++v) vec3::normalize(&normals[3 * v]);
  return normals;
}

}  // namespace

MeshSample sample_mesh(const TriangleMesh& mesh, double spacing, std::uint64_t seed) {
  check_closed_mesh(mesh, "sample_mesh");
  if (!(spacing > 0.0) || !std::isfinite(spacing)) fail("sample_mesh: the spacing must be positive");
  const double area = mesh_area(mesh);
  const double volume = mesh_signed_volume(mesh);
  const double target = std::round(area / (spacing * spacing));
  if (target < 4.0) fail("sample_mesh: the spacing is too large for this mesh (fewer than 4 points)");
  if (target > 1e8) fail("sample_mesh: the spacing is too small for this mesh (more than 10^8 points)");
  if (!(std::fabs(volume) > 0.0)) fail("sample_mesh: the mesh encloses no volume");
  const double orientation = volume > 0.0 ? 1.0 : -1.0;
  const size_t n_points = static_cast<size_t>(target);
  const size_t n_candidates = kCandidatesPerPoint * n_points;

  // Cumulative triangle areas for choosing a triangle by area.
  std::vector<double> cumulative(mesh.n_triangles());
  double running = 0.0;
  for (size_t f = 0; f < mesh.n_triangles(); ++f) {
    const std::uint32_t* v = &mesh.triangles[3 * f];
    double ab[3], ac[3], n[3];
    vec3::sub(&mesh.vertices[3 * v[1]], &mesh.vertices[3 * v[0]], ab);
    vec3::sub(&mesh.vertices[3 * v[2]], &mesh.vertices[3 * v[0]], ac);
    vec3::cross(ab, ac, n);
    running += 0.5 * vec3::norm(n);
    cumulative[f] = running;
  }

  const CounterRandom rng(seed);
  std::vector<Candidate> candidates(n_candidates);
  for (size_t k = 0; k < n_candidates; ++k) {
    const double pick = rng.uniform(k, 0, RandomStream::kInitialJitter, 0) * running;
    const size_t f = std::min<size_t>(
        static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()),
        mesh.n_triangles() - 1);
    // Uniform point in a triangle: barycentric (1 − √u, √u (1 − w), √u w).
    const double root = std::sqrt(rng.uniform(k, 0, RandomStream::kInitialJitter, 1));
    const double w = rng.uniform(k, 0, RandomStream::kInitialJitter, 2);
    Candidate& c = candidates[k];
    c.triangle = static_cast<std::uint32_t>(f);
    c.barycentric[0] = 1.0 - root;
    c.barycentric[1] = root * (1.0 - w);
    c.barycentric[2] = root * w;
    for (int d = 0; d < 3; ++d) {
      c.x[d] = 0.0;
      for (int corner = 0; corner < 3; ++corner)
        c.x[d] += c.barycentric[corner] * mesh.vertices[3 * mesh.triangles[3 * f + corner] + d];
    }
  }

  // Neighbours within twice the hexagonal-packing disk radius r_max = sqrt(A / (2√3 N)).
  const double reach = 2.0 * std::sqrt(area / (2.0 * std::sqrt(3.0) * static_cast<double>(n_points)));
  const double ratio = static_cast<double>(n_points) / static_cast<double>(n_candidates);
  const double limit = reach * (1.0 - std::pow(ratio, kLimitExponent)) * kLimitFraction;
  auto cell_of = [&](const double* x, int d) { return static_cast<std::int64_t>(std::floor(x[d] / reach)); };
  auto cell_key = [](std::int64_t a, std::int64_t b, std::int64_t c) {
    constexpr std::int64_t offset = 1 << 20;
    return (static_cast<std::uint64_t>(a + offset) << 42) ^ (static_cast<std::uint64_t>(b + offset) << 21) ^
           static_cast<std::uint64_t>(c + offset);
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  for (size_t k = 0; k < n_candidates; ++k) {
    const double* x = candidates[k].x;
    cells[cell_key(cell_of(x, 0), cell_of(x, 1), cell_of(x, 2))].push_back(static_cast<std::uint32_t>(k));
  }
  std::vector<std::uint64_t> offset(n_candidates + 1, 0);
  std::vector<std::uint32_t> neighbor;
  std::vector<double> pair_weight;
  std::vector<double> weight(n_candidates, 0.0);
  for (size_t k = 0; k < n_candidates; ++k) {
    const double* x = candidates[k].x;
    const std::int64_t cx = cell_of(x, 0), cy = cell_of(x, 1), cz = cell_of(x, 2);
    const size_t first = neighbor.size();
    for (std::int64_t a = -1; a <= 1; ++a)
      for (std::int64_t b = -1; b <= 1; ++b)
        for (std::int64_t c = -1; c <= 1; ++c) {
          auto it = cells.find(cell_key(cx + a, cy + b, cz + c));
          if (it == cells.end()) continue;
          for (std::uint32_t j : it->second) {
            if (j == k) continue;
            double d[3];
            vec3::sub(candidates[j].x, x, d);
            const double dist = vec3::norm(d);
            if (dist < reach) neighbor.push_back(j);
          }
        }
    // Fixed order (ascending index) so the weight sums do not depend on the hash map's layout.
    std::sort(neighbor.begin() + static_cast<std::ptrdiff_t>(first), neighbor.end());
    for (size_t e = first; e < neighbor.size(); ++e) {
      double d[3];
      vec3::sub(candidates[neighbor[e]].x, x, d);
      // Weight limiting (Yuksel §4): distances below 2 r_min count as 2 r_min, so a close pair
      // does not dominate the elimination order.
      const double limited = std::max(vec3::norm(d), limit);
      const double w = std::pow(1.0 - limited / reach, kWeightExponent);
      pair_weight.push_back(w);
      weight[k] += w;
    }
    offset[k + 1] = neighbor.size();
  }

  // Remove the most crowded candidate until n_points remain. A lazy max-heap: stale entries (whose
  // weight no longer matches) are skipped when popped.
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry> heap;
  for (size_t k = 0; k < n_candidates; ++k) heap.emplace(weight[k], static_cast<std::uint32_t>(k));
  std::vector<char> removed(n_candidates, 0);
  size_t remaining = n_candidates;
  while (remaining > n_points) {
    const auto [w, k] = heap.top();
    heap.pop();
    if (removed[k] || w != weight[k]) continue;
    removed[k] = 1;
    --remaining;
    for (std::uint64_t e = offset[k]; e < offset[k + 1]; ++e) {
      const std::uint32_t j = neighbor[e];
      if (removed[j]) continue;
      weight[j] -= pair_weight[e];
      heap.emplace(weight[j], j);
    }
  }

  const std::vector<double> normals = vertex_normals(mesh);
  MeshSample sample;
  sample.area = area;
  sample.spacing = spacing;
  sample.position.reserve(3 * n_points);
  sample.normal.reserve(3 * n_points);
  for (size_t k = 0; k < n_candidates; ++k) {
    if (removed[k]) continue;
    const Candidate& c = candidates[k];
    double n[3] = {0.0, 0.0, 0.0};
    for (int corner = 0; corner < 3; ++corner)
      for (int d = 0; d < 3; ++d)
        n[d] += c.barycentric[corner] * normals[3 * mesh.triangles[3 * c.triangle + corner] + d];
    vec3::normalize(n);
    for (int d = 0; d < 3; ++d) sample.position.push_back(c.x[d]);
    for (int d = 0; d < 3; ++d) sample.normal.push_back(orientation * n[d]);
  }
  return sample;
}

}  // namespace tfsph
