#include "scenes/film_scene.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/random.hpp"
#include "film/film_solver.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "geometry/mesh_sampling.hpp"
#include "geometry/perlin_noise.hpp"
#include "geometry/triangle_mesh.hpp"
#include "io/interference_colour.hpp"
#include "scenes/rim_scenes.hpp"

namespace tfsph {

void FilmSceneParticles::add(const std::array<double, 3>& x, const std::array<double, 3>& n, double volume,
                             const std::array<double, 3>& u, double rim, double half_mass, double advected_height) {
  position.insert(position.end(), x.begin(), x.end());
  normal.insert(normal.end(), n.begin(), n.end());
  velocity.insert(velocity.end(), u.begin(), u.end());
  half_volume.push_back(volume);
  boundary.push_back(rim);
  mass.push_back(half_mass);
  h_adv.push_back(advected_height);
}

namespace {

void add_particle(FilmSceneParticles& s, const std::array<double, 3>& x, const std::array<double, 3>& n, double volume,
                  const std::array<double, 3>& u = {0, 0, 0}) {
  s.add(x, n, volume, u);
}

// A square lattice of spacing dx over [-L/2, L/2]² (flat) or inside radius R − dx/2 (disk),
// jittered by the counter-based generator keyed by the lattice index.
void lattice(const Deck& deck, FilmSceneParticles& s, bool disk) {
  const auto c = deck.vector3("scene.center");
  const double h0 = deck.real("film.rest_half_thickness");
  const double radius = deck.real("scene.radius"), size = deck.real("scene.size");
  const double area = disk ? M_PI * radius * radius : size * size;
  double dx = deck.real("scene.spacing");
  const auto n_requested = deck.integer("scene.film_particles");
  if (dx == 0) {
    if (n_requested <= 0) throw Error(deck.origin("scene.film_particles") + ": give scene.spacing or scene.film_particles > 0");
    dx = std::sqrt(area / static_cast<double>(n_requested));
  }
  const double extent = disk ? radius : 0.5 * size;
  const long long half = static_cast<long long>(std::floor(extent / dx));
  if (half < 2 || half > 20000) throw Error(deck.origin("scene.spacing") + ": spacing gives an unusable lattice");
  const double jitter = deck.real("scene.jitter");
  const double bump = deck.real("scene.bump_amplitude"), width = deck.real("scene.bump_width");
  const double rate = deck.real("scene.centripetal_rate"), inner = deck.real("scene.centripetal_radius") * radius;
  CounterRandom random(static_cast<std::uint64_t>(deck.integer("run.seed")));
  for (long long j = -half; j <= half; ++j)
    for (long long i = -half; i <= half; ++i) {
      const std::uint64_t key = static_cast<std::uint64_t>((j + half) * (2 * half + 1) + (i + half));
      double px = static_cast<double>(i) * dx, py = static_cast<double>(j) * dx;
      if (jitter > 0) {
        px += jitter * dx * (2 * random.uniform(key, 0, RandomStream::kInitialJitter, 0) - 1);
        py += jitter * dx * (2 * random.uniform(key, 0, RandomStream::kInitialJitter, 1) - 1);
      }
      const double r = std::hypot(px, py);
      if (disk && r > radius - 0.5 * dx) continue;
      if (!disk && (std::fabs(px) > 0.5 * size || std::fabs(py) > 0.5 * size)) continue;
      // A Gaussian bump of the thickness: more volume on the same area.
      const double volume = h0 * dx * dx * (1 + bump * std::exp(-(r * r) / (width * width)));
      std::array<double, 3> u{0, 0, 0};
      if (rate != 0 && r < inner) u = {-rate * px, -rate * py, 0};
      add_particle(s, {c[0] + px, c[1] + py, c[2]}, {0, 0, 1}, volume, u);
    }
  s.spacing = dx;
  s.closed = false;
  s.centre = c;
}

}  // namespace

void FilmSceneParticles::release_particles() {
  for (std::vector<double>* v : {&position, &normal, &velocity, &half_volume, &boundary, &mass, &h_adv})
    std::vector<double>().swap(*v);
  released = true;
}

void add_film_scene_particles(FilmSceneParticles& s, const FilmFields& f, bool bubble, ParticleSet& p, int rank,
                              int size) {
  if (s.released) throw std::logic_error("add_film_scene_particles: the scene's particles were added already");
  const size_t first = static_cast<size_t>(rank), stride = static_cast<size_t>(size);
  p.reserve(p.n_total() + (s.size() > first ? (s.size() - first + stride - 1) / stride : 0));
  for (size_t id = first; id < s.size(); id += stride) {
    const size_t i = p.add_owned(id);
    for (int k = 0; k < 3; ++k) {
      p.data(f.position)[3 * i + k] = s.position[3 * id + k];
      p.data(f.normal)[3 * i + k] = s.normal[3 * id + k];
      p.data(f.velocity)[3 * i + k] = s.velocity[3 * id + k];
    }
    p.data(f.half_volume)[i] = s.half_volume[id];
    p.data(f.bubble)[i] = bubble ? 0.0 : -1.0;
    p.data(f.boundary)[i] = s.boundary[id];
    p.data(f.mass)[i] = s.mass[id];
    p.data(f.h_adv)[i] = s.h_adv[id];
  }
  s.release_particles();
}

FilmSceneParticles make_film_scene_particles(const Deck& deck) {
  FilmSceneParticles s;
  const std::string type = deck.string("scene.type");
  const double h0 = deck.real("film.rest_half_thickness");
  s.centre = deck.vector3("scene.center");
  if (type == "bubble") {
    const auto n = deck.integer("scene.film_particles");
    if (n < 20) throw Error(deck.origin("scene.film_particles") + ": a bubble needs at least 20 particles");
    const double radius = deck.real("scene.radius");
    SurfacePoints points = sample_sphere_even(static_cast<size_t>(n), radius, s.centre.data());
    const double volume = h0 * points.area / static_cast<double>(n);
    for (size_t i = 0; i < points.size(); ++i)
      add_particle(s, {points.position[3 * i], points.position[3 * i + 1], points.position[3 * i + 2]},
                   {points.normal[3 * i], points.normal[3 * i + 1], points.normal[3 * i + 2]}, volume);
    s.spacing = std::sqrt(points.area / static_cast<double>(n));
    s.closed = true;
  } else if (type == "mesh_bubble") {
    const std::string path = deck.path_relative_to_deck("scene.mesh_file");
    TriangleMesh mesh = read_obj(path);
    const double spacing = deck.real("scene.spacing");
    if (!(spacing > 0)) throw Error(deck.origin("scene.spacing") + ": mesh_bubble needs scene.spacing > 0");
    MeshSample sample = sample_mesh(mesh, spacing, static_cast<std::uint64_t>(deck.integer("run.seed")));
    const double volume = h0 * sample.area / static_cast<double>(sample.size());
    std::array<double, 3> centre{0, 0, 0};
    for (size_t i = 0; i < sample.size(); ++i) {
      add_particle(s, {sample.position[3 * i], sample.position[3 * i + 1], sample.position[3 * i + 2]},
                   {sample.normal[3 * i], sample.normal[3 * i + 1], sample.normal[3 * i + 2]}, volume);
      for (int k = 0; k < 3; ++k) centre[k] += sample.position[3 * i + k] / static_cast<double>(sample.size());
    }
    s.spacing = std::sqrt(sample.area / static_cast<double>(sample.size()));
    s.closed = true;
    s.centre = centre;
  } else if (type == "flat_film") {
    lattice(deck, s, false);
  } else if (type == "disk_film") {
    lattice(deck, s, true);
  } else if (type == "rim_disk") {
    make_rim_disk(deck, s);
  } else if (type == "square_frame") {
    make_square_frame(deck, s);
  } else if (type == "catenoid") {
    make_catenoid(deck, s);
  } else if (type == "half_bubble") {
    make_half_bubble(deck, s);
  } else if (type == "hanging_hemisphere") {
    make_hanging_hemisphere(deck, s);
  } else {
    throw Error(deck.origin("scene.type") + ": unknown film scene '" + type + "'");
  }
  apply_perlin_perturbation(deck, s);
  return s;
}

void apply_perlin_perturbation(const Deck& deck, FilmSceneParticles& s) {
  const double av = deck.real("scene.perlin.volume_amplitude"), ad = deck.real("scene.perlin.density_amplitude");
  if (av == 0.0 && ad == 0.0) return;
  const double f = deck.real("scene.perlin.frequency"), rho = deck.real("film.density");
  const auto seed = static_cast<std::uint64_t>(deck.integer("run.seed"));
  const PerlinNoise volume_noise(seed, 0), density_noise(seed, 1);
  for (size_t i = 0; i < s.size(); ++i) {
    const double* x = &s.position[3 * i];
    s.half_volume[i] *= 1.0 + av * volume_noise(f * x[0], f * x[1], f * x[2]);
    const double m = s.mass[i] > 0 ? s.mass[i] : rho * s.half_volume[i];
    s.mass[i] = m * (1.0 + ad * density_noise(f * x[0], f * x[1], f * x[2]));
  }
}

namespace {

class FilmScenePhysics final : public Physics {
 public:
  explicit FilmScenePhysics(const Deck& deck)
      : solver_(deck), scene_(make_film_scene_particles(deck)), colour_(colour_settings_from_deck(deck)) {}

