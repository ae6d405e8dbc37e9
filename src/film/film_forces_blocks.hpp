#pragma once
// AVX2 blocks of add_tangential_forces' neighbour loop (film_simd.hpp): the candidates of owned
// particle i four at a time, with the same per-pair arithmetic as the scalar loop, each of the
// twelve sums adding its terms in list order, so the result is bitwise that of the scalar loop.
#include <cstddef>
#include <cstdint>
#include <span>

#include "film/film_forces.hpp"

namespace tfsph {

struct TangentialForceSums {
  double pressure[3] = {0.0, 0.0, 0.0}, grad_gamma[3] = {0.0, 0.0, 0.0};
  double viscous[3] = {0.0, 0.0, 0.0}, vortex[3] = {0.0, 0.0, 0.0};
};

// Whether the blocks run on this CPU (else tangential_force_blocks takes nothing).
bool tangential_force_blocks_available();

// Adds the terms of the first 4⌊|list|/4⌋ candidates of i to `sums`; returns how many it took.
size_t tangential_force_blocks(const FilmForceInput& in, size_t i, bool pressure, bool marangoni, bool viscous,
                               bool vortical, std::span<const std::uint32_t> list, TangentialForceSums& sums);

}  // namespace tfsph
