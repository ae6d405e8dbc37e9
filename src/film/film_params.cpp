#include "film/film_params.hpp"

#include <cmath>
#include <string>

#include "boundary/solids_from_deck.hpp"
#include "config/deck.hpp"
#include "core/error.hpp"

namespace tfsph {

FilmParams film_params_from_deck(const Deck& deck) {
  FilmParams p;
  p.density = deck.real("film.density");
  p.viscosity = deck.real("film.viscosity");
  p.gamma0 = deck.real("film.gamma0");
  p.gamma_a = deck.real("film.gamma_a");
  p.surfactant_diffusivity = deck.real("film.surfactant_diffusivity");
  p.initial_surfactant = deck.real("film.initial_surfactant");
  p.rest_half_thickness = deck.real("film.rest_half_thickness");
  p.alpha_h = deck.real("film.alpha_h");
  p.alpha_k = deck.real("film.alpha_k");
  p.alpha_d = deck.real("film.alpha_d");
  p.kernel_radius = deck.real("film.kernel_radius");
  p.neighbor_normal_dot = deck.real("film.neighbor_normal_dot");
  p.tangential_terms = deck.boolean("film.tangential_terms");
  p.gravity = deck.vector3("film.gravity");
  p.normal_damping = deck.real("film.normal_damping");
  p.closed_bubble = deck.boolean("film.closed_bubble");
  p.edge_tension = deck.boolean("film.edge_tension");
  p.edge_threshold = deck.real("film.edge_threshold");
  p.ambient_pressure = deck.real("film.ambient_pressure");
  p.advected_height_blend_rate = deck.real("film.advected_height_blend_rate");
  p.vorticity_confinement = deck.real("film.vorticity_confinement");
  p.vorticity_diffusivity = deck.real("film.vorticity_diffusivity");
  p.vortex_count = deck.integer("film.vortices.count");
  p.vortex_strength = deck.real("film.vortices.strength");
  p.vortex_radius = deck.real("film.vortices.radius");
  p.periodic_amplitude = deck.real("film.periodic_force.amplitude");
  p.periodic_period = deck.real("film.periodic_force.period");
  for (const DeckTable& entry : deck.table("film.impulses")) {
    FilmImpulse impulse;
    impulse.center = entry.vector3("center");
    impulse.radius = entry.real("radius");
    impulse.direction = entry.vector3("direction");
    impulse.acceleration = entry.real("acceleration");
    impulse.start = entry.real("start");
    impulse.end = entry.real("end");
    p.impulses.push_back(impulse);
  }
  p.cfl = deck.real("run.cfl");
  p.max_speed = deck.real("run.max_speed");
  p.seed = static_cast<std::uint64_t>(deck.integer("run.seed"));
  p.solids = solids_from_deck(deck);
  p.boundary.velocity_correction = deck.boolean("film.boundary.velocity_correction");
  p.boundary.wall_margin = deck.real("film.boundary.wall_margin");
  p.boundary.compensation = deck.boolean("film.boundary.compensation");
  p.boundary.near_wall_difference = deck.string("film.boundary.near_wall_gradient") == "difference";
  p.boundary.near_wall_distance = deck.real("film.boundary.near_wall_distance");
  p.reseeding.enabled = deck.boolean("film.reseeding.enabled");
  p.reseeding.threshold = deck.real("film.reseeding.threshold");
  p.reseeding.probability = deck.real("film.reseeding.probability");
  p.reseeding.perturbation = deck.real("film.reseeding.perturbation");
  p.reseeding.interval = deck.real("film.reseeding.interval");
  // The two reseeding rules of validate_film_params, here with the deck position of the key.
  if (p.reseeding.enabled && p.solids.empty())
    fail(deck.origin("film.reseeding.enabled") +
         ": film.reseeding.enabled is true but 'boundaries' is empty; reseeding fills gaps at the rims of solids");
  if (p.reseeding.enabled && !(p.reseeding.threshold > p.boundary.wall_margin + 0.5))
    fail(deck.origin("film.reseeding.threshold") + ": film.reseeding.threshold (" +
         std::to_string(p.reseeding.threshold) + " spacings) must exceed film.boundary.wall_margin + 0.5 (" +
         std::to_string(p.boundary.wall_margin + 0.5) + " spacings) when reseeding is on");
  validate_film_params(p);
  return p;
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) fail("film parameters: " + what);
}

