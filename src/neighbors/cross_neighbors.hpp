#pragma once
// Cross-species neighbour query (codimension transitions, §7.1): for each owned particle i of
// species A, the particles j of species B (owned and ghosts) with |x_j − x_i| < radius, in
// ascending global id of B (the same canonical order as NeighborList, so loops over the result
// give the same answer on any rank count). The result's indices are local indices into B.
//
// Completeness on a rank: B's ghost layer holds every B particle within width_B = H_B (1 + s) of
// the rank's region when it was built (s = skin fraction); since then B particles moved at most
// s H_B / 2, and owned A particles at most s H_A / 2 outside the region (the engine rebuilds
// before either is exceeded). So the answer is complete when
//   radius <= H_B (1 + s/2) − s H_A / 2          (max_cross_radius below).
#include <cstdint>
#include <span>

#include "neighbors/neighbor_list.hpp"

namespace tfsph {

NeighborList build_cross_neighbor_list(std::span<const double> positions_a, size_t n_owned_a,
                                       std::span<const double> positions_b, std::span<const std::uint64_t> ids_b,
                                       double radius);

// The largest radius for which build_cross_neighbor_list is complete on every rank (see above):
// support_b, support_a the support radii of B and A, skin the Verlet skin fraction.
inline double max_cross_radius(double support_a, double support_b, double skin) {
  return support_b * (1.0 + 0.5 * skin) - 0.5 * skin * support_a;
}

}  // namespace tfsph
