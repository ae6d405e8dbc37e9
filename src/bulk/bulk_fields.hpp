#pragma once
// The bulk species' particle fields, declared once. Vectors in world coordinates, SI units.
#include "particles/field_registry.hpp"

namespace tfsph {

struct BulkFields {
  // State (kStateField): evolves, travels, is checkpointed.
  FieldId position = -1;      // x (3) m
  FieldId velocity = -1;      // u (3) m/s
  FieldId mass = -1;          // m (1) kg, constant
  FieldId surfactant = -1;    // Γ (1), carried from the film at a transition (§7.1), not evolved yet
  FieldId thickness_nm = -1;  // film thickness the particle had as film (1) nm, carried for colour (ĥ analogue)
  // Derived, recomputed every step (kGhosted|kOutput|kMigrated, as the film's derived fields).
  FieldId density = -1;       // ρ (1) kg/m³, SPH summation
  FieldId pressure = -1;      // p (1) Pa, state equation
  FieldId normal = -1;        // Akinci colour-field normal H Σ V_j ∇W, into the fluid, |n| ~ 1 at the surface (3)
  // Scratch.
  FieldId acceleration = -1;  // a = f/m (3) m/s²
};

// Declare the bulk fields in `registry` (idempotent).
BulkFields declare_bulk_fields(FieldRegistry& registry);
// Look them up in a registry that has them (tfsph::Error naming a missing one).
BulkFields find_bulk_fields(const FieldRegistry& registry);

}  // namespace tfsph
