#pragma once
// Small helpers for the film geometry tests: ids, neighbour lists, lattices.
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "geometry/local_frame.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph::testing_support {

inline std::vector<std::uint64_t> sequential_ids(size_t n) {
  std::vector<std::uint64_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::uint64_t{0});
  return ids;
}

inline NeighborList all_owned_list(const std::vector<double>& x, double radius) {
  const size_t n = x.size() / 3;
  return build_neighbor_list(x, n, sequential_ids(n), radius);
}

// A flat lattice of (2m+1)² points in the plane through `origin` with unit normal `normal`:
// square (spacing dx) or hexagonal (nearest-neighbour distance dx). Point 0 is the origin.
inline std::vector<double> plane_lattice(int m, double dx, bool hexagonal, const double origin[3],
                                         const double normal[3]) {
  double e1[3], e2[3];
  tangent_basis(normal, e1, e2);
  std::vector<double> x;
  auto push = [&](double a, double b) {
    for (int k = 0; k < 3; ++k) x.push_back(origin[k] + a * e1[k] + b * e2[k]);
  };
  push(0, 0);
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j) {
      if (i == 0 && j == 0) continue;
      if (hexagonal)
        push(dx * (i + 0.5 * j), dx * j * std::sqrt(3.0) / 2);
      else
        push(dx * i, dx * j);
    }
  return x;
}

// Lattice coordinates in the plane (the inverse of plane_lattice's map), for edge distances.
inline double in_plane_distance_from_origin(const double* x, const double origin[3]) {
  double d[3];
  vec3::sub(x, origin, d);
  return vec3::norm(d);
}

}  // namespace tfsph::testing_support
