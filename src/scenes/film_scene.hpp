#pragma once
// Film scenes: the initial film particles of scene.type bubble, mesh_bubble, flat_film and
// disk_film, run by the thin-film solver (film/film_solver.hpp).
//   bubble      a sphere (scene.radius, scene.center) sampled evenly (Fibonacci spiral) with
//               scene.film_particles particles
//   mesh_bubble a closed triangle mesh (scene.mesh_file, OBJ) sampled at scene.spacing
//   flat_film   a square of side scene.size in the plane z = center.z, lattice spacing
//               scene.spacing (or size/sqrt(film_particles)), optional Gaussian thickness bump
//   disk_film   a disk of scene.radius in the plane z = center.z, lattice inside it, optional
//               centripetal initial velocity −rate·(x − c) within centripetal_radius·radius
// Every film starts at the rest half-thickness h0: V_i = h0 · (area per particle).
#include <memory>

#include "config/deck.hpp"
#include "engine/physics.hpp"

namespace tfsph {

std::unique_ptr<Physics> make_film_scene(const Deck& deck);

// The initial particles of a film scene on every rank (the same list everywhere, in id order).
struct FilmSceneParticles {
  std::vector<double> position, normal, velocity, half_volume;  // 3, 3, 3, 1 per particle
  double spacing = 0;          // mean particle spacing [m]
  bool closed = false;         // a closed surface: bubble index 0 when film.closed_bubble
  std::array<double, 3> centre{0, 0, 0};
  size_t size() const { return half_volume.size(); }
};
FilmSceneParticles make_film_scene_particles(const Deck& deck);

}  // namespace tfsph
