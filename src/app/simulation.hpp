#pragma once
// One run: the deck, the engine, the physics style of the scene, the time loop, frames,
// diagnostics and checkpoints.
#include <memory>
#include <optional>
#include <string>

#include "app/command_line.hpp"
#include "engine/time_driver.hpp"
#include "config/deck.hpp"
#include "engine/engine.hpp"
#include "engine/physics.hpp"

namespace tfsph {

class FrameWriter;
class DiagnosticsCsv;

// The physics style named by scene.type.
std::unique_ptr<Physics> make_physics(const Deck& deck);

class Simulation {
 public:
  Simulation(MPI_Comm comm, Deck deck, CommandLine command_line);
  ~Simulation();
  // Set up (fresh or from a checkpoint), run to run.end_time; returns the exit code.
  int run();

  const std::string& output_dir() const { return output_dir_; }

 private:
  void set_up_output();
  void start_fresh();
  void restart_from(const std::string& argument);
  void write_frame();
  void write_checkpoint_now(const char* reason);
  void print_progress_header() const;
  void print_progress_row();
  std::vector<const ParticleSet*> species_view() const;
  std::vector<ParticleSet*> species_list();

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  Deck deck_;
  CommandLine command_line_;
  std::string output_dir_, frames_dir_, checkpoint_dir_;
  std::unique_ptr<Physics> physics_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<FrameWriter> frames_;
  std::unique_ptr<DiagnosticsCsv> diagnostics_;
  TimeDriver driver_;

  double time_ = 0, dt_ = 0;
  std::uint64_t step_ = 0, last_checkpoint_step_ = ~0ull;
  std::int64_t next_frame_ = 0;  // index of the next frame to write
  double last_checkpoint_wall_ = 0, next_checkpoint_time_ = 0;
  double run_start_wall_ = 0, frame_start_wall_ = 0;
  std::uint64_t frame_start_step_ = 0, run_start_step_ = 0;
  double run_start_time_ = 0;
  double startup_resident_bytes_ = 0;
};

}  // namespace tfsph
