#include "scenes/film_scene.hpp"

#include "core/error.hpp"

namespace tfsph {

std::unique_ptr<Physics> make_film_scene(const Deck& deck) {
  throw Error(deck.origin("scene.type") + ": scene type '" + deck.string("scene.type") + "' is not available in this build");
}

}  // namespace tfsph
