#pragma once
// The bulk solver on the parallel engine, for tests: particles placed by the caller (ids
// kFirstBulkId + k, dealt round-robin over the ranks), stepped at the solver's stable Δt, and
// gathered back onto every rank in id order, so runs at different rank counts compare entry by
// entry.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "bulk/bulk_solver.hpp"
#include "engine/engine.hpp"
#include "particles/particle_ids.hpp"

namespace tfsph::testing {

struct BulkRun {
  // count particles, particle k at position_of(k); H = kernel_radius × spacing, and a particle
  // of zero mass gets the lattice mass (BulkSolver::setup: ρ0 over the kernel sum of a lattice
  // of that spacing, within 0.3% of ρ0 spacing³ at H = 2.3 Δx).
  BulkRun(MPI_Comm comm, const BulkParams& params, double spacing, std::uint64_t count,
          const std::function<std::array<double, 3>(std::uint64_t)>& position_of, std::vector<ImplicitSolid> solids = {},
          EngineSettings settings = EngineSettings{})
      : solver(params), engine(comm, settings) {
    solver.set_solids(std::move(solids));
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    FieldRegistry registry;
    fields = solver.declare_fields(registry);
    engine.add_species(Species::kBulk, registry, solver.params().kernel_radius * spacing);
    ParticleSet& ps = engine.particles(Species::kBulk);
    for (std::uint64_t k = static_cast<std::uint64_t>(rank); k < count; k += static_cast<std::uint64_t>(size)) {
      const size_t i = ps.add_owned(kFirstBulkId + k);
      const std::array<double, 3> x = position_of(k);
      for (int c = 0; c < 3; ++c) ps.data(fields.position)[3 * i + c] = x[c];
    }
    engine.distribute();
    solver.setup(engine, BulkSetupOptions{spacing});
  }
  void step_once(double dt) {
    engine.set_step(step);
    solver.advance(engine, dt, time, step);
    time += dt;
    ++step;
  }
  // Up to end_time exactly (the last step shortened).
  void run_to(double end_time) {
    while (time < end_time) step_once(std::min(solver.stable_dt(engine), end_time - time));
  }
  void run_steps(int steps) {
    for (int s = 0; s < steps; ++s) step_once(solver.stable_dt(engine));
  }
  // Every particle's field values on every rank, ordered by id.
  std::vector<double> gather(FieldId f, int components) {
    const ParticleSet& ps = engine.particles(Species::kBulk);
    std::vector<double> local(ps.n_owned() * (components + 1));
    for (size_t i = 0; i < ps.n_owned(); ++i) {
      local[(components + 1) * i] = static_cast<double>(ps.ids()[i] - kFirstBulkId);
      for (int c = 0; c < components; ++c) local[(components + 1) * i + 1 + c] = ps.data(f)[components * i + c];
    }
    int size = 1;
    MPI_Comm_size(engine.comm(), &size);
    int mine = static_cast<int>(local.size());
    std::vector<int> counts(static_cast<size_t>(size)), offsets(static_cast<size_t>(size), 0);
    MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, engine.comm());
    for (int r = 1; r < size; ++r)
      offsets[static_cast<size_t>(r)] = offsets[static_cast<size_t>(r - 1)] + counts[static_cast<size_t>(r - 1)];
    std::vector<double> all(static_cast<size_t>(offsets.back() + counts.back()));
    MPI_Allgatherv(local.data(), mine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, engine.comm());
    std::vector<double> out(all.size() / (components + 1) * components);
    for (size_t k = 0; k < all.size(); k += components + 1) {
      const auto id = static_cast<size_t>(all[k]);
      for (int c = 0; c < components; ++c) out[components * id + c] = all[k + 1 + c];
    }
    return out;
  }

  BulkSolver solver;
  Engine engine;
  BulkFields fields;
  double time = 0;
  std::uint64_t step = 0;
};

}  // namespace tfsph::testing
