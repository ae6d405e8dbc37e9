#pragma once
// Coupled film + bulk scenes (transitions.enabled = true): any film scene (scene.type bubble,
// mesh_bubble, flat_film, disk_film) run together with the bulk solver and the codimension
// transitions of §7.1 (transitions/transitions.hpp), plus optional bulk drops above the film
// (scene.drops.*) and a scripted puncture (transitions.puncture.*).
//
// One step, common dt = min(film stable dt, bulk stable dt):
//   film step (FilmSolver::advance, ending with the height pass)
//   bulk step (BulkSolver::advance, ending with density and normals)
//   [the step that reaches transitions.puncture.time: puncture, then FilmSolver::open_bubbles]
//   transitions (run_transitions: decide on the state at the end of the step, with the holes of
//   transitions.perforation.* from the step that reaches its time on, move, rebuild both species,
//   recompute the film's h and the bulk's ρ, p, n; the first perforation transfer opens the bubbles)
// Drop k (k = 0 .. count−1) is centred at c + (ring cos 2πk/count, ring sin 2πk/count, height);
// its particles are the lattice points of spacing scene.bulk.spacing inside the sphere, numbered
// kFirstBulkId + running index over the drops in order (x fastest), so ids do not depend on ranks.
#include <memory>

#include "config/deck.hpp"
#include "engine/physics.hpp"

namespace tfsph {

std::unique_ptr<Physics> make_coupled_scene(const Deck& deck);

// Positions of the drops' particles (3 per particle), in id order.
std::vector<double> drop_particle_positions(const Deck& deck);

}  // namespace tfsph
