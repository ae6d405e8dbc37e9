#include "engine/engine.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "neighbors/active_prefix.hpp"
#include "neighbors/cell_list.hpp"
#include "parallel/migration.hpp"

namespace tfsph {

Engine::Engine(MPI_Comm comm, EngineSettings settings) : comm_(comm), settings_(settings), decomposition_(comm) {}

Engine::SpeciesState& Engine::state(Species s) {
  if (!species_[index(s)]) throw std::logic_error(std::string("species not set up: ") + species_name(s));
  return *species_[index(s)];
}
const Engine::SpeciesState& Engine::state(Species s) const {
  if (!species_[index(s)]) throw std::logic_error(std::string("species not set up: ") + species_name(s));
  return *species_[index(s)];
}

void Engine::add_species(Species s, FieldRegistry registry, double support_radius) {
  FieldId position = registry.find("position");
  if (position < 0 || registry.spec(position).components != 3 || !registry.spec(position).has(kMigrated | kGhosted))
    throw std::logic_error("a species needs a 3-component migrated, ghosted 'position' field");
  species_[index(s)] = std::make_unique<SpeciesState>(s, std::move(registry));
  SpeciesState& st = *species_[index(s)];
  st.position = position;
  st.ghost_fresh.assign(static_cast<size_t>(st.particles.fields().size()), 0);
  set_support_radius(s, support_radius);
}

void Engine::set_support_radius(Species s, double support_radius) {
  if (!(support_radius > 0)) throw Error(std::string("support radius of species '") + species_name(s) + "' must be positive");
  state(s).support = support_radius;
  state(s).needs_rebuild = true;
}

void Engine::distribute() {
  rebalance();
}

void Engine::particles_changed(Species s, bool rebuild_now) {
  ++state(s).version;
  state(s).needs_rebuild = true;
  if (rebuild_now) rebuild(state(s));
}

void Engine::rebuild(SpeciesState& st) {
  ScopedEvent event("NeighbourRebuild");
  ++st.version;  // particles migrate: indices change
  statistics_.particles_migrated += migrate(decomposition_, st.particles, st.position);
  ++statistics_.migrations;
  const double width = st.support * (1 + settings_.skin_fraction);
  st.halo.build(decomposition_, st.particles, st.position, width);
  std::fill(st.ghost_fresh.begin(), st.ghost_fresh.end(), 0);
  st.ghost_fresh[static_cast<size_t>(st.position)] = 1;
  {
    ScopedEvent e("NeighbourSearch");
    st.neighbors = NeighborList{};  // free the old lists first: they are most of the memory
    std::vector<double>().swap(st.reference_position);
    st.neighbors = build_neighbor_list(st.particles.field(st.position), st.particles.n_owned(), st.particles.ids(), width);
  }
  const double* x = st.particles.data(st.position);
  st.reference_position.assign(x, x + 3 * st.particles.n_owned());
  st.needs_rebuild = false;
  partition_lists(st);
  ++statistics_.neighbor_builds;
}

void Engine::update_ghosts(Species s, std::span<const FieldId> fields) {
  SpeciesState& st = state(s);
  std::vector<FieldId> stale;
  for (FieldId f : fields) {
    if (!st.particles.fields().spec(f).has(kGhosted))
      throw std::logic_error("field '" + st.particles.fields().spec(f).name + "' is read from neighbours but not ghosted");
    if (!st.ghost_fresh[static_cast<size_t>(f)] && std::find(stale.begin(), stale.end(), f) == stale.end())
      stale.push_back(f);
  }
  // Every rank holds the same freshness flags (they change only in collective calls), so
  // every rank takes part in the same forward exchanges.
  if (stale.empty()) return;
  st.halo.forward(st.particles, stale);
  for (FieldId f : stale) st.ghost_fresh[static_cast<size_t>(f)] = 1;
  // Fresh ghost positions: the positions moved since the last partition.
  if (std::find(stale.begin(), stale.end(), st.position) != stale.end()) partition_lists(st);
}

void Engine::partition_lists(SpeciesState& st) {
  // The film passes loop over the candidates inside the support only (NeighborList::within).
  // The film species only: its every loop tests the support distance the way the partition does.
  if (st.particles.species() != Species::kFilm) return;
  if (st.needs_rebuild || st.neighbors.n_particles() != st.particles.n_owned()) return;
  ScopedEvent event("NeighbourPartition");
  partition_active(st.neighbors, st.particles.data(st.position), st.particles.ids(), st.support);
}

void Engine::mark_written(Species s, std::span<const FieldId> fields) {
  SpeciesState& st = state(s);
  if (!fields.empty()) ++st.version;
  for (FieldId f : fields) st.ghost_fresh[static_cast<size_t>(f)] = 0;
}

void Engine::positions_moved(Species s) {
  SpeciesState& st = state(s);
  ++st.version;
  st.ghost_fresh[static_cast<size_t>(st.position)] = 0;
  // Largest displacement since the last rebuild; the lists stay valid while it is below
  // half the skin (two particles approaching each other close at most the whole skin).
  double local_max2 = 0;
  const double* x = st.particles.data(st.position);
  const bool same_particles = st.reference_position.size() == 3 * st.particles.n_owned();
  if (same_particles) {
    for (size_t i = 0; i < st.particles.n_owned(); ++i) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = x[3 * i + k] - st.reference_position[3 * i + k];
        d2 += d * d;
      }
      local_max2 = std::max(local_max2, d2);
    }
  }
  // One reduction for both: whether some rank must rebuild, and the largest move.
  double reduced[2] = {(!same_particles || st.needs_rebuild || !std::isfinite(local_max2)) ? 1.0 : 0.0, local_max2};
  MPI_Allreduce(MPI_IN_PLACE, reduced, 2, MPI_DOUBLE, MPI_MAX, comm_);
  const bool flag = reduced[0] > 0;
  const double max_move = std::sqrt(reduced[1]);
  const double half_skin = 0.5 * settings_.skin_fraction * st.support;
  if (flag || max_move > half_skin) {
    const std::uint64_t rebalances_before = statistics_.rebalances;
    if (step_ >= last_rebalance_check_ + settings_.rebalance_check_interval) maybe_rebalance();
    if (statistics_.rebalances == rebalances_before) rebuild(st);  // a rebalance rebuilt every species
    return;
  }
  const FieldId fields[] = {st.position};
  update_ghosts(s, fields);
}

