#include "film/film_fields.hpp"

#include <vector>

#include "core/error.hpp"
#include "particles/particle_set.hpp"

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
  };
  return table;
}

// Output-only fields, computed from the state when a frame is written (FieldRegistry::
// declare_computed): 40 bytes per particle that are not stored.
struct ComputedEntry {
  ComputedFieldId FilmFields::*member;
  FieldSpec spec;
};

const std::vector<ComputedEntry>& film_computed_table() {
  static const std::vector<ComputedEntry> table = {
      {&FilmFields::thickness_nm, {"thickness_nm", 1, kOutput, "nm", "film thickness 2 h_adv in nanometres"}},
      {&FilmFields::colour, {"colour", 3, kOutput, "1", "interference colour (sRGB)"}},
      {&FilmFields::area, {"area", 1, kOutput, "m²", "area V/h represented by the particle"}},
  };
  return table;
}

FieldCompute compute_thickness_nm(FieldId h_adv) {
  return [h_adv](const ParticleSet& p, size_t first, size_t count, double* out) {
    const double* a = p.data(h_adv) + first;
    for (size_t i = 0; i < count; ++i) out[i] = thickness_nm_of(a[i]);
  };
}

FieldCompute compute_area(FieldId half_volume, FieldId h) {
  return [half_volume, h](const ParticleSet& p, size_t first, size_t count, double* out) {
    const double* V = p.data(half_volume) + first;
    const double* hh = p.data(h) + first;
    for (size_t i = 0; i < count; ++i) out[i] = V[i] / hh[i];
  };
}

}  // namespace

FilmFields declare_film_fields(FieldRegistry& registry) {
  FilmFields fields;
  for (const Entry& e : film_field_table()) fields.*(e.member) = registry.declare(e.spec);
  for (const ComputedEntry& e : film_computed_table()) fields.*(e.member) = registry.declare_computed(e.spec);
  registry.set_compute(fields.thickness_nm, compute_thickness_nm(fields.h_adv));
  registry.set_compute(fields.area, compute_area(fields.half_volume, fields.h));
  return fields;
}

FilmFields find_film_fields(const FieldRegistry& registry) {
  FilmFields fields;
  for (const Entry& e : film_field_table()) fields.*(e.member) = registry.require(e.spec.name);
  for (const ComputedEntry& e : film_computed_table()) {
    fields.*(e.member) = registry.find_computed(e.spec.name);
    if ((fields.*(e.member)).index < 0) fail("no computed output field named '" + e.spec.name + "'");
  }
  return fields;
}

}  // namespace tfsph
