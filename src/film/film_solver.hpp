#pragma once
// The film solver: Algorithm 3 of the paper as a visible list of passes (engine/step_context.hpp).
//
// Life cycle (PETSc-like):
//   FilmSolver solver(deck);                 // or FilmSolver(FilmParams)
//   solver.declare_fields(registry);         // before the film ParticleSet is made
//   ... the scene fills position, velocity, half_volume, (mass), (normal), bubble, boundary ...
//   solver.setup(context, options);          // fresh start: frames, h, ĥ, gas constants, vortices
//   or solver.load_state(context, saved);    // restart: particles come from the checkpoint
//   loop: solver.begin_step(context, t);   // optional: computes what stable_dt and advance share
//         dt = min(solver.stable_dt(context), frame remainder); solver.advance(context, dt, t, step);
//
// One step (decisions: Algorithm 1 → ĥ, Γ updates → forces → velocity → position → frames → h):
// ("b" = the boundary field, read only when solids exist; "bubble" = the bubble index.)
// begin_step runs the first pass and FilmBubbleGas on the state the step starts from (the gas
// volumes read nothing the later passes change; its mean γ does, see bubble_gas.hpp), then
// stable_dt and advance reuse them: see begin_step.
//   FilmPreliminaries  reads x u n V h (b)    writes γ, ∇_s·u_s, κ_h, 2κ_c, p     (Alg. 1)
//   FilmAdvectedHeight (local + global sum)   writes ĥ                            (Alg. 3 l. 3)
//   FilmDiffusion      reads x n V h Γ ζ (b)  writes Γ, ζ                         (Alg. 3 l. 4)
//   FilmBubbleGas      owned x n V h Γ bubble, global sums: per-bubble V_b, p_b  (§7.2)
//   FilmForces         reads x n u V h p γ ζ (b)  writes a                        (Alg. 2)
//   FilmIntegrate      (local, speed check)   writes u, x                         (Alg. 3 l. 6–7)
//   FilmFrames         reads x n              writes n                            (Alg. 3 l. 8)
//   FilmHeight         reads x n V (b)        writes h                            (Alg. 3 l. 9)
//   FilmReseed         reads x n b u m V ĥ Γ ζ bubble  adds particles at rims  (§7.3, optional)
//                      then, if any were added, FilmFrames and FilmHeight again
//
// Boundaries (§7.4; docs/architecture.md "Boundaries and reseeding"). The scene marks rim
// particles with boundary = k + 1 for solid k of params().solids (the deck table `boundaries`)
// and fills them like fluid particles (x, V, n). Rim particles take part in every neighbour sum
// but never take forces; they move rigidly with their solid (u = v_solid, x += v_solid·dt).
// With solids present: fluid velocities are corrected against the walls in FilmIntegrate
// (boundary/velocity_correction.hpp), h uses the clone-stamp compensation of Fig. 12
// (film/boundary_compensation.hpp), κ_h skips rim neighbours and the κ_h and divergence
// pressures are cut within 2Δx of a wall, and fluid particles within film.boundary.
// near_wall_distance·H of a wall take the difference-form pressure gradient (film_forces.hpp).
// Without solids (every existing deck) none of this runs: a rim (boundary != 0) is a fixed band.
// Reseeded particles get ids (1<<63) | (step<<28) | rim_id (film/reseeding.hpp), kind 10 of
// particles/particle_ids.hpp; with reseeding on, setup and restart check every rim id < 2^28.
// The compensation and the reseeding assume ONE row of rim particles, spaced about Δx, on the
// solid's centre line (the wire's axis, or on the plane): the clone stamp mirrors about that row,
// and every rim particle with a fluid neighbour may reseed. With a band of several rim rows set
// film.boundary.compensation = false (the band then fills the neighbourhoods itself) and keep
// reseeding off, or inner rows would reseed too. The solver cannot tell a band from one row
// cheaply (outer rows also have fluid within H), so the rim scenes refuse scene.rim_rows > 1 with
// walls unless both are off (scenes/rim_scenes.cpp). Reseeding needs solids, checked on reading.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/physics.hpp"
#include "engine/step_context.hpp"
#include "film/bubble_gas.hpp"
#include "film/film_fields.hpp"
#include "film/film_neighbors.hpp"
#include "film/film_params.hpp"
#include "film/time_step.hpp"

