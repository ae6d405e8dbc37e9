#pragma once
// The deck table `boundaries` (docs/deck.md) as implicit solids, in deck order: solid k is the
// one that rim particles with boundary = k + 1 are attached to (film/film_fields.hpp).
#include <vector>

#include "boundary/implicit_solid.hpp"

namespace tfsph {

class Deck;

// Reads every entry, normalises axis (and edge_direction), checks the parameters with
// validate_solid; errors name the entry's deck origin (file:line:col).
std::vector<ImplicitSolid> solids_from_deck(const Deck& deck);

}  // namespace tfsph
