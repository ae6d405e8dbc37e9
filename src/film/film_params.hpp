#pragma once
// Physical parameters of the film solver, SI units (decisions.md item 1). Filled from the deck
// by film_params_from_deck, or directly by tests. The only dimensionless knobs are α_h, α_k,
// α_d, the kernel radius, the neighbour normal rule, the vorticity coefficient and the CFL number.
#include <array>
#include <cstdint>
#include <vector>

#include "boundary/implicit_solid.hpp"

namespace tfsph {

class Deck;

// A push applied to particles inside a sphere during [start, end) (deck table film.impulses).
struct FilmImpulse {
  std::array<double, 3> center{0.0, 0.0, 0.0};     // m
  double radius = 0.0;                              // m
  std::array<double, 3> direction{0.0, 0.0, 0.0};  // zero: along the inward normal −n_i
  double acceleration = 0.0;                        // m/s²
  double start = 0.0, end = 0.0;                    // s
};

// Solid walls and rims (§7.4), deck keys film.boundary.*. Active only when `solids` is not empty.
struct FilmBoundarySettings {
  bool velocity_correction = true;   // boundary/velocity_correction.hpp
  double wall_margin = 0.5;          // in spacings Δx: the correction keeps fluid at φ >= margin·Δx
  bool compensation = true;          // clone-stamp compensation of h (Fig. 12), film/boundary_compensation.hpp
  bool near_wall_difference = true;  // difference-form pressure gradient near walls (else symmetric)
  double near_wall_distance = 1.0;   // in support radii H: "near a wall" means φ < this × H
};

// Reseeding at rims (§7.3), deck keys film.reseeding.*; film/reseeding.hpp.
struct FilmReseedSettings {
  bool enabled = false;
  double threshold = 1.5;     // gap in spacings Δx above which a rim particle reseeds
  double probability = 1.0;   // chance per rim particle and reseeding step
  double perturbation = 0.3;  // tangential offset of the new particle, in spacings Δx
  double interval = 1e-3;     // s between reseeding steps; 0 = every step
};

struct FilmParams {
  double density = 1000.0;              // ρ [kg/m³]
  double viscosity = 1e-3;              // μ [Pa·s]
  double gamma0 = 0.072;                // γ0 [N/m]
  double gamma_a = 0.070;               // γa [N/m], γ = γ0 − γa Γ
  double surfactant_diffusivity = 0.0;  // α_c [m²/s], eq. (9)
  double initial_surfactant = 0.0;      // Γ added to every particle at setup
  double rest_half_thickness = 250e-9;  // h0 [m]
  double alpha_h = 1.0, alpha_k = 1.0, alpha_d = 1.0;  // eq. (20), dimensionless
  // Keep the "−1" of eq. (20)'s height term. false (the default, chosen by the jittered flat-film
  // validation, tests/film/test_film_validation.cpp) leaves a background pressure α_h ρc² that
  // keeps the particles evenly spread; see pressure.hpp.
  bool height_pressure_offset = false;
  double kernel_radius = 4.0;           // support H in particle spacings
  double neighbor_normal_dot = 0.2;     // film neighbours need n_i·n_j >= this
  bool tangential_terms = true;         // false: normal forces only (capillary-wave validation)
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  // m/s²
  double normal_damping = 0.0;          // c [1/s], air drag on the normal motion (normal_damping.hpp)
  bool closed_bubble = false;           // add the enclosed gas pressure (§7.2)
  double ambient_pressure = 0.0;        // p_a [Pa]; 0 means 10× each bubble's Laplace jump
  // Relaxation rate r of ĥ towards h (the authors' blend_h as a rate, advected_height.hpp); 0 = off.
  double advected_height_blend_rate = 0.0;  // [1/s]
  double vorticity_confinement = 0.0;   // c_ζ (dimensionless), §6.4
  double vorticity_diffusivity = 0.0;   // [m²/s]
  long long vortex_count = 0;           // vortices seeded at setup
  double vortex_strength = 0.0;         // [1/s]
  double vortex_radius = 0.0;           // [m]
  double periodic_amplitude = 0.0;      // β [m/s²], §9
  double periodic_period = 1.0;         // T [s]
  std::vector<FilmImpulse> impulses;
  // Free-edge tension 2γ per unit length (not in the paper; film/edge_tension.hpp): on for films
  // that tear (bubble rupture), weighted by the neighbourhood offset (edge_threshold).
  bool edge_tension = false;
  double edge_threshold = 0.5;          // dimensionless, in [0, 1]
  double cfl = 0.1;                     // C of the time-step rule
  double max_speed = 100.0;             // [m/s], faster particles stop the run
  std::uint64_t seed = 1;               // counter-based random numbers
  // Solids of the deck table `boundaries`; rim particles with boundary = k + 1 belong to solids[k].
  std::vector<ImplicitSolid> solids;
  FilmBoundarySettings boundary;
  FilmReseedSettings reseeding;

  // ρc² with the capillary speed scale c² = γ0/(ρ h0): the unit of the height pressure (Pa).
  double height_pressure_scale() const { return gamma0 / rest_half_thickness; }
};

// Read the film.* keys (and run.cfl, run.max_speed, run.seed) of a validated deck.
FilmParams film_params_from_deck(const Deck& deck);

// Check ranges and consistency; throws tfsph::Error naming the offending parameter.
void validate_film_params(const FilmParams& params);

}  // namespace tfsph
