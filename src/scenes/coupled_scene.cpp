#include "scenes/coupled_scene.hpp"

#include <cmath>
#include <numbers>

#include "bulk/bulk_solver.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "film/film_solver.hpp"
#include "io/interference_colour.hpp"
#include "neighbors/cross_neighbors.hpp"
#include "scenes/film_scene.hpp"
#include "transitions/transitions.hpp"

namespace tfsph {

std::vector<double> drop_particle_positions(const Deck& deck) {
  std::vector<double> x;
  const long long count = deck.integer("scene.drops.count");
  if (count == 0) return x;
  const auto c = deck.vector3("scene.center");
  const double R = deck.real("scene.drops.radius"), dx = deck.real("scene.bulk.spacing");
  const double ring = deck.real("scene.drops.ring_radius"), height = deck.real("scene.drops.height");
  const long long half = static_cast<long long>(std::floor(R / dx));
  if (half < 1 || half > 200)
    throw Error(deck.origin("scene.drops.radius") + ": scene.drops.radius / scene.bulk.spacing = " +
                std::to_string(R / dx) + "; it must be in [1, 200]");
  for (long long k = 0; k < count; ++k) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(count);
    const double centre[3] = {c[0] + ring * std::cos(phi), c[1] + ring * std::sin(phi), c[2] + height};
    for (long long iz = -half; iz <= half; ++iz)
      for (long long iy = -half; iy <= half; ++iy)
        for (long long ix = -half; ix <= half; ++ix) {
          const double p[3] = {static_cast<double>(ix) * dx, static_cast<double>(iy) * dx, static_cast<double>(iz) * dx};
          if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] > R * R) continue;
          for (int a = 0; a < 3; ++a) x.push_back(centre[a] + p[a]);
        }
  }
  return x;
}

namespace {

constexpr Species kFilm = Species::kFilm;
constexpr Species kBulk = Species::kBulk;

class CoupledPhysics final : public Physics {
 public:
  explicit CoupledPhysics(const Deck& deck)
      : film_(deck),
        bulk_(deck),
        scene_(make_film_scene_particles(deck)),
        drops_(drop_particle_positions(deck)),
        params_(transition_params_from_deck(deck)),
        colour_(colour_settings_from_deck(deck)),
        bulk_spacing_(deck.real("scene.bulk.spacing")),
        skin_(deck.real("parallel.skin")),
        drop_speed_(deck.real("scene.drops.speed")),
        drop_surfactant_(deck.real("scene.drops.surfactant")),
        drop_mass_(deck.real("scene.drops.particle_mass")),
        pinned_band_(deck.real("scene.pinned_band_width")),
        radius_(deck.real("scene.radius")) {
    const double limit = max_cross_radius(bulk_.params().kernel_radius * bulk_spacing_,
                                          film_.params().kernel_radius * scene_.spacing, skin_);
    if (params_.bulk_to_film && params_.merge_radius * bulk_spacing_ > limit)
      throw Error(deck.origin("transitions.merge_radius") + ": transitions.merge_radius × scene.bulk.spacing = " +
                  std::to_string(params_.merge_radius * bulk_spacing_) + " m exceeds " + std::to_string(limit) +
                  " m, the reach of the film's ghost layer H_f(1 + s/2) − s H_b/2 (neighbors/cross_neighbors.hpp)");
  }

  bool uses_species(Species) const override { return true; }
  void declare_fields(Species s, FieldRegistry& registry) override {
    if (s == kFilm) {
      film_.declare_fields(registry);
      attach_film_colour(registry, colour_);
    } else {
      bulk_.declare_fields(registry);
    }
  }
  double support_radius(Species s) const override {
    return s == kFilm ? film_.params().kernel_radius * scene_.spacing : bulk_.params().kernel_radius * bulk_spacing_;
  }

