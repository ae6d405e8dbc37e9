#include "film/film_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "boundary/velocity_correction.hpp"
#include "config/deck.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/random.hpp"
#include "film/advected_height.hpp"
#include "film/boundary_compensation.hpp"
#include "film/curvature.hpp"
#include "film/edge_tension.hpp"
#include "film/film_forces.hpp"
#include "film/film_operators.hpp"
#include "film/height.hpp"
#include "film/normal_damping.hpp"
#include "film/normals.hpp"
#include "film/pressure.hpp"
#include "film/reseeding.hpp"
#include "film/transport.hpp"
#include "geometry/vec3.hpp"
#include "particles/particle_ids.hpp"

namespace tfsph {

namespace {

constexpr Species kFilm = Species::kFilm;

std::string particle_name(const ParticleSet& ps, size_t i) { return "film particle id " + std::to_string(ps.ids()[i]); }

}  // namespace

FilmSolver::FilmSolver(const FilmParams& params) : params_(params) { validate_film_params(params_); }

FilmSolver::FilmSolver(const Deck& deck) : params_(film_params_from_deck(deck)) {}

const FilmFields& FilmSolver::declare_fields(FieldRegistry& registry) {
  fields_ = declare_film_fields(registry);
  fields_declared_ = true;
  return fields_;
}

void FilmSolver::restore(StepContext& context, double spacing, std::vector<BubbleGas> bubbles) {
  if (!fields_declared_) throw std::logic_error("FilmSolver::restore before declare_fields");
  if (!(spacing > 0.0 && std::isfinite(spacing))) fail("film restart: the particle spacing must be > 0");
  if (params_.closed_bubble && bubbles.empty() && !bubbles_opened_)
    fail("film restart: film.closed_bubble is true but the checkpoint holds no bubble gas state");
  spacing_ = spacing;
  bubbles_ = std::move(bubbles);
  check_collective(context.comm(), rim_marker_problem(context.particles(kFilm)));
  run_pass(context, Pass{"FilmHeight", kFilm, height_reads(), {fields_.h}, [this](StepContext& c) { run_height(c); }});
}

void FilmSolver::refresh_after_particles_changed(StepContext& context) {
  wall_phi_valid_ = false;
  restore(context, spacing_, bubbles_);
}

void FilmSolver::save_state(PhysicsState& state) const {
  state.scalars["film.spacing"] = spacing_;
  if (bubbles_opened_) state.scalars["film.bubbles_opened"] = 1.0;
  state.scalars["film.bubble_columns"] = static_cast<double>(bubble_columns_);
  std::vector<double> constants, ambient;
  for (const BubbleGas& b : bubbles_) {
    constants.push_back(b.gas_constant);
    ambient.push_back(b.ambient_pressure);
  }
  state.arrays["film.bubble_gas_constant"] = constants;
  state.arrays["film.bubble_ambient_pressure"] = ambient;
  if (has_walls()) state.scalars["film.time"] = time_;
  if (params_.reseeding.enabled) {
    state.scalars["film.reseeded_particles"] = reseeded_particles_;
    state.scalars["film.reseeded_volume"] = reseeded_volume_;
  }
}

void FilmSolver::load_state(StepContext& context, const PhysicsState& state) {
  auto spacing = state.scalars.find("film.spacing");
  if (spacing == state.scalars.end()) fail("film restart: the checkpoint has no 'film.spacing'");
  if (auto opened = state.scalars.find("film.bubbles_opened"); opened != state.scalars.end())
    bubbles_opened_ = opened->second != 0.0;
  std::vector<BubbleGas> bubbles;
  auto constants = state.arrays.find("film.bubble_gas_constant");
  auto ambient = state.arrays.find("film.bubble_ambient_pressure");
  if (constants != state.arrays.end() && ambient != state.arrays.end()) {
    if (constants->second.size() != ambient->second.size())
      fail("film restart: the checkpoint's bubble gas arrays differ in length");
    bubbles.resize(constants->second.size());
    for (size_t b = 0; b < bubbles.size(); ++b) {
      bubbles[b].gas_constant = constants->second[b];
      bubbles[b].ambient_pressure = ambient->second[b];
    }
  }
  bubble_columns_ = bubble_columns_from_checkpoint(state, bubbles_opened_, params_.closed_bubble, bubbles.size());
  auto reseeded = state.scalars.find("film.reseeded_particles");
  auto reseeded_volume = state.scalars.find("film.reseeded_volume");
  reseeded_particles_ = reseeded != state.scalars.end() ? reseeded->second : 0.0;
  auto saved_time = state.scalars.find("film.time");
  if (has_walls() && saved_time == state.scalars.end())
    fail("film restart: the deck has 'boundaries' but the checkpoint has no 'film.time' (the time of the solids' "
         "positions); it was written by a run without solids");
  time_ = saved_time != state.scalars.end() ? saved_time->second : 0.0;
  reseeded_volume_ = reseeded_volume != state.scalars.end() ? reseeded_volume->second : 0.0;
  restore(context, spacing->second, std::move(bubbles));
}

size_t bubble_columns_from_checkpoint(const PhysicsState& state, bool bubbles_opened, bool closed_bubble,
                                      size_t bubbles_held) {
  auto saved = state.scalars.find("film.bubble_columns");
  // A checkpoint from before film.bubble_columns: the bubbles it holds, or after a puncture the
  // one bubble every closed-bubble scene names (coupled_scene.cpp, film_scene.cpp).
  if (saved == state.scalars.end()) return bubbles_opened && closed_bubble ? 1 : bubbles_held;
  const double columns = saved->second;
  if (!(std::isfinite(columns) && columns == std::floor(columns) && columns >= static_cast<double>(bubbles_held) &&
        columns <= 1e6))
    fail("film restart: the checkpoint's film.bubble_columns is " + std::to_string(columns) +
         "; expected a whole number from the " + std::to_string(bubbles_held) + " bubbles it holds to 1e6");
  return static_cast<size_t>(columns);
}

std::vector<std::string> FilmSolver::diagnostic_columns() const {
  // Particle counts per species are the run loop's columns.
  std::vector<std::string> columns = {"film_volume_m3",   "film_mass_kg",     "kinetic_energy_J",
                                      "momentum_x_kg_m_s", "momentum_y_kg_m_s", "momentum_z_kg_m_s", "film_area_m2",
                                      "surfactant_m2",    "h_min_m",          "h_mean_m",         "h_max_m",
                                      "max_speed_m_s"};
  if (params_.reseeding.enabled) {
    columns.push_back("reseeded_particles");
    columns.push_back("reseeded_volume_m3");
  }
  for (size_t b = 0; b < bubble_columns_; ++b) {
    columns.push_back("bubble" + std::to_string(b) + "_volume_m3");
    columns.push_back("bubble" + std::to_string(b) + "_pressure_Pa");
  }
  return columns;
}

std::vector<double> FilmSolver::diagnostic_row(const FilmDiagnostics& d) const {
  std::vector<double> row = {d.film_volume,  d.film_mass, d.kinetic_energy, d.momentum[0],
                             d.momentum[1], d.momentum[2],  d.area,      d.surfactant,     d.min_h,
                             d.mean_h,      d.max_h,        d.max_speed};
  if (params_.reseeding.enabled) {
    row.push_back(d.reseeded_particles);
    row.push_back(d.reseeded_volume);
  }
  for (const BubbleGas& b : d.bubbles) {
    row.push_back(b.volume);
    row.push_back(b.pressure);
  }
  // After a puncture the bubbles are gone but their columns stay.
  for (size_t b = d.bubbles.size(); b < bubble_columns_; ++b) {
    row.push_back(std::numeric_limits<double>::quiet_NaN());
    row.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  return row;
}

// ---------------------------------------------------------------------------------------------
// Setup

std::vector<std::array<double, 3>> FilmSolver::bubble_centroids(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  std::vector<ExactAccumulator> sums(kCentroidSums * bubbles_.size());
  add_bubble_centroid_sums(ps.n_owned(), ps.data(fields_.position), ps.data(fields_.bubble), bubbles_.size(), sums);
  context.sum(sums);
  set_bubble_centroids(sums, bubbles_);
  std::vector<std::array<double, 3>> centres(bubbles_.size());
  for (size_t b = 0; b < bubbles_.size(); ++b)
    centres[b] = {bubbles_[b].centroid[0], bubbles_[b].centroid[1], bubbles_[b].centroid[2]};
  return centres;
}

void FilmSolver::orient_initial_normals(StepContext& context, const FilmSetupOptions& options) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  double* normal = ps.data(fields_.normal);
  bool local_missing = false;
  for (size_t i = 0; i < n; ++i) {
    const double len = vec3::norm(&normal[3 * i]);
    if (!(len > 0.0) || !std::isfinite(len)) local_missing = true;
  }
  const bool missing = context.max(local_missing ? 1.0 : 0.0) > 0.0;
  if (!missing) {
    for (size_t i = 0; i < n; ++i) vec3::normalize(&normal[3 * i]);
  } else {
    // No previous normals (normals.hpp): fit planes without the orientation rule, then orient.
    for (size_t i = 0; i < 3 * n; ++i) normal[i] = 0.0;
    const FieldId frame_reads[] = {fields_.position, fields_.normal};
    context.mark_written(kFilm, std::span<const FieldId>(&fields_.normal, 1));
    context.update_ghosts(kFilm, frame_reads);
    const FilmNeighborRule any_orientation{support_radius(), -1.0};
    compute_normals(n, ps.data(fields_.position), context.neighbors(kFilm), any_orientation, normal);
    std::vector<std::array<double, 3>> centres = bubble_centroids(context);
    for (size_t b = 0; b < options.bubbles.size() && b < centres.size(); ++b) centres[b] = options.bubbles[b].centre;
    const double* x = ps.data(fields_.position);
    const double* bubble = ps.data(fields_.bubble);
    for (size_t i = 0; i < n; ++i) {
      const long b = bubble_of(bubble, i);
      if (b >= 0 && static_cast<size_t>(b) < centres.size())
        orient_outward(1, &x[3 * i], centres[static_cast<size_t>(b)].data(), &normal[3 * i]);
      else
        orient_along(1, options.open_side.data(), &normal[3 * i]);
    }
  }
  context.mark_written(kFilm, std::span<const FieldId>(&fields_.normal, 1));
}

void FilmSolver::setup(StepContext& context, const FilmSetupOptions& options) {
  if (!fields_declared_) throw std::logic_error("FilmSolver::setup before declare_fields");
  if (!(options.spacing > 0.0 && std::isfinite(options.spacing)))
    fail("film setup: the particle spacing must be > 0 (got " + std::to_string(options.spacing) + " m)");
  spacing_ = options.spacing;
  time_ = 0.0;
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();

  std::string problem;
  {
    const double* x = ps.data(fields_.position);
    const double* V = ps.data(fields_.half_volume);
    double* m = ps.data(fields_.mass);
    double* surfactant = ps.data(fields_.surfactant);
    for (size_t i = 0; i < n && problem.empty(); ++i) {
      if (!(std::isfinite(x[3 * i]) && std::isfinite(x[3 * i + 1]) && std::isfinite(x[3 * i + 2])))
        problem = particle_name(ps, i) + " has a non-finite position";
      else if (!(V[i] > 0.0 && std::isfinite(V[i])))
        problem = particle_name(ps, i) + " has half_volume " + std::to_string(V[i]) + " m³; it must be > 0";
      else if (m[i] == 0.0)
        m[i] = params_.density * V[i];
      else if (!(m[i] > 0.0 && std::isfinite(m[i])))
        problem = particle_name(ps, i) + " has mass " + std::to_string(m[i]) + " kg; it must be > 0";
      surfactant[i] += params_.initial_surfactant;
    }
    // A fresh film's ids are of the "initial film" kind (particles/particle_ids.hpp), so they
    // cannot meet the ids of bulk or reseeded particles.
    for (size_t i = 0; i < n && problem.empty(); ++i)
      if (particle_ids::kind_of(ps.ids()[i]) != particle_ids::kInitialFilmKind)
        problem = particle_name(ps, i) + ": a scene's film ids must be < 2^62 (bits 63..62 are the id kind)";
    if (problem.empty()) problem = rim_marker_problem(ps);
  }
  check_collective(context.comm(), problem);

  bubbles_.clear();
  if (params_.closed_bubble) {
    const double* bubble = ps.data(fields_.bubble);
    double local_max = -1.0;
    for (size_t i = 0; i < n; ++i) local_max = std::max(local_max, bubble[i]);
    const double count = context.max(local_max) + 1.0;
    if (!(count >= 1.0))
      fail("film.closed_bubble is true but no film particle belongs to a bubble (field 'bubble' >= 0)");
    if (count > 1e6) fail("film setup: bubble index " + std::to_string(count - 1) + " is implausibly large");
    bubbles_.resize(static_cast<size_t>(count));
  }
  bubble_columns_ = bubbles_.size();

  if (has_walls()) {
    // Rim particles move with their solid from the first step on (the divergence reads u).
    set_rim_velocities(n, ps.data(fields_.boundary), ps.data(fields_.velocity));
    context.mark_written(kFilm, std::span<const FieldId>(&fields_.velocity, 1));
  }
  orient_initial_normals(context, options);
  const FieldId frame_reads[] = {fields_.position, fields_.normal};
  run_pass(context, Pass{"FilmFrames", kFilm, {frame_reads[0], frame_reads[1]}, {fields_.normal},
                         [this](StepContext& c) { run_frames(c); }});
  run_pass(context, Pass{"FilmHeight", kFilm, height_reads(), {fields_.h}, [this](StepContext& c) { run_height(c); }});
  {
    const double* h = ps.data(fields_.h);
    double* h_adv = ps.data(fields_.h_adv);
    for (size_t i = 0; i < n; ++i)
      if (h_adv[i] == 0.0) h_adv[i] = h[i];
    compute_surface_tension(n, ps.data(fields_.surfactant), params_.gamma0, params_.gamma_a, ps.data(fields_.gamma));
    const FieldId written[] = {fields_.h_adv, fields_.gamma};
    context.mark_written(kFilm, written);
  }
  seed_vortices(context);
  if (!bubbles_.empty()) {
    run_bubble_gas(context);
    initialise_bubble_gas(params_.ambient_pressure, bubbles_);
  }
}

void FilmSolver::seed_vortices(StepContext& context) {
  if (params_.vortex_count <= 0 || params_.vortex_strength == 0.0) return;
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  ExactAccumulator total;
  total.add(static_cast<double>(n));
  context.sum(std::span<ExactAccumulator>(&total, 1));
  const double n_global = total.value();
  if (!(n_global > 0.0)) return;

  // Centres: a particle id drawn uniformly in [0, N), looked up on its owner. A draw that names
  // no particle (ids need not be contiguous) is redrawn with the next draw number.
  const CounterRandom random(params_.seed);
  const size_t count = static_cast<size_t>(params_.vortex_count);
  std::vector<std::array<double, 3>> centre(count);
  std::vector<bool> found(count, false);
  const double* x = ps.data(fields_.position);
  std::unordered_map<std::uint64_t, size_t> index_of;
  index_of.reserve(n);
  for (size_t i = 0; i < n; ++i) index_of.emplace(ps.ids()[i], i);
  constexpr std::uint32_t kTries = 32;
  for (std::uint32_t attempt = 0; attempt < kTries; ++attempt) {
    std::vector<ExactAccumulator> sums(4 * count);
    for (size_t k = 0; k < count; ++k) {
      if (found[k]) continue;
      const double u = random.uniform(k, 0, RandomStream::kVortexSeeding, 2 + attempt);
      const auto target = static_cast<std::uint64_t>(std::floor(u * n_global));
      const auto it = index_of.find(target);
      if (it == index_of.end()) continue;
      sums[4 * k].add(1.0);
      for (int c = 0; c < 3; ++c) sums[4 * k + 1 + c].add(x[3 * it->second + c]);
    }
    context.sum(sums);
    bool all = true;
    for (size_t k = 0; k < count; ++k) {
      if (found[k]) continue;
      const double hits = sums[4 * k].value();
      if (hits > 0.0) {
        found[k] = true;
        for (int c = 0; c < 3; ++c) centre[k][static_cast<size_t>(c)] = sums[4 * k + 1 + c].value() / hits;
      } else {
        all = false;
      }
    }
    if (all) break;
  }
  const size_t missing = static_cast<size_t>(std::count(found.begin(), found.end(), false));
  if (missing > 0)
    Log::info("film: " + std::to_string(missing) + " of " + std::to_string(count) +
              " vortices skipped: their random ids in [0, N) name no particle (ids are sparse)");
  double* zeta = ps.data(fields_.vorticity);
  for (size_t k = 0; k < count; ++k) {
    if (!found[k]) continue;
    const double strength = params_.vortex_strength * (2.0 * random.uniform(k, 0, RandomStream::kVortexSeeding, 1) - 1.0);
    for (size_t i = 0; i < n; ++i) {
      double d[3];
      vec3::sub(&x[3 * i], centre[k].data(), d);
      zeta[i] += strength * vortex_profile(vec3::norm(d), params_.vortex_radius);
    }
  }
  context.mark_written(kFilm, std::span<const FieldId>(&fields_.vorticity, 1));
}

// ---------------------------------------------------------------------------------------------
// The step

Pass FilmSolver::preliminaries_pass(double time, double* stiffness) {
  const FilmFields& f = fields_;
  std::vector<FieldId> reads = {f.position, f.velocity, f.normal, f.half_volume, f.h};
  if (has_walls()) reads.push_back(f.boundary);  // rim neighbours in ∇_s·u, κ_h, κ_c
  return {"FilmPreliminaries", kFilm, reads, {f.gamma, f.divergence, f.kappa_h, f.two_kappa_c, f.pressure},
          [this, time, stiffness](StepContext& c) { run_preliminaries(c, time, stiffness); }};
}

Pass FilmSolver::bubble_gas_pass() {
  return {"FilmBubbleGas", kFilm, {}, {}, [this](StepContext& c) { run_bubble_gas(c); }};
}

std::vector<Pass> FilmSolver::step_passes(double dt, double time, std::uint64_t step, bool with_step_start) {
  const FilmFields& f = fields_;
  std::vector<Pass> passes;
  if (with_step_start) passes.push_back(preliminaries_pass(time, nullptr));
  passes.push_back({"FilmAdvectedHeight", kFilm, {}, {f.h_adv}, [this, dt](StepContext& c) { run_advected_height(c, dt); }});
  if (params_.surfactant_diffusivity > 0.0 || params_.vorticity_diffusivity > 0.0) {
    std::vector<FieldId> diffusion_reads = {f.position, f.normal, f.half_volume, f.h, f.surfactant, f.vorticity};
    if (has_walls()) diffusion_reads.push_back(f.boundary);  // rims are frozen and skipped
    passes.push_back({"FilmDiffusion", kFilm, diffusion_reads, {f.surfactant, f.vorticity},
                      [this, dt](StepContext& c) { run_diffusion(c, dt); }});
  }
  // The gas volumes and pressures read x, n, V, h, which Diffusion leaves alone, so begin_step's
  // are the step's. Only the area-weighted mean γ also reads Γ, so it is from before this step's
  // diffusion; it sets only the initial gas constant (initialise_bubble_gas), never the step.
  if (with_step_start && !bubbles_.empty()) passes.push_back(bubble_gas_pass());
  std::vector<FieldId> force_reads;
  if (params_.tangential_terms) {
    force_reads = {f.position, f.normal, f.half_volume, f.h, f.pressure};
    if (params_.gamma_a != 0.0) force_reads.push_back(f.gamma);
    if (params_.viscosity != 0.0) force_reads.push_back(f.velocity);
    if (params_.vorticity_confinement != 0.0) force_reads.push_back(f.vorticity);
    if (has_walls()) force_reads.push_back(f.boundary);
  }
  if (params_.edge_tension)
    for (FieldId id : {f.position, f.normal, f.half_volume, f.h})
      if (std::find(force_reads.begin(), force_reads.end(), id) == force_reads.end()) force_reads.push_back(id);
  passes.push_back({"FilmForces", kFilm, force_reads, {f.acceleration},
                    [this, time](StepContext& c) { run_forces(c, time); }});
  // Integrate also moves the particles; it tells the engine by positions_moved(), which brings
  // the ghost positions up to date, so position is not listed as written.
  passes.push_back({"FilmIntegrate", kFilm, {}, {f.velocity},
                    [this, dt, time](StepContext& c) { run_integrate(c, dt, time); }});
  passes.push_back({"FilmFrames", kFilm, {f.position, f.normal}, {f.normal}, [this](StepContext& c) { run_frames(c); }});
  passes.push_back({"FilmHeight", kFilm, height_reads(), {f.h}, [this](StepContext& c) { run_height(c); }});
  // Reseeding at rims (§7.3) at the end of the step, on the final positions and frames; the
  // pass reads the parents' fields, which may be ghosts.
  if (params_.reseeding.enabled && is_reseeding_step(time, dt, params_.reseeding.interval))
    passes.push_back({"FilmReseed", kFilm,
                      {f.position, f.normal, f.boundary, f.velocity, f.mass, f.half_volume, f.h_adv, f.surfactant,
                       f.vorticity, f.bubble},
                      {}, [this, time, dt, step](StepContext& c) { run_reseed(c, time + dt, step); }});
  return passes;
}

void FilmSolver::begin_step(StepContext& context, double time) {
  step_start_.valid = false;
  double stiffness = 0.0;
  run_pass(context, preliminaries_pass(time, &stiffness));
  if (!bubbles_.empty()) run_pass(context, bubble_gas_pass());
  step_start_ = StepStart{true, context.state_version(kFilm), time, stiffness};
}

bool FilmSolver::step_start_current(const StepContext& context) const {
  return step_start_.valid && context.state_version(kFilm) == step_start_.version;
}

void FilmSolver::advance(StepContext& context, double dt, double time, std::uint64_t step) {
  if (!(dt > 0.0 && std::isfinite(dt))) fail("film step " + std::to_string(step) + ": time step " + std::to_string(dt) + " s must be > 0");
  // begin_step's Preliminaries and gas, if they are of this state and time (the walls move).
  const bool started = step_start_current(context) && step_start_.time == time;
  step_start_.valid = false;
  time_ = time + dt;  // the time of the positions FilmHeight (and FilmReseed) see
  if (!started) wall_phi_valid_ = false;  // the positions of the last step are gone
  for (const Pass& pass : step_passes(dt, time, step, !started)) run_pass(context, pass);
}

std::string FilmSolver::rim_marker_problem(const ParticleSet& ps) const {
  // With solids, boundary = k + 1 must name solid k (solid_of); without, any whole number >= 0
  // (a fixed band). With reseeding on, every rim id must fit the reseeded-id scheme, checked here
  // rather than at the first reseed.
  const size_t n = ps.n_owned();
  const double* boundary = ps.data(fields_.boundary);
  for (size_t i = 0; i < n; ++i) {
    const double b = boundary[i];
    if (!(b >= 0.0 && b == std::floor(b)) || (has_walls() && b != 0.0 && !solid_of(params_.solids, b)))
      return particle_name(ps, i) + " has boundary " + std::to_string(b) +
             "; it must be 0 (fluid) or k + 1 for a solid k of the " + std::to_string(params_.solids.size()) +
             " in 'boundaries'";
    if (params_.reseeding.enabled && b != 0.0 && ps.ids()[i] >= particle_ids::kReseedRimLimit)
      return particle_name(ps, i) + " is a rim particle with film.reseeding.enabled, but rim ids must be < " +
             std::to_string(particle_ids::kReseedRimLimit) + " for the reseeded ids (particles/particle_ids.hpp)";
  }
  return {};
}

void FilmSolver::set_rim_velocities(size_t n, const double* boundary, double* u) const {
  for (size_t i = 0; i < n; ++i) {
    const ImplicitSolid* solid = solid_of(params_.solids, boundary[i]);
    if (!solid) continue;
    for (int k = 0; k < 3; ++k) u[3 * i + k] = solid->velocity[static_cast<size_t>(k)];
  }
}

const std::vector<double>& FilmSolver::wall_distances_at(StepContext& context, double time, bool refresh) {
  // Once per step: FilmPreliminaries computes φ (refresh) at the step's start positions and
  // FilmForces, which sees the same positions, reuses it.
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  if (refresh || !(wall_phi_valid_ && wall_phi_.size() == n && wall_phi_time_ == time)) {
    wall_phi_.resize(n);
    wall_distances(params_.solids, n, ps.data(fields_.position), time, wall_phi_.data());
    wall_phi_time_ = time;
    wall_phi_valid_ = true;
  }
  return wall_phi_;
}

void FilmSolver::run_preliminaries(StepContext& context, double time, double* stiffness) {
  ParticleSet& ps = context.particles(kFilm);
  const NeighborList& nl = context.neighbors(kFilm);
  const size_t n = ps.n_owned();
  const FilmNeighborRule rule = neighbor_rule();
  const double* x = ps.data(fields_.position);
  const double* normal = ps.data(fields_.normal);
  const double* V = ps.data(fields_.half_volume);
  const double* h = ps.data(fields_.h);
  double* gamma = ps.data(fields_.gamma);
  double* divergence = ps.data(fields_.divergence);
  double* kappa_h = ps.data(fields_.kappa_h);
  // With solids, the operators treat rim neighbours specially (null: every particle is fluid).
  const double* rims = has_walls() ? ps.data(fields_.boundary) : nullptr;
  compute_surface_tension(n, ps.data(fields_.surfactant), params_.gamma0, params_.gamma_a, gamma);
  if (!rims) {
    // Without solids divergence, κ_h, the stiffness and the curvature fit (the solver's default
    // CurvatureOptions) in one neighbour loop: the same bits as the calls below.
    ScopedEvent event("FilmDivergenceKappaHCurvature");
    compute_divergence_kappa_h_and_curvature(n, x, normal, V, h, ps.data(fields_.velocity), nl, rule, divergence,
                                             kappa_h, ps.data(fields_.two_kappa_c), stiffness);
  } else {
    // The stiffness sums over every neighbour (no skip mask, no rim areas): its own loop.
    if (stiffness) *stiffness = laplacian_stiffness(n, x, normal, V, h, nl, rule);
    {
      ScopedEvent event("FilmDivergence");
      surface_divergence(n, x, normal, V, h, ps.data(fields_.velocity), nl, rule, divergence, rims);
    }
    {
      ScopedEvent event("FilmKappaH");
      compute_kappa_h(n, x, normal, V, h, nl, rule, kappa_h, rims);
    }
    {
      ScopedEvent event("FilmCurvature");
      compute_mean_curvature(n, x, normal, V, h, nl, rule, ps.data(fields_.two_kappa_c), {}, rims);
    }
  }
  if (!has_walls()) {
    compute_pressure(n, h, gamma, kappa_h, divergence, pressure_coefficients(params_), ps.data(fields_.pressure));
    return;
  }
  // Within 2Δx of a wall (and on rim particles) the κ_h and divergence pressures are cut, as the
  // authors do (reference-code.md §1.12): their one-sided sums there are noise, not physics.
  std::vector<double> kappa_cut(kappa_h, kappa_h + n), divergence_cut(divergence, divergence + n);
  const std::vector<double>& phi = wall_distances_at(context, time, true);
  const double* boundary = ps.data(fields_.boundary);
  for (size_t i = 0; i < n; ++i)
    if (boundary[i] != 0.0 || phi[i] < 2.0 * spacing_) kappa_cut[i] = divergence_cut[i] = 0.0;
  compute_pressure(n, h, gamma, kappa_cut.data(), divergence_cut.data(), pressure_coefficients(params_),
                   ps.data(fields_.pressure));
}

void FilmSolver::run_advected_height(StepContext& context, double dt) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  std::vector<double> dilatation(n);
  surface_dilatation(n, ps.data(fields_.divergence), ps.data(fields_.two_kappa_c), ps.data(fields_.velocity),
                     ps.data(fields_.normal), dilatation.data());
  double* h_adv = ps.data(fields_.h_adv);
  advect_height(n, dilatation.data(), dt, h_adv);
  blend_advected_height(n, ps.data(fields_.h), advected_height_blend_factor(params_.advected_height_blend_rate, dt),
                        h_adv);
  ExactAccumulator sums[2];
  add_advected_volume(n, ps.data(fields_.half_volume), ps.data(fields_.h), h_adv, sums[0], sums[1]);
  context.sum(sums);
  renormalise_advected_height(n, sums[0].value(), sums[1].value(), h_adv);
}