void Engine::maybe_rebalance() {
  last_rebalance_check_ = step_;
  // Cost of a rank: particles plus neighbour pairs, the work of every gather loop.
  double local = 0;
  for (auto& sp : species_)
    if (sp) local += static_cast<double>(sp->particles.n_owned() + sp->neighbors.total());
  double total = 0, largest = 0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, comm_);
  MPI_Allreduce(&local, &largest, 1, MPI_DOUBLE, MPI_MAX, comm_);
  int size = decomposition_.size();
  statistics_.imbalance = total > 0 ? largest / (total / size) : 1.0;
  if (statistics_.imbalance > settings_.rebalance_threshold) rebalance();
}

void Engine::rebalance() {
  ScopedEvent event("Rebalance");
  // Positions and weights of all species' owned particles; the weight of a particle is
  // 1 + its neighbour count when lists exist (integers, so the cuts are exact).
  {
    // Scoped: freed before the rebuild below, whose lists set the peak memory.
    size_t n = 0;
    for (auto& sp : species_)
      if (sp) n += sp->particles.n_owned();
    std::vector<double> positions;
    std::vector<std::uint64_t> weights;
    positions.reserve(3 * n);
    weights.reserve(n);
    for (auto& sp : species_) {
      if (!sp) continue;
      sp->particles.drop_ghosts();
      const double* x = sp->particles.data(sp->position);
      const bool lists_valid = sp->neighbors.n_particles() == sp->particles.n_owned();
      for (size_t i = 0; i < sp->particles.n_owned(); ++i) {
        positions.insert(positions.end(), x + 3 * i, x + 3 * i + 3);
        weights.push_back(1 + (lists_valid ? sp->neighbors.count(i) : 0));
      }
    }
    decomposition_.build(positions, weights);
  }
  ++statistics_.rebalances;
  for (auto& sp : species_)
    if (sp) rebuild(*sp);
}

void Engine::sum(std::span<ExactAccumulator> accumulators) { allreduce_accumulators(comm_, accumulators); }

double Engine::max(double local) {
  double result = local;
  MPI_Allreduce(&local, &result, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return result;
}

double Engine::min(double local) {
  double result = local;
  MPI_Allreduce(&local, &result, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return result;
}

}  // namespace tfsph
