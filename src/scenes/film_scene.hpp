#pragma once
// Film scenes (bubble, mesh_bubble, flat_film, disk_film): initial particles for the film solver.
#include <memory>

#include "config/deck.hpp"
#include "engine/physics.hpp"

namespace tfsph {

std::unique_ptr<Physics> make_film_scene(const Deck& deck);

}  // namespace tfsph