void FilmSolver::run_diffusion(StepContext& context, double dt) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  struct Target {
    FieldId field;
    double diffusivity;
  };
  std::vector<Target> targets;
  if (params_.surfactant_diffusivity > 0.0) targets.push_back({fields_.surfactant, params_.surfactant_diffusivity});
  if (params_.vorticity_diffusivity > 0.0) targets.push_back({fields_.vorticity, params_.vorticity_diffusivity});
  std::vector<std::vector<double>> updated(targets.size(), std::vector<double>(n));
  std::vector<DiffusedField> diffused;
  for (size_t t = 0; t < targets.size(); ++t)
    diffused.push_back({ps.data(targets[t].field), targets[t].diffusivity, updated[t].data()});
  diffuse_fields(n, ps.data(fields_.position), ps.data(fields_.normal), ps.data(fields_.half_volume), ps.data(fields_.h),
                 context.neighbors(kFilm), neighbor_rule(), dt, diffused,
                 has_walls() ? ps.data(fields_.boundary) : nullptr);
  // Owned neighbours read the old values above, so the new ones go in only now.
  for (size_t t = 0; t < targets.size(); ++t) std::copy(updated[t].begin(), updated[t].end(), ps.data(targets[t].field));
}

void FilmSolver::run_bubble_gas(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  bubble_centroids(context);
  // γ from Γ here rather than the γ field, which is not checkpointed (a restart evaluates the
  // gas before the first Algorithm 1 pass).
  std::vector<double> gamma(n);
  compute_surface_tension(n, ps.data(fields_.surfactant), params_.gamma0, params_.gamma_a, gamma.data());
  std::vector<ExactAccumulator> sums(kVolumeSums * bubbles_.size());
  add_bubble_volume_sums(n, ps.data(fields_.position), ps.data(fields_.normal), ps.data(fields_.half_volume),
                         ps.data(fields_.h), gamma.data(), ps.data(fields_.bubble), bubbles_, sums);
  context.sum(sums);
  set_bubble_volumes(sums, bubbles_);
}

