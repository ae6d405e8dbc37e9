#pragma once
// Drag of the surrounding air on the film's normal motion (not in the paper; a tfsph addition).
// Algorithm 2's viscosity acts only along the film, so nothing damps motion normal to it and a
// film disturbed from equilibrium (the catenoid started from a cylinder) oscillates about it
// indefinitely. a_i −= c (u_i·n_i) n_i, c = film.normal_damping [1/s]; rate 0 adds nothing.
#include <cstddef>

namespace tfsph {

// Adds −c (u_i·n_i) n_i to the acceleration of every owned particle with boundary[i] == 0
// (rim particles follow their solid; boundary may be null: all particles are fluid).
void add_normal_damping(size_t n_owned, double rate, const double* normal, const double* velocity,
                        const double* boundary, double* acceleration);

}  // namespace tfsph
