#pragma once
// Test support for the film solver: a serial StepContext (one rank, no ghosts, neighbour lists
// from build_neighbor_list rebuilt whenever positions move) and simple particle layouts.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/step_context.hpp"
#include "film/film_fields.hpp"
#include "film/film_solver.hpp"
#include "neighbors/neighbor_list.hpp"
#include "particles/particle_set.hpp"

namespace tfsph::testing {

// Serial engine: every particle is owned, lists have radius `list_radius` (no skin).
class SerialFilmContext final : public StepContext {
 public:
  SerialFilmContext(ParticleSet particles, double list_radius);

  ParticleSet& particles(Species) override { return particles_; }
  const NeighborList& neighbors(Species) override;
  void update_ghosts(Species, std::span<const FieldId>) override {}
  void mark_written(Species, std::span<const FieldId> fields) override { version_ += !fields.empty(); }
  void positions_moved(Species) override {
    dirty_ = true;
    ++version_;
  }
  void particles_changed(Species) override {
    dirty_ = true;
    ++version_;
  }
  void sum(std::span<ExactAccumulator>) override {}
  double max(double local) override { return local; }
  double min(double local) override { return local; }
  MPI_Comm comm() const override { return MPI_COMM_SELF; }
  std::uint64_t state_version(Species) const override { return version_; }

  size_t neighbor_builds() const { return builds_; }

 private:
  ParticleSet particles_;
  double list_radius_;
  NeighborList list_;
  bool dirty_ = true;
  size_t builds_ = 0;
  std::uint64_t version_ = 0;
};

// Positions (3 per particle) of common layouts.
struct Layout {
  std::vector<double> x;
  std::vector<double> normal;   // unit normals (outward on spheres)
  std::vector<char> rim;        // 1 for fixed rim particles
  double spacing = 0.0;         // Δx [m]
  double area_per_particle = 0.0;  // [m²]
  size_t size() const { return x.size() / 3; }
};

// Square lattice in the plane z = 0 with n×n particles of spacing dx centred on the origin;
// particles within `rim_width` of the outer edge are marked as rim. `jitter` (fraction of dx)
// moves each particle by a counter-based random offset in the plane.
Layout square_patch(int n, double dx, double rim_width = 0.0, double jitter = 0.0, std::uint64_t seed = 1);

// Hexagonal lattice in the plane z = 0 covering [−L/2, L/2]² (L = n·dx), with the same area
// per particle dx² as the square patch (neighbour distance dx·√(2/√3)); rim as in square_patch.
Layout hexagonal_patch(int n, double dx, double rim_width = 0.0, double jitter = 0.0, std::uint64_t seed = 1);

// Disk of radius R on a square lattice of spacing dx (z = 0) with a fixed rim band of the given
// width outside R (so every fluid particle has a full neighbourhood).
Layout disk_with_rim(double radius, double dx, double rim_width, double jitter = 0.0, std::uint64_t seed = 1);

// Fibonacci sphere: n nearly uniform points on a sphere of radius R about `centre`.
Layout fibonacci_sphere(size_t n, double radius, std::array<double, 3> centre = {0.0, 0.0, 0.0});

// A film ParticleSet with the solver's fields: positions and normals from the layout, V = h0 ×
// area per particle (so h ≈ h0), rim flags, bubble index (−1 for none), ids 0..N−1.
ParticleSet make_film_particles(FilmSolver& solver, const Layout& layout, double h0, double bubble_index = -1.0);

// A context holding those particles with lists of radius H = kernel_radius × spacing.
std::unique_ptr<SerialFilmContext> make_context(FilmSolver& solver, const Layout& layout, double h0,
                                                double bubble_index = -1.0);

// Brute-force film neighbour lists (for pure-function tests without a solver).
NeighborList all_pairs_list(const std::vector<double>& x, double radius);

}  // namespace tfsph::testing