void FilmSolver::run_forces(StepContext& context, double time) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  double* a = ps.data(fields_.acceleration);
  std::fill(a, a + 3 * n, 0.0);
  const double* normal = ps.data(fields_.normal);
  const double* V = ps.data(fields_.half_volume);
  const double* m = ps.data(fields_.mass);
  const double* h = ps.data(fields_.h);
  const double* gamma = ps.data(fields_.gamma);
  if (params_.tangential_terms) {
    FilmForceInput in;
    in.n_owned = n;
    in.x = ps.data(fields_.position);
    in.normal = normal;
    in.velocity = ps.data(fields_.velocity);
    in.half_volume = V;
    in.mass = m;
    in.h = h;
    in.pressure = ps.data(fields_.pressure);
    in.gamma = gamma;
    in.vorticity = ps.data(fields_.vorticity);
    in.neighbors = &context.neighbors(kFilm);
    in.rule = neighbor_rule();
    in.viscosity = params_.viscosity;
    in.vorticity_confinement = params_.vorticity_confinement;
    if (has_walls()) {
      in.boundary = ps.data(fields_.boundary);
      in.wall_distance = wall_distances_at(context, time, false).data();
      in.near_wall_distance = params_.boundary.near_wall_distance * support_radius();
      in.near_wall_difference = params_.boundary.near_wall_difference;
    }
    unsigned terms = kPressureForce | kViscousForce | kVorticityForce;
    if (params_.gamma_a != 0.0) terms |= kMarangoniForce;
    add_tangential_forces(in, terms, a);
  }
  add_capillary_force(n, normal, V, m, h, gamma, ps.data(fields_.two_kappa_c), a);
  if (params_.edge_tension)
    add_edge_tension(n, ps.data(fields_.position), normal, V, m, h, gamma, ps.data(fields_.boundary),
                     context.neighbors(kFilm), neighbor_rule(), params_.edge_threshold, params_.kernel_radius, a);
  if (!bubbles_.empty()) add_gas_pressure_force(n, normal, V, m, h, ps.data(fields_.bubble), bubbles_, a);
  add_gravity(n, params_.gravity, a);
  add_normal_damping(n, params_.normal_damping, normal, ps.data(fields_.velocity),
                     has_walls() ? ps.data(fields_.boundary) : nullptr, a);
  add_impulses(n, ps.data(fields_.position), normal, params_.impulses, time, a);
  add_periodic_force(n, params_.periodic_amplitude, params_.periodic_period, time, a);
}

