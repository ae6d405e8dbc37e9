#include "boundary/solids_from_deck.hpp"

#include <cmath>
#include <string>

#include "config/deck.hpp"
#include "core/error.hpp"

namespace tfsph {

namespace {

SolidType solid_type(const std::string& name) {
  if (name == "plane") return SolidType::kPlane;
  if (name == "circular_rim") return SolidType::kCircularRim;
  if (name == "square_frame") return SolidType::kSquareFrame;
  if (name == "tube") return SolidType::kTube;
  fail("unknown boundary type '" + name + "'");  // the schema's choice list prevents this
}

// Unit vector or an error naming the entry.
std::array<double, 3> unit(std::array<double, 3> v, const std::string& where, const std::string& what) {
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(len > 0.0) || !std::isfinite(len)) fail(where + what + " must be a non-zero finite vector");
  for (double& c : v) c /= len;
  return v;
}

}  // namespace

std::vector<ImplicitSolid> solids_from_deck(const Deck& deck) {
  std::vector<ImplicitSolid> solids;
  const std::vector<DeckTable> entries = deck.table("boundaries");
  for (size_t k = 0; k < entries.size(); ++k) {
    const DeckTable& e = entries[k];
    const std::string type = e.string("type");
    ImplicitSolid s;
    s.type = solid_type(type);
    s.name = "boundaries[" + std::to_string(k) + "] (" + type + ")";
    const std::string where = e.origin() + ": boundaries[" + std::to_string(k) + "].";
    s.center = e.vector3("center");
    s.axis = unit(e.vector3("axis"), where, "axis");
    // Perpendicular to axis: validate_solid checks it below.
    if (s.type == SolidType::kSquareFrame) s.edge_direction = unit(e.vector3("edge_direction"), where, "edge_direction");
    s.radius = e.real("radius");
    s.wire_radius = e.real("wire_radius");
    s.inside = e.boolean("inside");
    s.velocity = e.vector3("velocity");
    try {
      validate_solid(s);
    } catch (const Error& error) {
      fail(e.origin() + ": " + error.what());
    }
    solids.push_back(s);
  }
  return solids;
}

}  // namespace tfsph
