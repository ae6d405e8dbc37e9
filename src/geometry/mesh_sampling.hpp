#pragma once
// Even (blue-noise) point sets on closed triangle meshes, for initial film particles.
#include <cstdint>
#include <vector>

#include "geometry/triangle_mesh.hpp"

namespace tfsph {

struct MeshSample {
  std::vector<double> position;  // 3 per point, on the mesh [m]
  std::vector<double> normal;    // outward unit normal, 3 per point (vertex normals interpolated)
  double area = 0.0;             // mesh area [m²]
  double spacing = 0.0;          // the requested spacing [m]; size() = round(area / spacing²)
  size_t size() const { return position.size() / 3; }
};

// N = round(area/spacing²) points on a closed mesh (check_closed_mesh), so the mean spacing
// sqrt(area/N) equals `spacing`. Method: weighted sample elimination (Yuksel, "Sample Elimination
// for Generating Poisson Disk Sample Sets", Eurographics 2015): 5N candidates uniform by area from
// the counter-based generator keyed by (seed, candidate), then the candidate most crowded within
// the hexagonal-packing distance is removed until N remain (ties go to the higher index), with
// Yuksel's weight limiting. Nearest-neighbour gaps come out at 0.75–1.2 spacings, mean 0.85. The result
// is a pure function of (mesh, spacing, seed). Normals point outward whichever way the mesh is
// oriented (the sign of its enclosed volume decides). Throws tfsph::Error for an open or
// inconsistent mesh, a non-positive spacing, or a spacing giving fewer than 4 or more than 10^8 points.
MeshSample sample_mesh(const TriangleMesh& mesh, double spacing, std::uint64_t seed);

}  // namespace tfsph