void FilmSolver::run_integrate(StepContext& context, double dt, double time) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  double* x = ps.data(fields_.position);
  double* u = ps.data(fields_.velocity);
  const double* a = ps.data(fields_.acceleration);
  const double* boundary = ps.data(fields_.boundary);
  // Symplectic Euler (Algorithm 3 lines 6–7): the new velocity moves the particle.
  for (size_t i = 0; i < n; ++i) {
    if (boundary[i] != 0.0) continue;
    for (int k = 0; k < 3; ++k) u[3 * i + k] += a[3 * i + k] * dt;
  }
  if (has_walls()) {
    // §7.4: no fluid particle enters a wall (φ at the new time, margin wall_margin·Δx).
    if (params_.boundary.velocity_correction)
      correct_wall_velocities(params_.solids, n, x, boundary, time + dt, dt, params_.boundary.wall_margin * spacing_, u);
    set_rim_velocities(n, boundary, u);  // rim particles move rigidly with their solid
  }
  check_film_speeds(context.comm(), n, ps.ids().data(), x, u, params_.max_speed);
  for (size_t i = 0; i < n; ++i) {
    if (boundary[i] != 0.0 && !has_walls()) continue;
    for (int k = 0; k < 3; ++k) x[3 * i + k] += u[3 * i + k] * dt;
  }
  context.positions_moved(kFilm);
}