  bool uses_species(Species s) const override { return s == Species::kFilm; }
  void declare_fields(Species, FieldRegistry& registry) override {
    solver_.declare_fields(registry);
    attach_film_colour(registry, colour_);
  }
  double support_radius(Species) const override { return solver_.params().kernel_radius * scene_.spacing; }

  void create_particles(StepContext& context, int rank, int size) override {
    add_film_scene_particles(scene_, solver_.fields(), scene_.closed && solver_.params().closed_bubble,
                             context.particles(Species::kFilm), rank, size);
  }

  void initialize(StepContext& context, bool restart) override {
    if (restart) {
      solver_.load_state(context, restored_state_);
      return;
    }
    FilmSetupOptions options;
    options.spacing = scene_.spacing;
    if (scene_.closed && solver_.params().closed_bubble) options.bubbles.push_back(BubbleInfo{scene_.centre});
    solver_.setup(context, options);
  }

  void begin_step(StepContext& context, double time, std::uint64_t) override { solver_.begin_step(context, time); }
  double stable_dt(StepContext& context) override { return solver_.stable_dt(context); }
  void advance(StepContext& context, double time, double dt, std::uint64_t step) override {
    solver_.advance(context, dt, time, step);
  }

  // thickness_nm, colour and area are computed by the frame writer (computed output fields).

