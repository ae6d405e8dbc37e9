#pragma once
// Initial particles of the rim scenes (paper §7.4, §9). Each puts fixed rim particles (field
// boundary = k >= 1: fixed to solid k − 1 of the deck's `boundaries` table, moving with it) where
// the film meets a solid, and fluid particles (boundary = 0) inside. The solids themselves are the
// `boundaries` table (boundary/implicit_solid.hpp); these scenes read the scene.* geometry and,
// when the table is not empty, check that its entries are the matching solids (type, centre,
// axis, radius), naming the deck keys otherwise (docs/scenes.md shows the pairs).
//
//   rim_disk      disk of radius R (scene.radius) about scene.center in the plane ⟂ scene.axis,
//                 hexagonal (or square) lattice of spacing Δx inside R − Δx, rim rings of
//                 round(2πr/Δx) particles at r = R, R + √3/2 Δx, ... (scene.rim_rows), solid 0.
//                 Optional two halves split by scene.up: mass × upper_density_factor above,
//                 volume × lower_height_factor below (Rayleigh–Taylor, Fig. 9), meeting at z = 0
//                 or at a seeded cosine interface (scene.interface_amplitude, _mode_min/_max).
//   square_frame  square of side L (scene.size), edges along scene.edge_direction and
//                 axis × edge, lattice inside L/2 − Δx, rim squares of half-side L/2 + kΔx with
//                 particles every ≈ Δx (solid 0).
//   catenoid      cylinder of radius R along scene.axis from −d/2 to d/2 (d = scene.separation),
//                 rings of round(2πR/Δx) particles, staggered rows ≈ √3/2 Δx apart; the end rows
//                 (and rim_rows − 1 more beyond each) are rims: −d/2 → solid 0, +d/2 → solid 1.
//   half_bubble   hemisphere of radius R on the plane through scene.center with normal
//                 scene.axis, sampled evenly (Fibonacci sphere); particles within Δx/2 of the plane
//                 and below it are fixed to solid 0. With scene.mirror_closure the whole lower
//                 hemisphere is kept as fixed particles inside the solid: the bubble is then a
//                 closed surface, so the centroid pyramid sum of film/bubble_gas (§7.2) gives the
//                 hemisphere's volume plus a constant, and the Laplace jump 4γ/R comes out right.
//                 Without it the sum misses the base disk (πR³/2 instead of 2πR³/3).
//   hanging_hemisphere  the lower hemisphere (along −scene.axis) of radius R about scene.center,
//                 sampled like half_bubble, hanging from a circular rim (solid 0) on its equator:
//                 particles within Δx/2 below the equator and above it are rim particles. Open film
//                 (no gas); the dripping scene (Fig. 14).
// All scenes: optional Perlin-noise perturbation of V and m (scene.perlin.*, applied for every
// scene type by make_film_scene_particles), jitter of the fluid
// particles (scene.jitter, lattice scenes), Δx = scene.spacing or from scene.film_particles.
#include "config/deck.hpp"
#include "scenes/film_scene.hpp"

namespace tfsph {

void make_rim_disk(const Deck& deck, FilmSceneParticles& s);
void make_square_frame(const Deck& deck, FilmSceneParticles& s);
void make_catenoid(const Deck& deck, FilmSceneParticles& s);
void make_half_bubble(const Deck& deck, FilmSceneParticles& s);
void make_hanging_hemisphere(const Deck& deck, FilmSceneParticles& s);

}  // namespace tfsph
