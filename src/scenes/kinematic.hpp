#pragma once
// The kinematic scene: film particles on a sphere and bulk particles in a box moved by
// prescribed velocity fields (rigid rotation, or a swirl whose angular speed falls off with the
// distance from the axis). Every particle keeps crossing rank boundaries, and the motion is
// known exactly, which is what the engine's tests need before there is any physics.
#include <array>

#include "config/deck.hpp"
#include "engine/physics.hpp"

namespace tfsph {

enum class KinematicField { kRotation, kSwirl };

struct KinematicParams {
  std::uint64_t film_particles = 0, bulk_particles = 0;
  double radius = 1;                            // film sphere radius [m]
  std::array<double, 3> centre{0, 0, 0};        // film sphere centre [m]
  std::array<double, 3> angular_velocity{0, 0, 1};  // [rad/s]; its direction is the swirl axis
  std::array<double, 3> box_min{-1, -1, -1}, box_max{1, 1, 1};
  KinematicField film_field = KinematicField::kRotation, bulk_field = KinematicField::kSwirl;
  double swirl_period = 2;                      // on the axis [s]
  double support_radius = 0.1;                  // [m]
  double cfl = 0.1;
  std::uint64_t seed = 1;
};

KinematicParams kinematic_params_from_deck(const Deck& deck);

// Exact motion of a particle starting at x0 after time t.
std::array<double, 3> kinematic_position(const KinematicParams& p, Species s, const std::array<double, 3>& x0, double t);
// Initial position of particle `id` of a species (a pure function of the id).
std::array<double, 3> kinematic_initial_position(const KinematicParams& p, Species s, std::uint64_t id);

class KinematicPhysics final : public Physics {
 public:
  explicit KinematicPhysics(KinematicParams params) : p_(params) {}
  bool uses_species(Species s) const override;
  void declare_fields(Species s, FieldRegistry& registry) override;
  double support_radius(Species) const override { return p_.support_radius; }
  void create_particles(StepContext& context, int rank, int size) override;
  void initialize(StepContext& context, bool restart) override;
  double stable_dt(StepContext& context) override;
  void advance(StepContext& context, double time, double dt, std::uint64_t step) override;
  std::vector<std::string> diagnostic_columns() const override;
  std::vector<double> diagnostics(StepContext& context) override;

 private:
  struct Ids {
    FieldId position = -1, velocity = -1, neighbour_weight = -1;
  };
  void update_neighbour_weight(StepContext& context, Species s);
  KinematicParams p_;
  std::array<Ids, 2> ids_;
};

}  // namespace tfsph