namespace tfsph {

class Deck;

// A closed bubble named by the scene: particles with bubble index b belong to bubbles[b].
struct BubbleInfo {
  std::array<double, 3> centre{0.0, 0.0, 0.0};  // a point inside, to orient the normals outward
};

struct FilmSetupOptions {
  double spacing = 0.0;                 // initial particle spacing Δx [m]; H = kernel_radius × Δx
  std::vector<BubbleInfo> bubbles;      // optional; missing centres are the particles' centroid
  std::array<double, 3> open_side{0.0, 0.0, 1.0};  // normal side of open films without normals
};

// Whole-film diagnostics, exact global reductions (the same on any rank count). Particles carry
// the half volume and half mass (§6.1); the volume, mass, energy and momentum here are those of
// the whole film (both halves).
struct FilmDiagnostics {
  double particles = 0.0;
  double film_volume = 0.0;     // 2 Σ V [m³]
  double film_mass = 0.0;       // 2 Σ m [kg]
  double kinetic_energy = 0.0;  // Σ m |u|² [J]
  double momentum[3] = {0.0, 0.0, 0.0};  // 2 Σ m u [kg·m/s]
  double area = 0.0;            // Σ V/h [m²], the centre surface
  double surfactant = 0.0;      // Σ (V/h) Γ [m²]
  // Numerical half-height [m] (mean over particles); with solids over the fluid particles only.
  double min_h = 0.0, mean_h = 0.0, max_h = 0.0;
  double max_speed = 0.0;       // [m/s]
  double reseeded_particles = 0.0;  // cumulative count of reseeded particles (§7.3)
  double reseeded_volume = 0.0;     // cumulative film volume 2ΣV they added [m³]
  std::vector<BubbleGas> bubbles;
};

class FilmSolver {
 public:
  explicit FilmSolver(const FilmParams& params);
  explicit FilmSolver(const Deck& deck);

  const FilmParams& params() const { return params_; }
  // Declare the film fields (idempotent) and remember their ids.
  const FilmFields& declare_fields(FieldRegistry& registry);
  const FilmFields& fields() const { return fields_; }

  // Fresh start (collective). Validates the scene's particles (V > 0, finite positions), sets
  // m = ρV where the scene left m = 0, adds film.initial_surfactant to Γ, computes the normals
  // (the scene's normals, when every particle has one, only fix their sign; otherwise closed
  // bubbles are oriented outward and open films towards options.open_side), h, ĥ = h where the
  // scene left ĥ = 0, seeds the vortices and fixes the gas constants.
  void setup(StepContext& context, const FilmSetupOptions& options);
  // The solver's state outside the particle fields, for checkpoints: scalars "film.spacing",
  // arrays "film.bubble_gas_constant" and "film.bubble_ambient_pressure" (one per bubble), and
  // with reseeding on "film.reseeded_particles" and "film.reseeded_volume" (cumulative), and with
  // solids "film.time" (the time of the positions, where the moving solids are).
  void save_state(PhysicsState& state) const;
  // Restart instead of setup (collective): the particles' checkpointed fields are in place; takes
  // the solver state saved by save_state, checks the rim markers against the solids (as setup
  // does) and recomputes what the first step reads that is not checkpointed (h). Continues
  // bitwise as the uninterrupted run would. With solids, "film.time" must be in the state.
  void load_state(StepContext& context, const PhysicsState& state);

  // Diagnostics as CSV columns (names with units) and the matching row; the bubble columns are
  // known only after setup() or restore(). With reseeding on, two more: reseeded_particles and
  // reseeded_volume_m3 (cumulative).
  std::vector<std::string> diagnostic_columns() const;
  std::vector<double> diagnostic_row(const FilmDiagnostics& d) const;

  // The passes of one step from `time` to `time + dt` (step number `step`); without the step
  // start (FilmPreliminaries, FilmBubbleGas) when `with_step_start` is false.
  std::vector<Pass> step_passes(double dt, double time, std::uint64_t step, bool with_step_start = true);
  void advance(StepContext& context, double dt, double time, std::uint64_t step);

  // Collective. The start of the step from `time` (Physics::begin_step; the run loop calls it
  // before stable_dt and advance): FilmPreliminaries, with the time-step stiffness in its
  // divergence/κ_h loop, and the bubble gas, both of the state the step starts from. While the
  // film's state is unchanged (StepContext::state_version) stable_dt takes the stiffness and gas
  // from here, and advance at the same `time` skips those two passes. Optional: without it, or
  // once the state has changed, stable_dt and advance compute them themselves, with the same bits.
  void begin_step(StepContext& context, double time);

