#pragma once
// Bulk scenes, run by the volumetric solver alone (bulk/bulk_solver.hpp):
//   bulk_block  a cube of fluid, edge scene.bulk.edge_length, centred at scene.bulk.center, on a
//               cubic lattice of spacing scene.bulk.spacing, at rest. With surface tension and no
//               gravity it relaxes to a sphere (docs/validation/bulk.md). scene.jitter moves
//               each particle by up to ±jitter·Δx per axis (counter-based random numbers keyed by
//               its lattice index), which keeps the lattice from locking into a crystal.
// Particle k of the lattice (x fastest, then y, then z) has id kFirstBulkId + k.
#include <memory>

#include "config/deck.hpp"
#include "bulk/bulk_block.hpp"
#include "engine/physics.hpp"

namespace tfsph {

std::unique_ptr<Physics> make_bulk_scene(const Deck& deck);

// The lattice of bulk_block from scene.bulk.*, scene.jitter and run.seed (per edge: edge/spacing, rounded).
BulkBlock bulk_block_from_deck(const Deck& deck);

}  // namespace tfsph