void FilmSolver::run_frames(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  compute_normals(ps.n_owned(), ps.data(fields_.position), context.neighbors(kFilm), neighbor_rule(),
                  ps.data(fields_.normal));
}

std::vector<FieldId> FilmSolver::height_reads() const {
  std::vector<FieldId> reads = {fields_.position, fields_.normal, fields_.half_volume};
  if (has_walls() && params_.boundary.compensation) reads.push_back(fields_.boundary);
  return reads;
}

void FilmSolver::run_height(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  double* h = ps.data(fields_.h);
  if (has_walls() && params_.boundary.compensation)
    compute_compensated_height(n, ps.data(fields_.position), ps.data(fields_.normal), ps.data(fields_.half_volume),
                               ps.data(fields_.boundary), context.neighbors(kFilm), neighbor_rule(),
                               HeightCompensation{true, true, &params_.solids, time_, 0.5 * spacing_}, h);
  else
    compute_numerical_height(n, ps.data(fields_.position), ps.data(fields_.normal), ps.data(fields_.half_volume),
                             context.neighbors(kFilm), neighbor_rule(), h);
  std::string problem;
  for (size_t i = 0; i < n && problem.empty(); ++i)
    if (!(h[i] > 0.0 && std::isfinite(h[i])))
      problem = particle_name(ps, i) + " has numerical height " + std::to_string(h[i]) + " m";
  check_collective(context.comm(), problem);
}