bool finite3(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

void validate_film_params(const FilmParams& p) {
  require(std::isfinite(p.density) && p.density > 0, "film.density must be > 0 (kg/m³)");
  require(std::isfinite(p.viscosity) && p.viscosity >= 0, "film.viscosity must be >= 0 (Pa·s)");
  require(std::isfinite(p.gamma0) && p.gamma0 > 0, "film.gamma0 must be > 0 (N/m)");
  require(std::isfinite(p.gamma_a) && p.gamma_a >= 0, "film.gamma_a must be >= 0 (N/m)");
  require(std::isfinite(p.surfactant_diffusivity) && p.surfactant_diffusivity >= 0,
          "film.surfactant_diffusivity must be >= 0 (m²/s)");
  require(std::isfinite(p.initial_surfactant) && p.initial_surfactant >= 0, "film.initial_surfactant must be >= 0");
  require(p.gamma0 - p.gamma_a * p.initial_surfactant > 0,
          "film.gamma0 − film.gamma_a × film.initial_surfactant must stay > 0 (the surface tension of the film)");
  require(std::isfinite(p.rest_half_thickness) && p.rest_half_thickness > 0, "film.rest_half_thickness must be > 0 (m)");
  require(std::isfinite(p.alpha_h) && p.alpha_h >= 0, "film.alpha_h must be >= 0");
  require(std::isfinite(p.alpha_k) && p.alpha_k >= 0, "film.alpha_k must be >= 0");
  require(std::isfinite(p.alpha_d) && p.alpha_d >= 0, "film.alpha_d must be >= 0");
  require(std::isfinite(p.kernel_radius) && p.kernel_radius >= 1, "film.kernel_radius must be >= 1 (spacings)");
  require(p.neighbor_normal_dot >= -1 && p.neighbor_normal_dot <= 1, "film.neighbor_normal_dot must be in [-1, 1]");
  require(finite3(p.gravity), "film.gravity must be finite");
  require(p.edge_threshold >= 0 && p.edge_threshold <= 1, "film.edge_threshold must be in [0, 1]");
  require(std::isfinite(p.ambient_pressure) && p.ambient_pressure >= 0, "film.ambient_pressure must be >= 0 (Pa)");
  require(std::isfinite(p.advected_height_blend_rate) && p.advected_height_blend_rate >= 0,
          "film.advected_height_blend_rate must be >= 0 (1/s)");
  require(std::isfinite(p.vorticity_confinement) && p.vorticity_confinement >= 0,
          "film.vorticity_confinement must be >= 0");
  require(std::isfinite(p.vorticity_diffusivity) && p.vorticity_diffusivity >= 0,
          "film.vorticity_diffusivity must be >= 0 (m²/s)");
  require(p.vortex_count >= 0, "film.vortices.count must be >= 0");
  require(std::isfinite(p.vortex_strength), "film.vortices.strength must be finite");
  require(std::isfinite(p.vortex_radius) && p.vortex_radius >= 0, "film.vortices.radius must be >= 0 (m)");
  require(p.vortex_count == 0 || p.vortex_strength == 0 || p.vortex_radius > 0,
          "film.vortices.radius must be > 0 when vortices are seeded");
  require(std::isfinite(p.periodic_amplitude), "film.periodic_force.amplitude must be finite");
  require(std::isfinite(p.periodic_period) && p.periodic_period > 0, "film.periodic_force.period must be > 0 (s)");
  for (size_t k = 0; k < p.impulses.size(); ++k) {
    const FilmImpulse& im = p.impulses[k];
    const std::string name = "film.impulses[" + std::to_string(k) + "]";
    require(finite3(im.center) && finite3(im.direction) && std::isfinite(im.acceleration), name + " must be finite");
    require(im.radius > 0, name + ".radius must be > 0 (m)");
    require(im.start >= 0 && im.end > im.start, name + " needs 0 <= start < end");
  }
  require(std::isfinite(p.cfl) && p.cfl > 0 && p.cfl <= 1, "run.cfl must be in (0, 1]");
  require(std::isfinite(p.max_speed) && p.max_speed > 0, "run.max_speed must be > 0 (m/s)");
  for (const ImplicitSolid& solid : p.solids) validate_solid(solid);
  const FilmBoundarySettings& b = p.boundary;
  require(std::isfinite(b.wall_margin) && b.wall_margin >= 0, "film.boundary.wall_margin must be >= 0 (spacings)");
  require(std::isfinite(b.near_wall_distance) && b.near_wall_distance >= 0,
          "film.boundary.near_wall_distance must be >= 0 (support radii)");
  const FilmReseedSettings& r = p.reseeding;
  require(std::isfinite(r.threshold) && r.threshold > 0, "film.reseeding.threshold must be > 0 (spacings)");
  require(r.probability >= 0 && r.probability <= 1, "film.reseeding.probability must be in [0, 1]");
  require(std::isfinite(r.perturbation) && r.perturbation >= 0, "film.reseeding.perturbation must be >= 0 (spacings)");
  require(std::isfinite(r.interval) && r.interval >= 0, "film.reseeding.interval must be >= 0 (s)");
  // A child sits at least wall_margin from the wall (pushed out to it; the velocity correction
  // keeps it there), so its own gap is >= wall_margin: without half a spacing between the two, a
  // fresh child can itself count as a gap, and reseeding runs away (a child per rim every step).
  require(!r.enabled || !p.solids.empty(),
          "film.reseeding.enabled needs solids ('boundaries'): reseeding fills gaps at their rims");
  require(!r.enabled || r.threshold > b.wall_margin + 0.5,
          "film.reseeding.threshold must exceed film.boundary.wall_margin + 0.5 (spacings) when reseeding is on");
}

}  // namespace tfsph
