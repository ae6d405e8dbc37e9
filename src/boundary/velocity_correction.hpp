#pragma once
// Velocity correction against implicit walls (paper §7.4; the authors' "analytical" mode,
// reference-code.md §1.12). Plain functions over arrays, for the film and (later) the bulk solver.
//
// A particle at x (time t) with the velocity u it is about to move with (x_new = x + u·dt):
//  1. φ, n from the nearest solid at the new time t + dt (a moving wall is where it will be);
//  2. φ < margin: the velocity component into the wall, relative to the wall's own velocity
//     v_w, is removed, (u − v_w)·n < 0 → (u − v_w)·n = 0;
//  3. if the predicted position x + u·dt would still have φ < 0 (measured with the same
//     nearest solid), the normal velocity is set to (margin − φ)/dt so that, to first order in
//     the wall's curvature, the particle ends at φ = margin (a particle already inside the wall
//     is pushed back to margin in one step).
// The film uses margin = 0.5 Δx.
#include <cstddef>
#include <vector>

#include "boundary/implicit_solid.hpp"

namespace tfsph {

// Corrects u in place for one particle; returns true when it changed u. No-op (false) without
// solids, or when φ at x is not finite (e.g. a NaN position): the caller's checks report those.
bool correct_wall_velocity(const std::vector<ImplicitSolid>& solids, const double* x, double new_time, double dt,
                           double margin, double* u);

// For n particles (x and u: 3 per particle); particles with skip[i] != 0 are left alone (skip
// may be null). Returns the number of particles corrected.
size_t correct_wall_velocities(const std::vector<ImplicitSolid>& solids, size_t n, const double* x,
                               const double* skip, double new_time, double dt, double margin, double* u);

}  // namespace tfsph
