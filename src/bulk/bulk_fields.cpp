#include "bulk/bulk_fields.hpp"

#include <vector>

namespace tfsph {

namespace {

constexpr unsigned kDerived = kGhosted | kOutput | kMigrated;

struct Entry {
  FieldId BulkFields::*member;
  FieldSpec spec;
};

const std::vector<Entry>& bulk_field_table() {
  static const std::vector<Entry> table = {
      {&BulkFields::position, {"position", 3, kStateField, "m", "particle position"}},
      {&BulkFields::velocity, {"velocity", 3, kStateField, "m/s", "particle velocity"}},
      {&BulkFields::mass, {"mass", 1, kStateField, "kg", "particle mass, constant"}},
      {&BulkFields::surfactant, {"surfactant", 1, kStateField, "1", "surfactant concentration carried from the film"}},
      {&BulkFields::thickness_nm, {"thickness_nm", 1, kStateField, "nm", "film thickness carried from the film, for colour"}},
      {&BulkFields::density, {"density", 1, kDerived, "kg/m³", "SPH density (summation)"}},
      {&BulkFields::pressure, {"pressure", 1, kDerived, "Pa", "pressure from the state equation"}},
      {&BulkFields::normal, {"normal", 3, kDerived, "1", "Akinci colour-field normal, pointing into the fluid, about 1 long at the surface"}},
      {&BulkFields::acceleration, {"acceleration", 3, 0u, "m/s²", "acceleration f/m of the current step"}},
  };
  return table;
}

}  // namespace

BulkFields declare_bulk_fields(FieldRegistry& registry) {
  BulkFields fields;
  for (const Entry& e : bulk_field_table()) fields.*(e.member) = registry.declare(e.spec);
  return fields;
}

BulkFields find_bulk_fields(const FieldRegistry& registry) {
  BulkFields fields;
  for (const Entry& e : bulk_field_table()) fields.*(e.member) = registry.require(e.spec.name);
  return fields;
}

}  // namespace tfsph
