#pragma once
// Codimension transitions between the film (codimension 1) and the bulk (codimension 0), §7.1.
//
// Film → bulk: an owned, non-rim film particle i goes to the bulk solver when |2κ_c,i| > κ0
// (transitions.curvature_threshold; the paper's κ_c > κ0, taken on |2κ_c| so a sharp fold of
// either sign counts) or when it has fewer than transitions.min_neighbors film neighbours
// (film/film_neighbors.hpp rule) within the support H, or, when transitions.max_half_thickness
// > 0, when its half-thickness h exceeds it (the authors' dripping mode: gravity drains the film
// into a thick pendant drop at the bottom, which leaves as bulk), or, when
// transitions.max_thickness_ratio r > 0 (r must be > 1), when h > r h̄ with h̄ the mean h of the
// film's free particles (boundary == 0; exact global sum): the thickened rim of a retracting hole (bubble rupture), whose film thickens as a
// whole as it contracts, so an absolute limit would take all of it at once. The bulk particle keeps the id, x and u,
// takes the whole mass 2m (film particles carry the half mass), the surfactant amount (V/h)Γ [m²]
// and thickness_nm = 2ĥ·1e9 (for colour).
// Bulk → film: an owned bulk particle b whose nearest film particle s (ties: lower id) within
// transitions.merge_radius bulk spacings has |(x_b − x_s)·n_s| < transitions.merge_distance bulk
// spacings, and approaches it ((u_b − u_s)·n_s has the sign opposite to (x_b − x_s)·n_s, or the
// offset is zero), becomes a film particle: id, x, u, m = m_b/2, V = m/ρ_film, n = n_s, bubble of
// s, boundary 0, ζ = 0, ĥ = thickness_nm/2e9 (s's ĥ when 0), Γ = amount/(V/h_s) (the area the new
// particle covers at s's height, so the amount is kept: the new particle's h is h_s until the
// height pass after the transfer recomputes it). The "approaching" test keeps a particle that has
// just left the film from being merged back in the next step.
//
// Edge erosion (transitions.edge_erosion_speed v_e > 0; a tfsph addition, docs/validation/rupture.md):
// an owned non-rim film particle with edge weight w_i > 0 (the free-edge detector of
// film/edge_tension.hpp: offset e_i, w = edge_weight(e_i) = clamp((e/e_edge − t)/(1 − t), 0, 1),
// t = film.edge_threshold) goes to the bulk with probability 1 − exp(−w_i v_e Δt/ℓ_i), ℓ_i =
// √(V_i/h_i) its width, particle by particle at random times: the edge frays, and the film it
// leaves behind is bulk (the paper's Fig. 5, where the film near the hole turns into 3D particles
// that the bulk solver draws into filaments). v_e is a rate scale (an exposed edge particle
// leaves at the rate w v_e/ℓ), not the front speed: the particle behind a departed one has w ≈ 0
// until its neighbourhood empties, so a straight edge's front moves slower, measured on a static
// strip with the offsets recomputed every step 0.8–0.9 v_e (square and hexagonal lattices, v_e Δt/ℓ
// = 0.05; 0.65–0.75 v_e at 0.5; test EdgeErosionFrontSpeedOnAStrip), and about 0.5 v_e on the
// deck's lumpy, retracting edge (docs/validation/rupture.md). The draw is CounterRandom(run.seed)
// keyed (id, step, kTransition), so the same on any rank count. v_e > 0 needs film_to_bulk.
//
// Perforation (transitions.perforation.*; a tfsph addition, docs/validation/rupture.md): from
// the step that reaches perforation.time on, sites nucleate on the film as a Poisson process of `rate` per unit area and
// time (mark_perforation_sites), with perforation.front_speed v_f > 0 only within v_f (t − time) of the
// puncture's centre; every rank gathers all sites (MPI_Allgatherv) and sends its
// free film particles within `radius` of one to the bulk. The hole's edge then retracts like the
// puncture's, and where the rims of neighbouring holes meet they leave ligaments: the
// fragmentation of a perforated sheet.
//
// Both directions keep mass and momentum exactly: 2m and m_b/2 are exact in binary floating point.
// Decisions are gather-only functions of the state (neighbour lists in ascending id), so the set
// of transfers does not depend on the rank count. Where it runs in the step: docs/architecture.md.
#include <array>
#include <cstdint>
#include <vector>

#include "bulk/bulk_solver.hpp"
#include "core/random.hpp"
#include "engine/step_context.hpp"
#include "film/film_solver.hpp"

