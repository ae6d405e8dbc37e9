#pragma once
// The film species' particle fields, declared once (film_common contract). Vectors are in world
// coordinates, SI units. V is the *half* volume and m the *half* mass (paper §6.1: h and V are
// one-sided quantities), so m = ρV and the particle stands for a patch of area V/h.
#include "particles/field_registry.hpp"

namespace tfsph {

struct FilmFields {
  // State (kStateField): evolves, travels, is checkpointed.
  FieldId position = -1;     // x (3) m
  FieldId velocity = -1;     // u (3) m/s
  FieldId half_volume = -1;  // V (1) m³, constant (§6.1)
  FieldId mass = -1;         // m (1) kg, = ρV unless a scene sets a density jump
  FieldId h_adv = -1;        // ĥ (1) m, advected half-height, eq. (12)
  FieldId surfactant = -1;   // Γ (1)
  FieldId vorticity = -1;    // ζ (1) 1/s
  FieldId normal = -1;       // n (3), state because its sign is continued from the last step
  FieldId bubble = -1;       // bubble index (1), −1 when not part of a closed bubble
  // 0 = fluid; k >= 1 = rim particle attached to solid k − 1 of FilmParams::solids (the deck
  // table `boundaries`). Rim particles never take forces and move rigidly with their solid's
  // velocity (x += v·dt, u = v). Without solids every k >= 1 is a fixed rim that never moves.
  FieldId boundary = -1;     // (1)
  // Derived, recomputed every step; ghosted because neighbours read them, migrated so frames
  // written after a step are complete (kGhosted|kOutput|kMigrated).
  FieldId h = -1;            // numerical half-height (1) m, eq. (11)
  FieldId gamma = -1;        // γ (1) N/m
  FieldId two_kappa_c = -1;  // 2κ_c (1) 1/m, eq. (21)
  FieldId kappa_h = -1;      // κ_h = ½∇²h (1) 1/m
  FieldId divergence = -1;   // ∇_s·u_s (1) 1/s
  FieldId pressure = -1;     // p (1) Pa, eq. (20)
  // Scratch, no flags.
  FieldId acceleration = -1; // a = f/m (3) m/s²
  // Output only (kOutput), computed while a frame is written: no per-particle storage.
  ComputedFieldId thickness_nm; // 2ĥ·1e9 (1) nm
  ComputedFieldId colour;       // sRGB in [0, 1] (3), from thickness_nm; its compute is attached by
                                // the scene that owns the colour settings (attach_film_colour)
  ComputedFieldId area;         // V/h (1) m²
};

// Declare the film fields in `registry` (idempotent: declaring twice returns the same ids).
FilmFields declare_film_fields(FieldRegistry& registry);

// Look the film fields up in a registry that has them (tfsph::Error naming a missing one).
FilmFields find_film_fields(const FieldRegistry& registry);

// The output field thickness_nm: the whole film thickness 2 ĥ in nanometres (also what a film
// particle that becomes a bulk particle keeps as its colour thickness).
inline double thickness_nm_of(double h_adv) { return 2.0 * h_adv * 1e9; }

}  // namespace tfsph
