#include "app/simulation.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>

#include "app/signals.hpp"
#include "core/allocator.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "io/checkpoint.hpp"
#include "io/diagnostics_csv.hpp"
#include "io/frame_writer.hpp"
#include "parallel/migration.hpp"
#include "scenes/bulk_scene.hpp"
#include "scenes/coupled_scene.hpp"
#include "scenes/film_scene.hpp"
#include "scenes/kinematic.hpp"

namespace tfsph {

namespace {

std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "-";
  if (seconds < 120) return format("%.0fs", seconds);
  if (seconds < 7200) return format("%.1fmin", seconds / 60);
  return format("%.1fh", seconds / 3600);
}

std::string stem_of(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// Largest resident set of this process so far (ru_maxrss is in KiB on Linux).
double peak_resident_bytes() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

}  // namespace

std::unique_ptr<Physics> make_physics(const Deck& deck) {
  const std::string type = deck.string("scene.type");
  if (type == "kinematic") return std::make_unique<KinematicPhysics>(kinematic_params_from_deck(deck));
  if (type == "bulk_block") return make_bulk_scene(deck);
  if (deck.boolean("transitions.enabled")) return make_coupled_scene(deck);
  return make_film_scene(deck);
}

Simulation::Simulation(MPI_Comm comm, Deck deck, CommandLine command_line)
    : comm_(comm),
      deck_(std::move(deck)),
      command_line_(std::move(command_line)),
      driver_(deck_.real("run.frame_interval"), deck_.real("run.end_time")) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

Simulation::~Simulation() = default;

std::vector<const ParticleSet*> Simulation::species_view() const {
  std::vector<const ParticleSet*> list;
  for (Species s : {Species::kFilm, Species::kBulk})
    if (engine_->has_species(s)) list.push_back(&engine_->particles(s));
  return list;
}

std::vector<ParticleSet*> Simulation::species_list() {
  std::vector<ParticleSet*> list;
  for (Species s : {Species::kFilm, Species::kBulk})
    if (engine_->has_species(s)) list.push_back(&engine_->particles(s));
  return list;
}

void Simulation::set_up_output() {
  std::string name = deck_.string("run.name");
  if (name.empty()) name = stem_of(deck_.source_name());
  output_dir_ = deck_.string("run.output_dir");
  if (output_dir_.empty()) output_dir_ = "out/" + name;
  frames_dir_ = output_dir_ + "/frames";
  checkpoint_dir_ = output_dir_ + "/checkpoints";
  std::string problem;
  if (rank_ == 0) {
    std::error_code ec;
    for (const auto& dir : {output_dir_, frames_dir_, checkpoint_dir_}) {
      std::filesystem::create_directories(dir, ec);
      if (ec) {
        problem = "cannot create output directory '" + dir + "': " + ec.message();
        break;
      }
    }
    if (problem.empty()) {
      const std::string resolved = output_dir_ + "/deck.resolved.yaml";
      std::ofstream out(resolved + ".tmp");
      out << "# " << deck_.source_name() << " as tfsph " << TFSPH_GIT_VERSION << " read it, every default filled in\n"
          << deck_.resolved_yaml();
      out.close();
      if (!out) problem = "cannot write '" + resolved + "'";
      else std::filesystem::rename(resolved + ".tmp", resolved, ec);
    }
  }
  check_collective(comm_, problem);
  Log::open_file(output_dir_ + "/run.log");
}

void Simulation::start_fresh() {
  ScopedEvent event("SceneSetup");
  physics_->create_particles(*engine_, rank_, size_);
  engine_->distribute();
  physics_->initialize(*engine_, false);
  time_ = 0;
  step_ = 0;
  next_frame_ = 0;
}

void Simulation::restart_from(const std::string& argument) {
  ScopedEvent event("Restart");
  const std::string path = resolve_checkpoint_path(argument, checkpoint_dir_);
  CheckpointData data = read_checkpoint(comm_, path, species_list());
  if (data.meta.physics_hash != deck_.physics_hash()) {
    Deck previous = Deck::from_text(data.meta.deck_yaml, path + " (deck stored in the checkpoint)");
    std::string changed;
    for (const auto& key : deck_.physics_differences(previous)) {
      if (!changed.empty()) changed += ", ";
      changed += key + " (" + previous.canonical_value(key) + " -> " + deck_.canonical_value(key) + ")";
    }
    // Every physics key has the same value (the stored deck is read with today's schema, so keys
    // added since take their defaults): only the key set changed, and a new key's default leaves
    // the results as they were.
    if (changed.empty())
      Log::info("note: '" + path + "' was written before physics keys were added to the deck schema; "
                "they take their defaults, which keep the earlier results");
    else if (!command_line_.allow_physics_change)
      throw Error("restart from '" + path + "' refused: the deck changes physics keys: " + changed +
                  "; pass -allow-physics-change to restart anyway (the run will then differ from an uninterrupted one)");
    else
      Log::info("warning: restarting with changed physics keys: " + changed);
  }
  time_ = data.meta.time;
  dt_ = data.meta.dt;
  step_ = data.meta.step;
  next_frame_ = data.meta.next_frame;
  PhysicsState state{data.meta.extra_scalars, data.meta.extra_arrays};
  physics_->load_state(state);
  engine_->distribute();
  physics_->initialize(*engine_, true);
  Log::info(format("restarted from %s: step %" PRIu64 ", time %.9g s, written by %d rank%s, code %s", path.c_str(), step_,
                   time_, data.writer_ranks, data.writer_ranks == 1 ? "" : "s", data.code_version.c_str()));
}

void Simulation::write_frame() {
  ScopedEvent event("FrameOutput");
  if (frames_) frames_->write(comm_, static_cast<int>(next_frame_), time_, step_, species_view());
  if (diagnostics_) {
    std::vector<double> row = {dt_};
    for (Species s : {Species::kFilm, Species::kBulk})
      row.push_back(engine_->has_species(s) ? static_cast<double>(global_count(comm_, engine_->particles(s))) : 0.0);
    for (double v : physics_->diagnostics(*engine_)) row.push_back(v);
    row.push_back(wall_seconds() - run_start_wall_);
    diagnostics_->write_row(step_, time_, row);
  }
}

void Simulation::write_checkpoint_now(const char* reason) {
  ScopedEvent event("Checkpoint");
  CheckpointMeta meta;
  meta.step = step_;
  meta.time = time_;
  meta.dt = dt_;
  meta.next_frame = next_frame_;
  meta.rng_seed = static_cast<std::uint64_t>(deck_.integer("run.seed"));
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!engine_->has_species(s)) continue;
    std::uint64_t largest = 0;
    const ParticleSet& p = engine_->particles(s);
    for (size_t i = 0; i < p.n_owned(); ++i) largest = std::max(largest, p.ids()[i] + 1);
    MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_UINT64_T, MPI_MAX, comm_);
    meta.next_free_id[s] = largest;
  }
  PhysicsState state = physics_->save_state();
  meta.extra_scalars = state.scalars;
  meta.extra_arrays = state.arrays;
  if (auto it = state.arrays.find("film.bubble_gas_constant"); it != state.arrays.end()) meta.bubble_gas_constants = it->second;
  meta.deck_yaml = deck_.resolved_yaml();
  meta.physics_hash = deck_.physics_hash();
  write_checkpoint(comm_, checkpoint_dir_, species_view(), meta, static_cast<int>(deck_.integer("checkpoint.keep")));
  last_checkpoint_wall_ = wall_seconds();
  Log::info(format("checkpoint %s/%s written (%s)", checkpoint_dir_.c_str(), checkpoint_file_name(step_).c_str(), reason));
}