void FilmSolver::run_reseed(StepContext& context, double time, std::uint64_t step) {
  ParticleSet& ps = context.particles(kFilm);
  ReseedInput in;
  in.n_owned = ps.n_owned();
  in.x = ps.data(fields_.position);
  in.normal = ps.data(fields_.normal);
  in.boundary = ps.data(fields_.boundary);
  in.ids = ps.ids().data();
  in.neighbors = &context.neighbors(kFilm);
  in.rule = neighbor_rule();
  in.solids = &params_.solids;
  in.time = time;
  in.spacing = spacing_;
  in.wall_margin = params_.boundary.wall_margin * spacing_;
  in.settings = params_.reseeding;
  in.seed = params_.seed;
  in.step = step;
  std::vector<ReseedChild> children;
  run_collective(context.comm(), [&] { children = find_reseed_children(in); });

  // Copy the parents' state before the ghosts go (§7.3: m, V, ĥ, Γ, ζ, n, bubble of j; u_j/2).
  struct Copy {
    FieldId field;
    double scale;
  };
  const Copy copies[] = {{fields_.velocity, 0.5}, {fields_.mass, 1.0},       {fields_.half_volume, 1.0},
                         {fields_.h_adv, 1.0},    {fields_.surfactant, 1.0}, {fields_.vorticity, 1.0},
                         {fields_.normal, 1.0},   {fields_.bubble, 1.0}};
  std::vector<std::vector<double>> values(children.size());
  ExactAccumulator sums[2];
  for (size_t c = 0; c < children.size(); ++c) {
    for (const Copy& copy : copies) {
      const int components = ps.fields().spec(copy.field).components;
      const double* src = ps.data(copy.field) + components * children[c].parent;
      for (int k = 0; k < components; ++k) values[c].push_back(copy.scale * src[k]);
    }
    sums[0].add(1.0);
    sums[1].add(2.0 * ps.data(fields_.half_volume)[children[c].parent]);
  }
  context.sum(sums);
  if (sums[0].value() == 0.0) return;  // the same decision on every rank
  reseeded_particles_ += sums[0].value();
  reseeded_volume_ += sums[1].value();

  ps.drop_ghosts();
  for (size_t c = 0; c < children.size(); ++c) {
    const size_t k = ps.add_owned(children[c].id);
    for (int d = 0; d < 3; ++d) ps.data(fields_.position)[3 * k + d] = children[c].x[d];
    size_t offset = 0;
    for (const Copy& copy : copies) {
      const int components = ps.fields().spec(copy.field).components;
      for (int d = 0; d < components; ++d) ps.data(copy.field)[components * k + d] = values[c][offset++];
    }
    ps.data(fields_.boundary)[k] = 0.0;
  }
  context.particles_changed(kFilm);
  // What the next step reads and nobody checkpoints: frames (the new particles' PCA normal;
  // the others' come out as before where their neighbourhood did not change) and h.
  const FieldId frame_reads[] = {fields_.position, fields_.normal};
  context.update_ghosts(kFilm, frame_reads);
  run_frames(context);
  context.mark_written(kFilm, std::span<const FieldId>(&fields_.normal, 1));
  context.update_ghosts(kFilm, height_reads());
  run_height(context);
  context.mark_written(kFilm, std::span<const FieldId>(&fields_.h, 1));
}