  std::vector<std::string> diagnostic_columns() const override { return solver_.diagnostic_columns(); }
  std::vector<double> diagnostics(StepContext& context) override {
    return solver_.diagnostic_row(solver_.diagnostics(context));
  }

  PhysicsState save_state() const override {
    PhysicsState state;
    solver_.save_state(state);
    return state;
  }
  // Called before the particles are distributed; the solver takes it in initialize().
  void load_state(const PhysicsState& state) override { restored_state_ = state; }

 private:
  FilmSolver solver_;
  FilmSceneParticles scene_;
  ColourTable colour_;
  PhysicsState restored_state_;
};

}  // namespace

ColourSettings colour_settings_from_deck(const Deck& deck) {
  ColourSettings s;
  s.exposure = deck.real("output.colour.exposure");
  s.clip = parse_clip_mode(deck.string("output.colour.clipping"));
  s.n_film = deck.real("output.colour.n_film");
  s.n_out = deck.real("output.colour.n_out");
  s.incidence_deg = deck.real("output.colour.incidence_angle");
  validate_colour_settings(s);
  return s;
}

void attach_film_colour(FieldRegistry& registry, const ColourTable& table) {
  const FieldId h_adv = registry.require("h_adv");
  const ComputedFieldId colour = registry.find_computed("colour");
  if (colour.index < 0) fail("attach_film_colour: the registry has no computed field 'colour'");
  registry.set_compute(colour, [h_adv, &table](const ParticleSet& p, size_t first, size_t count, double* out) {
    const double* a = p.data(h_adv) + first;
    for (size_t i = 0; i < count; ++i) {
      const std::array<double, 3> c = table.lookup(thickness_nm_of(a[i]));
      out[3 * i] = c[0];
      out[3 * i + 1] = c[1];
      out[3 * i + 2] = c[2];
    }
  });
}

std::unique_ptr<Physics> make_film_scene(const Deck& deck) { return std::make_unique<FilmScenePhysics>(deck); }

}  // namespace tfsph
