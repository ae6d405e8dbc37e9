#include "film/film_fields.hpp"

#include <vector>

namespace tfsph {

namespace {

// Derived fields are recomputed every step before anything reads them, but they also travel
// with a particle that changes owner, so a frame written after the step shows the values of
// that step on every particle (the contract asks for kGhosted|kOutput; kMigrated is added).
constexpr unsigned kDerived = kGhosted | kOutput | kMigrated;

struct Entry {
  FieldId FilmFields::*member;
  FieldSpec spec;
};

const std::vector<Entry>& film_field_table() {
  static const std::vector<Entry> table = {
      {&FilmFields::position, {"position", 3, kStateField, "m", "particle position"}},
      {&FilmFields::velocity, {"velocity", 3, kStateField, "m/s", "particle velocity"}},
      {&FilmFields::half_volume, {"half_volume", 1, kStateField, "m³", "half volume V = m/rho, constant (paper 6.1)"}},
      {&FilmFields::mass, {"mass", 1, kStateField, "kg", "half mass m = rho V"}},
      {&FilmFields::h_adv, {"h_adv", 1, kStateField, "m", "advected half-height, eq. (12)"}},
      {&FilmFields::surfactant, {"surfactant", 1, kStateField, "1", "surfactant concentration Gamma"}},
      {&FilmFields::vorticity, {"vorticity", 1, kStateField, "1/s", "carried vorticity zeta (6.4)"}},
      {&FilmFields::normal, {"normal", 3, kStateField, "1", "unit normal of the film (outward on bubbles)"}},
      {&FilmFields::bubble, {"bubble", 1, kStateField, "1", "index of the closed bubble, -1 for none"}},
      {&FilmFields::boundary, {"boundary", 1, kStateField, "1", "0 fluid, k >= 1 rim particle of solid k-1 (boundaries)"}},
      {&FilmFields::h, {"h", 1, kDerived, "m", "numerical half-height, eq. (11)"}},
      {&FilmFields::gamma, {"gamma", 1, kDerived, "N/m", "surface tension gamma = gamma0 - gamma_a Gamma"}},
      {&FilmFields::two_kappa_c, {"two_kappa_c", 1, kDerived, "1/m", "twice the mean curvature, eq. (21)"}},
      {&FilmFields::kappa_h, {"kappa_h", 1, kDerived, "1/m", "thickness curvature kappa_h = Laplacian(h)/2"}},
      {&FilmFields::divergence, {"divergence", 1, kDerived, "1/s", "surface divergence of the tangential velocity"}},
      {&FilmFields::pressure, {"pressure", 1, kDerived, "Pa", "film pressure, eq. (20)"}},
      {&FilmFields::acceleration, {"acceleration", 3, 0u, "m/s²", "acceleration f/m of the current step"}},
      {&FilmFields::thickness_nm, {"thickness_nm", 1, kOutput, "nm", "film thickness 2 h_adv in nanometres"}},
      {&FilmFields::colour, {"colour", 3, kOutput, "1", "interference colour (sRGB)"}},
      {&FilmFields::area, {"area", 1, kOutput, "m²", "area V/h represented by the particle"}},
  };
  return table;
}

}  // namespace

FilmFields declare_film_fields(FieldRegistry& registry) {
  FilmFields fields;
  for (const Entry& e : film_field_table()) fields.*(e.member) = registry.declare(e.spec);
  return fields;
}

FilmFields find_film_fields(const FieldRegistry& registry) {
  FilmFields fields;
  for (const Entry& e : film_field_table()) fields.*(e.member) = registry.require(e.spec.name);
  return fields;
}

}  // namespace tfsph