// ---------------------------------------------------------------------------------------------
// Codimension transitions

void FilmSolver::open_bubbles(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  double* bubble = ps.data(fields_.bubble);
  for (size_t i = 0; i < ps.n_owned(); ++i) bubble[i] = -1.0;
  context.mark_written(kFilm, std::span<const FieldId>(&fields_.bubble, 1));
  bubbles_.clear();
  bubbles_opened_ = true;
}

// ---------------------------------------------------------------------------------------------
// Time step, diagnostics, output

FilmTimeStepLimits FilmSolver::time_step_limits(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  const FieldId reads[] = {fields_.position, fields_.normal, fields_.half_volume, fields_.h};
  context.update_ghosts(kFilm, reads);
  const double* u = ps.data(fields_.velocity);
  const double* h = ps.data(fields_.h);
  const double* surfactant = ps.data(fields_.surfactant);
  double speed2 = 0.0, h_min = std::numeric_limits<double>::infinity(), h_max = 0.0;
  double min_surfactant = std::numeric_limits<double>::infinity();
  // With solids, rim particles (their h is that of a half neighbourhood) are left out of the
  // thickness limits; their speed (a moving rim) still counts.
  const double* boundary = ps.data(fields_.boundary);
  const bool skip_rims = has_walls();
  for (size_t i = 0; i < n; ++i) {
    speed2 = std::max(speed2, vec3::dot(&u[3 * i], &u[3 * i]));
    if (skip_rims && boundary[i] != 0.0) continue;
    h_min = std::min(h_min, h[i]);
    h_max = std::max(h_max, h[i]);
    min_surfactant = std::min(min_surfactant, surfactant[i]);
  }
  FilmTimeStepInput in;
  in.spacing = spacing_;
  in.max_speed = std::sqrt(context.max(speed2));
  in.min_h = context.min(h_min);
  in.max_h = context.max(h_max);
  in.max_gamma = params_.gamma0 - params_.gamma_a * context.min(min_surfactant);
  // The stiffness and the gas of this state: begin_step's while the state is the one it saw.
  const bool started = step_start_current(context);
  in.laplacian_stiffness =
      context.max(started ? step_start_.stiffness
                          : laplacian_stiffness(n, ps.data(fields_.position), ps.data(fields_.normal),
                                                ps.data(fields_.half_volume), h, context.neighbors(kFilm), neighbor_rule()));
  // The gas state of the current positions, so the step does not depend on what was evaluated
  // before (a step's gas pass, diagnostics, or nothing after a restart).
  if (!bubbles_.empty() && !started) run_bubble_gas(context);
  for (const BubbleGas& b : bubbles_)
    in.breathing_frequency = std::max(in.breathing_frequency, breathing_frequency(b, params_.density));
  return film_time_step_limits(params_, in);
}