namespace tfsph {

class Deck;

struct Puncture {
  double time = -1.0;                       // s; < 0: none
  std::array<double, 3> center{0.0, 0.0, 0.0};  // m
  double radius = 0.0;                      // m: film particles within it go to the bulk
  double speed = 0.0;                       // m/s: inward push, along −n, tapering to 0 at 2 × radius
};

// Hole nucleation (a tfsph addition): sites drawn at `rate` per unit film area and time; the free
// film particles within `radius` of a site go to the bulk.
struct Perforation {
  double rate = 0.0;    // 1/(m²·s); 0: off
  double radius = 0.0;  // m
  double time = 0.0;    // s: nucleation from this time on
  double front_speed = 0.0;  // m/s: > 0, only within front_speed (t − time) of the puncture centre
};

struct TransitionParams {
  bool film_to_bulk = true;
  bool bulk_to_film = true;
  double curvature_threshold = 0.0;  // κ0 [1/m]; 0 switches the curvature criterion off
  int min_neighbors = 2;             // film neighbours within H; fewer → bulk
  double max_half_thickness = 0.0;   // [m]; h above it → bulk (the authors' dripping mode); 0: off
  double max_thickness_ratio = 0.0;  // h above this × the film's mean h → bulk (a thickened rim); 0: off
  double edge_erosion_speed = 0.0;   // v_e [m/s]: free-edge particles leave at rate w v_e/ℓ; 0: off
  double edge_threshold = 0.5;       // t of the edge weight (film.edge_threshold), dimensionless
  std::uint64_t seed = 0;            // run.seed (the erosion's random draws)
  double merge_radius = 2.0;         // bulk spacings
  double merge_distance = 0.5;       // bulk spacings
  Puncture puncture;
  Perforation perforation;
};

TransitionParams transition_params_from_deck(const Deck& deck);

// --- plain functions --------------------------------------------------------------------------

// The relative thickness limit r·h_total/count (r = transitions.max_thickness_ratio, h_total and
// count the global sum of h and number of free film particles); +inf when r = 0 or the film is empty.
double relative_thickness_limit(double ratio, double h_total, double count);

// out[i] = 1 when owned film particle i meets the film → bulk criteria (rim particles never do).
// h/max_half_thickness: optional thickness criterion h_i > max_half_thickness (off when 0 or null).
void mark_film_to_bulk(size_t n_owned, const double* x, const double* normal, const double* two_kappa_c,
                       const double* boundary, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double curvature_threshold, int min_neighbors, std::vector<char>& out,
                       const double* h = nullptr, double max_half_thickness = 0.0);

// The edge-erosion draw: out[i] = 1 when u_i < 1 − exp(−w_i v_e Δt/ℓ_i), ℓ_i = √(V_i/h_i), w_i =
// edge_weight(offset[i]), u_i = random.uniform(ids[i], step, kTransition); rim particles
// (boundary != 0) and w_i = 0 never. Leaves out[i] as it is otherwise (it adds to other criteria).
void mark_edge_erosion(size_t n_owned, const std::uint64_t* ids, const double* offset, const double* half_volume,
                       const double* h, const double* boundary, double straight_edge_offset, double threshold,
                       double speed, double dt, std::uint64_t step, const CounterRandom& random,
                       std::vector<char>& out);

// The perforation draw: site[i] = 1 when u_i < 1 − exp(−rate A_i Δt), A_i = V_i/h_i the film area
// of particle i, u_i = random.uniform(ids[i], step, kTransition, 1) (draw 1: independent of the
// erosion's draw 0); rim particles never. A Poisson process of `rate` sites per unit area and time.
// front_radius >= 0: only particles within it of front_centre draw (the spreading front); < 0: all.
void mark_perforation_sites(size_t n_owned, const std::uint64_t* ids, const double* x, const double* half_volume,
                            const double* h, const double* boundary, double rate, double dt, std::uint64_t step,
                            const CounterRandom& random, const std::array<double, 3>& front_centre,
                            double front_radius, std::vector<char>& site);

// out[i] = 1 for every owned free film particle within `radius` of one of the sites (xyz triples);
// others are left as they are.
void mark_within_sites(size_t n_owned, const double* x, const double* boundary, const std::vector<double>& sites,
                       double radius, std::vector<char>& out);

// target[b] = local film index of the nearest film particle s (ties: lower id) in cross[b] that
// passes the merge test of bulk particle b, or −1. cross: bulk → film candidates within the merge
// radius (neighbors/cross_neighbors.hpp).
void find_merge_targets(size_t n_bulk, const double* xb, const double* ub, const double* xf, const double* nf,
                        const double* uf, const std::uint64_t* film_ids, const NeighborList& cross,
                        double merge_radius, double merge_distance, std::vector<long>& target);

// Film particles within `radius` of `center` (owned, non-rim); the others within 2 radius get a
// push of speed·(1 − d/(2 radius)) along −n.
void puncture_film(size_t n_owned, const double* x, const double* normal, const double* boundary, const Puncture& p,
                   double* velocity, std::vector<char>& out);

// --- driver ----------------------------------------------------------------------------------

struct TransitionCounts {
  std::uint64_t film_to_bulk = 0, bulk_to_film = 0;  // global, this call
  std::uint64_t perforated = 0;  // of film_to_bulk, those in a perforation hole (global)
};

// Whole-system totals (exact sums): film (both halves) + bulk.
struct CoupledTotals {
  double mass = 0.0;                    // kg
  double momentum[3] = {0.0, 0.0, 0.0};  // kg·m/s
  double film_surfactant = 0.0;         // Σ_film (V/h) Γ [m²]
  double bulk_surfactant = 0.0;         // Σ_bulk amount [m²]
};
CoupledTotals coupled_totals(StepContext& context, const FilmSolver& film, const BulkSolver& bulk);

// Collective. Runs the transitions once (and the puncture when `puncture_now`; the perforation
// when its rate is > 0 and time + dt >= perforation.time, `time` being the step's start). When any particle
// moved, both species are rebuilt (particles_changed) and the derived fields recomputed: the film's
// h (FilmSolver::restore) and the bulk's ρ, p, n (BulkSolver::restore). `before`/`after`, when
// not null, receive the totals just before and just after the move (h of the transfer time), for the
// conservation diagnostics. `dt` and `step` are the step's (the edge erosion's rate and random
// key; a positive edge_erosion_speed with dt <= 0 is an error).
TransitionCounts run_transitions(StepContext& context, FilmSolver& film, BulkSolver& bulk, const TransitionParams& params,
                                 double skin_fraction, bool puncture_now, CoupledTotals* before, CoupledTotals* after,
                                 double dt, std::uint64_t step, double time);

}  // namespace tfsph
