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
// Rim scenes (scenes/rim_scenes.hpp; the deck's `boundaries` table must hold the matching solids):
//   rim_disk     a disk in a circular rim (Newton profile Fig. 11, Rayleigh–Taylor Fig. 9)
//   square_frame a square film in a square frame (Fig. 8)
//   catenoid     a cylinder between two coaxial circular rims (Figs. 13, 17)
//   half_bubble  a hemisphere standing on a plane (Fig. 7)
// Every film starts at the rest half-thickness h0: V_i = h0 · (area per particle), then optionally
// perturbed by Perlin noise (scene.perlin.*, apply_perlin_perturbation).
#include <array>
#include <memory>
#include <vector>

#include "config/deck.hpp"
#include "engine/physics.hpp"
#include "film/film_fields.hpp"
#include "particles/particle_set.hpp"
#include "io/interference_colour.hpp"

namespace tfsph {

std::unique_ptr<Physics> make_film_scene(const Deck& deck);

// The output.colour.* keys as the interference-colour settings (io/interference_colour.hpp).
ColourSettings colour_settings_from_deck(const Deck& deck);

// Attach the compute of the film's computed output field `colour` (the interference colour of
// the thickness 2ĥ, film/film_fields.hpp) to a registry holding the film fields. `table` must
// outlive every particle set made from the registry (the physics that owns it).
void attach_film_colour(FieldRegistry& registry, const ColourTable& table);

// The initial particles of a film scene on every rank (the same list everywhere, in id order).
struct FilmSceneParticles {
  std::vector<double> position, normal, velocity, half_volume;  // 3, 3, 3, 1 per particle
  // 1 per particle: rim flag (0 fluid, k >= 1 fixed to solid k − 1 of `boundaries`), half mass
  // (0 = ρV, set by the solver) and advected half-height (0 = h, set by the solver).
  std::vector<double> boundary, mass, h_adv;
  double spacing = 0;          // mean particle spacing [m]
  bool closed = false;         // a closed surface: bubble index 0 when film.closed_bubble
  std::array<double, 3> centre{0, 0, 0};
  size_t size() const { return half_volume.size(); }
  // Free the per-particle arrays once they are in the ParticleSet (about 100 B per particle held
  // for the whole run otherwise); spacing, closed and centre stay.
  void release_particles();
  bool released = false;
  // Append one particle (its id is its index).
  void add(const std::array<double, 3>& x, const std::array<double, 3>& n, double volume,
           const std::array<double, 3>& u = {0, 0, 0}, double rim = 0.0, double half_mass = 0.0,
           double advected_height = 0.0);
};
FilmSceneParticles make_film_scene_particles(const Deck& deck);

// Add the scene's particles with index ≡ rank (mod size) to the film set as owned particles (the
// id is the index; bubble index 0 when `bubble`, else −1), then release the scene's arrays. A
// second call on the same scene is a logic error (it would silently add nothing).
void add_film_scene_particles(FilmSceneParticles& scene, const FilmFields& fields, bool bubble, ParticleSet& particles,
                              int rank, int size);

// Multiply V by 1 + A_V n_V(f x) and set m = ρV (1 + A_ρ n_ρ(f x)) with two independent Perlin
// noises of the run seed (channels 0 and 1). No-op when both amplitudes are 0. Called by
// make_film_scene_particles for every scene type (Fig. 8's frame; the bubble's uneven thickness).
void apply_perlin_perturbation(const Deck& deck, FilmSceneParticles& s);

}  // namespace tfsph