  void create_particles(StepContext& context, int rank, int size) override {
    {
      ParticleSet& p = context.particles(kFilm);
      const FilmFields& f = film_.fields();
      const size_t first = p.n_owned();
      add_film_scene_particles(scene_, f, scene_.closed && film_.params().closed_bubble, p, rank, size);
      // Rim scenes carry their rim flags (fixed to a solid of `boundaries`); else the pinned band.
      if (pinned_band_ > 0.0)
        for (size_t i = first; i < p.n_owned(); ++i) {
          const double* x = p.data(f.position) + 3 * i;
          double d2 = 0.0;
          for (int k = 0; k < 3; ++k) d2 += (x[k] - scene_.centre[k]) * (x[k] - scene_.centre[k]);
          if (p.data(f.boundary)[i] == 0.0 && std::sqrt(d2) > radius_ - pinned_band_) p.data(f.boundary)[i] = 1.0;
        }
    }
    ParticleSet& p = context.particles(kBulk);
    const BulkFields& f = bulk_.fields();
    const size_t n = drops_.size() / 3;
    for (size_t k = static_cast<size_t>(rank); k < n; k += static_cast<size_t>(size)) {
      const size_t i = p.add_owned(kFirstBulkId + k);
      for (int a = 0; a < 3; ++a) p.data(f.position)[3 * i + a] = drops_[3 * k + a];
      p.data(f.velocity)[3 * i + 2] = -drop_speed_;
      p.data(f.mass)[i] = drop_mass_;  // 0: BulkSolver::setup sets the lattice mass
    }
  }

  void initialize(StepContext& context, bool restart) override {
    if (restart) {
      film_.load_state(context, restored_);
      bulk_.load_state(context, restored_);
      auto get = [&](const char* key) {
        auto it = restored_.scalars.find(key);
        return it == restored_.scalars.end() ? 0.0 : it->second;
      };
      film_to_bulk_ = static_cast<std::uint64_t>(get("transitions.film_to_bulk"));
      bulk_to_film_ = static_cast<std::uint64_t>(get("transitions.bulk_to_film"));
      punctured_ = get("transitions.punctured") != 0.0;
      mass_error_ = get("transitions.mass_error");
      momentum_error_ = get("transitions.momentum_error");
      surfactant_error_ = get("transitions.surfactant_error");
      return;
    }
    FilmSetupOptions options;
    options.spacing = scene_.spacing;
    if (scene_.closed && film_.params().closed_bubble) options.bubbles.push_back(BubbleInfo{scene_.centre});
    film_.setup(context, options);
    bulk_.setup(context, BulkSetupOptions{bulk_spacing_});
    // The drops' surfactant amount: Γ_d over the area m/(2ρ h0) the particle covers as film at h0.
    ParticleSet& p = context.particles(kBulk);
    const BulkFields& f = bulk_.fields();
    const double per_kg = drop_surfactant_ / (2.0 * film_.params().density * film_.params().rest_half_thickness);
    for (size_t i = 0; i < p.n_owned(); ++i) p.data(f.surfactant)[i] = per_kg * p.data(f.mass)[i];
    context.mark_written(kBulk, std::span<const FieldId>(&f.surfactant, 1));
  }

  // The film's step start; the transitions of the last step ran before it, so it sees their film.
  void begin_step(StepContext& context, double time, std::uint64_t) override { film_.begin_step(context, time); }

  double stable_dt(StepContext& context) override {
    // The bulk's limits are those of its spacing whether or not it has particles; with none
    // (before a puncture, after every drop merged) it constrains nothing.
    const double a = film_.stable_dt(context);
    const double b = bulk_.stable_dt(context);
    ExactAccumulator count;
    count.add(static_cast<double>(context.particles(kBulk).n_owned()));
    context.sum(std::span<ExactAccumulator>(&count, 1));
    return count.value() > 0.0 ? std::min(a, b) : a;
  }

