#include "scenes/bulk_scene.hpp"

#include <cmath>

#include "bulk/bulk_solver.hpp"
#include "core/error.hpp"

namespace tfsph {

BulkBlock bulk_block_from_deck(const Deck& deck) {
  BulkBlock b;
  b.centre = deck.vector3("scene.bulk.center");
  b.spacing = deck.real("scene.bulk.spacing");
  const double edge = deck.real("scene.bulk.edge_length");
  const double count = std::round(edge / b.spacing);
  if (!(count >= 2 && count <= 1000))
    throw Error(deck.origin("scene.bulk.spacing") + ": scene.bulk.edge_length / scene.bulk.spacing = " +
                std::to_string(edge / b.spacing) + " particles per edge; it must be in [2, 1000]");
  b.per_edge = static_cast<long long>(count);
  b.jitter = deck.real("scene.jitter");
  b.seed = static_cast<std::uint64_t>(deck.integer("run.seed"));
  return b;
}

namespace {

class BulkBlockPhysics final : public Physics {
 public:
  explicit BulkBlockPhysics(const Deck& deck) : solver_(deck), block_(bulk_block_from_deck(deck)) {}

  bool uses_species(Species s) const override { return s == Species::kBulk; }
  void declare_fields(Species, FieldRegistry& registry) override { solver_.declare_fields(registry); }
  double support_radius(Species) const override { return solver_.params().kernel_radius * block_.spacing; }

  void create_particles(StepContext& context, int rank, int size) override {
    ParticleSet& p = context.particles(Species::kBulk);
    const BulkFields& f = solver_.fields();
    for (std::uint64_t k = static_cast<std::uint64_t>(rank); k < block_.size(); k += static_cast<std::uint64_t>(size)) {
      const size_t i = p.add_owned(kFirstBulkId + k);
      const std::array<double, 3> x = block_.position(k);
      for (int c = 0; c < 3; ++c) p.data(f.position)[3 * i + c] = x[c];
    }
  }

  void initialize(StepContext& context, bool restart) override {
    if (restart) solver_.load_state(context, restored_state_);
    else solver_.setup(context, BulkSetupOptions{block_.spacing});
  }

  double stable_dt(StepContext& context) override { return solver_.stable_dt(context); }
  void advance(StepContext& context, double time, double dt, std::uint64_t step) override {
    solver_.advance(context, dt, time, step);
  }

  std::vector<std::string> diagnostic_columns() const override { return solver_.diagnostic_columns(); }
  std::vector<double> diagnostics(StepContext& context) override {
    return solver_.diagnostic_row(solver_.diagnostics(context));
  }
  PhysicsState save_state() const override {
    PhysicsState state;
    solver_.save_state(state);
    return state;
  }
  void load_state(const PhysicsState& state) override { restored_state_ = state; }

 private:
  BulkSolver solver_;
  BulkBlock block_;
  PhysicsState restored_state_;
};

}  // namespace

std::unique_ptr<Physics> make_bulk_scene(const Deck& deck) { return std::make_unique<BulkBlockPhysics>(deck); }

}  // namespace tfsph