void Simulation::print_progress_header() const {
  Log::info(" frame    time [s]     steps      dt [s]       film       bulk  wall/step   finish in");
}

void Simulation::print_progress_row() {
  const double now = wall_seconds();
  const std::uint64_t steps = step_ - frame_start_step_;
  const double per_step = steps ? (now - frame_start_wall_) / static_cast<double>(steps) : 0.0;
  const double simulated = time_ - run_start_time_;
  const double eta = simulated > 0 ? (now - run_start_wall_) / simulated * (driver_.end_time() - time_) : NAN;
  std::uint64_t film = engine_->has_species(Species::kFilm) ? global_count(comm_, engine_->particles(Species::kFilm)) : 0;
  std::uint64_t bulk = engine_->has_species(Species::kBulk) ? global_count(comm_, engine_->particles(Species::kBulk)) : 0;
  Log::info(format("%6" PRId64 " %11.5g %9" PRIu64 " %11.4g %10" PRIu64 " %10" PRIu64 " %8.3gms %11s", next_frame_, time_,
                   step_, dt_, film, bulk, per_step * 1e3, duration_text(eta).c_str()));
  frame_start_wall_ = now;
  frame_start_step_ = step_;
}

int Simulation::run() {
  PetscLogStage setup_stage, step_stage, output_stage;
  PetscLogStageRegister("Setup", &setup_stage);
  PetscLogStageRegister("Steps", &step_stage);
  PetscLogStageRegister("Output", &output_stage);
  PetscLogStagePush(setup_stage);

  startup_resident_bytes_ = peak_resident_bytes();
  Log::set_verbosity(static_cast<int>(deck_.integer("run.verbosity")));
  set_up_output();
  EngineSettings settings;
  settings.skin_fraction = deck_.real("parallel.skin");
  settings.rebalance_threshold = deck_.real("parallel.rebalance_threshold");
  settings.rebalance_check_interval = static_cast<std::uint64_t>(deck_.integer("parallel.rebalance_check_interval"));
  engine_ = std::make_unique<Engine>(comm_, settings);
  physics_ = make_physics(deck_);
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!physics_->uses_species(s)) continue;
    FieldRegistry registry;
    physics_->declare_fields(s, registry);
    engine_->add_species(s, std::move(registry), physics_->support_radius(s));
  }
  Log::info(format("tfsph %s: deck %s, scene %s, %d rank%s, output in %s", TFSPH_GIT_VERSION, deck_.source_name().c_str(),
                   deck_.string("scene.type").c_str(), size_, size_ == 1 ? "" : "s", output_dir_.c_str()));
  if (command_line_.restart) restart_from(*command_line_.restart);
  else start_fresh();
  // The set-up's small temporaries (e.g. the vortex seeding's id map, ~40 B per particle of heap
  // nodes, or a checkpoint's read buffers) sit below later allocations and stay resident: give
  // their pages back, so the steps' temporaries do not stack on them (peak memory per particle).
  release_free_memory();

  if (deck_.boolean("output.frames")) {
    FrameSettings frame_settings;
    frame_settings.precision = parse_output_precision(deck_.string("output.precision"));
    frame_settings.fields = deck_.strings("output.frame_fields");
    frames_ = std::make_unique<FrameWriter>(frames_dir_, frame_settings);
  }
  if (deck_.boolean("output.diagnostics")) {
    std::vector<std::string> columns = {"dt_s", "film_particles", "bulk_particles"};
    for (const auto& c : physics_->diagnostic_columns()) columns.push_back(c);
    columns.push_back("wall_s");
    diagnostics_ = std::make_unique<DiagnosticsCsv>(comm_, output_dir_, columns,
                                                    command_line_.restart ? std::optional<std::uint64_t>(step_) : std::nullopt);
  }
  PetscLogStagePop();

  run_start_wall_ = frame_start_wall_ = last_checkpoint_wall_ = wall_seconds();
  run_start_step_ = frame_start_step_ = step_;
  run_start_time_ = time_;
  const long long step_interval = deck_.integer("checkpoint.step_interval");
  const double time_interval = deck_.real("checkpoint.time_interval");
  const double wall_interval = deck_.real("checkpoint.wall_interval");
  const long long max_steps = deck_.integer("run.max_steps");
  const double dt_max = deck_.real("run.dt_max"), dt_min = deck_.real("run.dt_min");
  next_checkpoint_time_ = time_interval > 0 ? next_multiple_after(time_, time_interval) : INFINITY;

  print_progress_header();
  if (!command_line_.restart) {
    PetscLogStagePush(output_stage);
    write_frame();
    print_progress_row();
    ++next_frame_;
    PetscLogStagePop();
  }
  install_stop_signal_handlers();
  int exit_code = kExitOk;
  while (!driver_.finished(time_)) {
    // Agree on stopping collectively: a signal may reach only some ranks.
    int stop = stop_signal_received(), any_stop = 0;
    MPI_Allreduce(&stop, &any_stop, 1, MPI_INT, MPI_MAX, comm_);
    if (any_stop) {
      Log::info(format("signal %d received: writing a checkpoint and stopping", any_stop));
      if (deck_.boolean("checkpoint.on_signal")) write_checkpoint_now("signal");
      exit_code = kExitSignalled;
      break;
    }
    if (max_steps > 0 && step_ - run_start_step_ >= static_cast<std::uint64_t>(max_steps)) {
      Log::info(format("run.max_steps = %lld reached", max_steps));
      break;
    }

    PetscLogStagePush(step_stage);
    engine_->set_step(step_);
    physics_->begin_step(*engine_, time_, step_);
    const double stable = std::min(physics_->stable_dt(*engine_), dt_max);
    dt_ = driver_.step_size(time_, stable, next_frame_);
    if (!(dt_ >= dt_min))
      throw Error(format("time step %.3g s at t = %.9g s is below run.dt_min = %.3g s (the physics' stable step is %.3g s)",
                         dt_, time_, dt_min, stable));
    physics_->advance(*engine_, time_, dt_, step_);
    bool frame_reached = false;
    time_ = driver_.advance(time_, dt_, next_frame_, frame_reached);
    ++step_;
    PetscLogStagePop();

    PetscLogStagePush(output_stage);
    if (frame_reached) {
      write_frame();
      print_progress_row();
      ++next_frame_;
    }
    bool checkpoint = step_interval > 0 && step_ % static_cast<std::uint64_t>(step_interval) == 0;
    if (time_ >= next_checkpoint_time_) {
      checkpoint = true;
      next_checkpoint_time_ = next_multiple_after(time_, time_interval);
    }
    if (wall_interval > 0) {
      int due = wall_seconds() - last_checkpoint_wall_ >= wall_interval ? 1 : 0;
      MPI_Bcast(&due, 1, MPI_INT, 0, comm_);  // rank 0's clock decides for everyone
      checkpoint = checkpoint || due;
    }
    if (checkpoint) {
      write_checkpoint_now("interval");
      last_checkpoint_step_ = step_;
    }
    PetscLogStagePop();
  }
  const double wall = wall_seconds() - run_start_wall_;  // the time loop, outputs included
  // A run that ends (end time or max_steps) leaves a checkpoint to extend it from.
  if (exit_code == kExitOk && last_checkpoint_step_ != step_) write_checkpoint_now("end of run");
  const std::uint64_t steps = step_ - run_start_step_;
  std::uint64_t particles = 0;
  for (const ParticleSet* p : species_view()) particles += global_count(comm_, *p);
  // Peak resident memory, summed over ranks, and above the start-up baseline (MPI, PETSc, the
  // code itself) that does not grow with the particle count.
  double peak[2] = {peak_resident_bytes(), startup_resident_bytes_};
  MPI_Allreduce(MPI_IN_PLACE, peak, 2, MPI_DOUBLE, MPI_SUM, comm_);
  const double peak_bytes = peak[0], above_baseline = peak[0] - peak[1];
  const double particle_steps = static_cast<double>(steps) * static_cast<double>(particles);
  Log::info(format("done: %" PRIu64 " steps in %.3f s, %.4g us per particle-step (wall), %.4g core-us per particle-step, "
                   "%d rank%s, peak memory %.0f MiB (%.0f bytes per particle, %.0f above the start-up baseline), t = %.9g s",
                   steps, wall, particle_steps > 0 ? wall * 1e6 / particle_steps : 0.0,
                   particle_steps > 0 ? wall * 1e6 * size_ / particle_steps : 0.0, size_, size_ == 1 ? "" : "s",
                   peak_bytes / 1048576.0, particles ? peak_bytes / static_cast<double>(particles) : 0.0,
                   particles ? above_baseline / static_cast<double>(particles) : 0.0, time_));
  Log::close_file();
  return exit_code;
}

}  // namespace tfsph
