#pragma once
// A cube of bulk particles on a cubic lattice (the bulk_block scene and its tests): particle k
// (x fastest, then y, then z) sits at centre + (index − (n − 1)/2) Δx, moved by up to ±jitter·Δx
// per axis with counter-based random numbers keyed by k, so the layout is the same on any rank.
#include <array>
#include <cstdint>

namespace tfsph {

struct BulkBlock {
  std::array<double, 3> centre{0.0, 0.0, 0.0};
  double spacing = 0.0;      // Δx [m]
  long long per_edge = 0;    // particles per edge
  double jitter = 0.0;       // fraction of the spacing
  std::uint64_t seed = 1;    // run.seed
  std::array<double, 3> position(std::uint64_t k) const;  // k in [0, size())
  std::uint64_t size() const { return static_cast<std::uint64_t>(per_edge * per_edge * per_edge); }
};

}  // namespace tfsph