  void advance(StepContext& context, double time, double dt, std::uint64_t step) override {
    film_.advance(context, dt, time, step);
    bulk_.advance(context, dt, time, step);
    const bool puncture_now = !punctured_ && params_.puncture.time >= 0.0 && time + dt >= params_.puncture.time;
    CoupledTotals before, after;
    const TransitionCounts counts =
        run_transitions(context, film_, bulk_, params_, skin_, puncture_now, &before, &after, dt, step, time);
    if (puncture_now) {
      film_.open_bubbles(context);
      punctured_ = true;
    }
    // A hole nucleated in a closed bubble opens it too (its gas escapes), puncture or not.
    if (counts.perforated > 0 && !film_.bubbles_opened()) film_.open_bubbles(context);
    if (counts.film_to_bulk + counts.bulk_to_film > 0) {
      film_to_bulk_ += counts.film_to_bulk;
      bulk_to_film_ += counts.bulk_to_film;
      mass_error_ = std::max(mass_error_, std::fabs(after.mass - before.mass));
      double dp = 0.0;
      for (int k = 0; k < 3; ++k) dp = std::max(dp, std::fabs(after.momentum[k] - before.momentum[k]));
      momentum_error_ = std::max(momentum_error_, dp);
      surfactant_error_ = std::max(surfactant_error_, std::fabs((after.film_surfactant + after.bulk_surfactant) -
                                                                (before.film_surfactant + before.bulk_surfactant)));
    }
  }

  // The film's thickness_nm, colour and area are computed by the frame writer (computed output fields).

  std::vector<std::string> diagnostic_columns() const override {
    std::vector<std::string> c = film_.diagnostic_columns();
    for (const auto& b : bulk_.diagnostic_columns()) c.push_back(b);
    for (const char* name : {"transfers_film_to_bulk", "transfers_bulk_to_film", "total_mass_kg", "total_momentum_x_kg_m_s",
                             "total_momentum_y_kg_m_s", "total_momentum_z_kg_m_s", "film_surfactant_amount_m2",
                             "bulk_surfactant_amount_m2", "total_surfactant_amount_m2", "transfer_mass_error_kg",
                             "transfer_momentum_error_kg_m_s", "transfer_surfactant_error_m2"})
      c.push_back(name);
    return c;
  }
  std::vector<double> diagnostics(StepContext& context) override {
    std::vector<double> row = film_.diagnostic_row(film_.diagnostics(context));
    for (double v : bulk_.diagnostic_row(bulk_.diagnostics(context))) row.push_back(v);
    const CoupledTotals t = coupled_totals(context, film_, bulk_);
    for (double v : {static_cast<double>(film_to_bulk_), static_cast<double>(bulk_to_film_), t.mass, t.momentum[0],
                     t.momentum[1], t.momentum[2], t.film_surfactant, t.bulk_surfactant,
                     t.film_surfactant + t.bulk_surfactant, mass_error_, momentum_error_, surfactant_error_})
      row.push_back(v);
    return row;
  }

  PhysicsState save_state() const override {
    PhysicsState state;
    film_.save_state(state);
    bulk_.save_state(state);
    state.scalars["transitions.film_to_bulk"] = static_cast<double>(film_to_bulk_);
    state.scalars["transitions.bulk_to_film"] = static_cast<double>(bulk_to_film_);
    state.scalars["transitions.punctured"] = punctured_ ? 1.0 : 0.0;
    state.scalars["transitions.mass_error"] = mass_error_;
    state.scalars["transitions.momentum_error"] = momentum_error_;
    state.scalars["transitions.surfactant_error"] = surfactant_error_;
    return state;
  }
  void load_state(const PhysicsState& state) override { restored_ = state; }

 private:
  FilmSolver film_;
  BulkSolver bulk_;
  FilmSceneParticles scene_;
  std::vector<double> drops_;
  TransitionParams params_;
  ColourTable colour_;
  double bulk_spacing_, skin_, drop_speed_, drop_surfactant_, drop_mass_, pinned_band_, radius_;
  std::uint64_t film_to_bulk_ = 0, bulk_to_film_ = 0;
  bool punctured_ = false;
  double mass_error_ = 0.0, momentum_error_ = 0.0, surfactant_error_ = 0.0;
  PhysicsState restored_;
};

}  // namespace

std::unique_ptr<Physics> make_coupled_scene(const Deck& deck) { return std::make_unique<CoupledPhysics>(deck); }

}  // namespace tfsph