  // Collective. The film's stable time step (the engine also clips to the frame remainder).
  double stable_dt(StepContext& context) { return time_step_limits(context).dt(); }
  FilmTimeStepLimits time_step_limits(StepContext& context);

  // Collective.
  FilmDiagnostics diagnostics(StepContext& context);

  // Codimension transitions (transitions/): a punctured bubble is open. Removes every bubble (no
  // gas pressure from now on, particles' bubble = −1); remembered in save_state as
  // "film.bubbles_opened", so a restart after the puncture does not expect gas constants.
  void open_bubbles(StepContext& context);
  bool bubbles_opened() const { return bubbles_opened_; }
  // Collective. Film particles were added or removed outside the step (codimension transitions):
  // recompute what the next step reads that is not state (h), as a restart does.
  void refresh_after_particles_changed(StepContext& context);

  // Per-bubble gas state (refreshed by every step, stable_dt and diagnostics).
  const std::vector<BubbleGas>& bubbles() const { return bubbles_; }
  double spacing() const { return spacing_; }
  double support_radius() const { return params_.kernel_radius * spacing_; }
  FilmNeighborRule neighbor_rule() const { return {support_radius(), params_.neighbor_normal_dot}; }

 private:
  // With `stiffness`: also this rank's laplacian_stiffness, in the fused loop when it runs.
  void run_preliminaries(StepContext& context, double time, double* stiffness = nullptr);
  Pass preliminaries_pass(double time, double* stiffness);
  Pass bubble_gas_pass();
  // begin_step's results, valid while the film's state_version is `version` (and for advance,
  // at `time`).
  struct StepStart {
    bool valid = false;
    std::uint64_t version = 0;
    double time = 0.0;
    double stiffness = 0.0;  // this rank's max_i Σ_j A_j L_ij
  };
  bool step_start_current(const StepContext& context) const;
  void run_advected_height(StepContext& context, double dt);
  void run_diffusion(StepContext& context, double dt);
  void run_bubble_gas(StepContext& context);
  void run_forces(StepContext& context, double time);
  void run_integrate(StepContext& context, double dt, double time);
  void run_reseed(StepContext& context, double time, std::uint64_t step);
  void restore(StepContext& context, double spacing, std::vector<BubbleGas> bubbles);
  // φ of the nearest solid for the owned particles at `time`, computed once per step (refresh:
  // recompute; else reuse this step's values when they are for the same particles and time).
  const std::vector<double>& wall_distances_at(StepContext& context, double time, bool refresh);
  // Empty, or why a particle's boundary marker (or a rim id, with reseeding) is invalid.
  std::string rim_marker_problem(const ParticleSet& ps) const;
  void set_rim_velocities(size_t n, const double* boundary, double* u) const;
  bool has_walls() const { return !params_.solids.empty(); }
  // Fields FilmHeight reads from neighbours (boundary too when the compensation needs it).
  std::vector<FieldId> height_reads() const;
  void run_frames(StepContext& context);
  void run_height(StepContext& context);
  void seed_vortices(StepContext& context);
  void orient_initial_normals(StepContext& context, const FilmSetupOptions& options);
  std::vector<std::array<double, 3>> bubble_centroids(StepContext& context);

  FilmParams params_;
  FilmFields fields_;
  bool fields_declared_ = false;
  double spacing_ = 0.0;
  std::vector<BubbleGas> bubbles_;
  double reseeded_particles_ = 0.0, reseeded_volume_ = 0.0;  // cumulative, checkpointed
  double time_ = 0.0;  // time of the current positions (moving solids); checkpointed with walls
  std::vector<double> wall_phi_;  // wall_distances_at's cache (owned particles)
  double wall_phi_time_ = 0.0;
  bool wall_phi_valid_ = false;
  bool bubbles_opened_ = false;
  // Bubbles with diagnostics columns: those of the set-up, kept after a puncture (their values
  // NaN) and checkpointed, so a restart appends to the same columns.
  size_t bubble_columns_ = 0;
  StepStart step_start_;
};

// The bubbles with diagnostics columns after a restart: the checkpoint's film.bubble_columns
// (checked: a whole number from bubbles_held to 1e6), or for a checkpoint written before that key,
// bubbles_held, or 1 after a puncture of a closed bubble (the columns its run wrote).
size_t bubble_columns_from_checkpoint(const PhysicsState& state, bool bubbles_opened, bool closed_bubble,
                                      size_t bubbles_held);

}  // namespace tfsph