FilmDiagnostics FilmSolver::diagnostics(StepContext& context) {
  ParticleSet& ps = context.particles(kFilm);
  const size_t n = ps.n_owned();
  const double* u = ps.data(fields_.velocity);
  const double* V = ps.data(fields_.half_volume);
  const double* m = ps.data(fields_.mass);
  const double* h = ps.data(fields_.h);
  const double* surfactant = ps.data(fields_.surfactant);
  enum { kCount, kVolume, kMass, kEnergy, kPx, kPy, kPz, kArea, kSurfactant, kHeight, kFluid, kSums };
  const double* boundary = ps.data(fields_.boundary);
  const bool skip_rims = has_walls();
  std::vector<ExactAccumulator> sums(kSums);
  double h_min = std::numeric_limits<double>::infinity(), h_max = -h_min, speed2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double* ui = &u[3 * i];
    sums[kCount].add(1.0);
    sums[kVolume].add(2.0 * V[i]);
    sums[kMass].add(2.0 * m[i]);
    sums[kEnergy].add(m[i] * vec3::dot(ui, ui));
    for (int k = 0; k < 3; ++k) sums[kPx + k].add(2.0 * m[i] * ui[k]);
    sums[kArea].add(V[i] / h[i]);
    sums[kSurfactant].add(V[i] / h[i] * surfactant[i]);
    speed2 = std::max(speed2, vec3::dot(ui, ui));
    if (skip_rims && boundary[i] != 0.0) continue;  // h statistics over the fluid (see time_step_limits)
    sums[kHeight].add(h[i]);
    sums[kFluid].add(1.0);
    h_min = std::min(h_min, h[i]);
    h_max = std::max(h_max, h[i]);
  }
  context.sum(sums);
  FilmDiagnostics d;
  d.particles = sums[kCount].value();
  d.film_volume = sums[kVolume].value();
  d.film_mass = sums[kMass].value();
  d.kinetic_energy = sums[kEnergy].value();
  for (int k = 0; k < 3; ++k) d.momentum[k] = sums[kPx + k].value();
  d.area = sums[kArea].value();
  d.surfactant = sums[kSurfactant].value();
  d.min_h = context.min(h_min);
  d.max_h = context.max(h_max);
  const double fluid = sums[kFluid].value();
  d.mean_h = fluid > 0.0 ? sums[kHeight].value() / fluid : 0.0;
  d.max_speed = std::sqrt(context.max(speed2));
  d.reseeded_particles = reseeded_particles_;
  d.reseeded_volume = reseeded_volume_;
  if (!bubbles_.empty()) run_bubble_gas(context);
  d.bubbles = bubbles_;
  return d;
}

}  // namespace tfsph
