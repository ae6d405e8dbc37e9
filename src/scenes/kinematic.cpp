#include "scenes/kinematic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tfsph {

namespace {

using Vec = std::array<double, 3>;

Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec unit(const Vec& a) {
  double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec{a[0] / n, a[1] / n, a[2] / n} : Vec{0, 0, 1};
}

Vec field_centre(const KinematicParams& p, Species s) {
  if (s == Species::kFilm) return p.centre;
  return {0.5 * (p.box_min[0] + p.box_max[0]), 0.5 * (p.box_min[1] + p.box_max[1]), 0.5 * (p.box_min[2] + p.box_max[2])};
}

// Angular speed about the axis (through the species' centre along angular_velocity) of a point
// at offset r from the centre. Rotation: uniform. Swirl: 2π/T on the axis, falling to half of
// that at the reference radius (sphere radius, or the box's half diagonal); the distance from
// the axis is invariant along a trajectory, so the motion is exact.
double angular_speed(const KinematicParams& p, Species s, const Vec& r) {
  const KinematicField field = s == Species::kFilm ? p.film_field : p.bulk_field;
  if (field == KinematicField::kRotation) return std::sqrt(dot(p.angular_velocity, p.angular_velocity));
  const Vec axis = unit(p.angular_velocity);
  const double along = dot(r, axis);
  const double d2 = std::max(0.0, dot(r, r) - along * along);
  double reference = p.radius;
  if (s == Species::kBulk) {
    Vec half{0.5 * (p.box_max[0] - p.box_min[0]), 0.5 * (p.box_max[1] - p.box_min[1]), 0.5 * (p.box_max[2] - p.box_min[2])};
    reference = std::sqrt(dot(half, half));
  }
  return (2 * M_PI / p.swirl_period) * (1.0 - 0.5 * d2 / (reference * reference));
}

// Rodrigues rotation of r about the unit axis by angle.
Vec rotate(const Vec& r, const Vec& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec k_cross_r = cross(axis, r);
  const double k_dot_r = dot(axis, r);
  Vec out;
  for (int i = 0; i < 3; ++i) out[i] = r[i] * c + k_cross_r[i] * s + axis[i] * k_dot_r * (1 - c);
  return out;
}

}  // namespace

KinematicParams kinematic_params_from_deck(const Deck& deck) {
  KinematicParams p;
  p.film_particles = static_cast<std::uint64_t>(deck.integer("scene.film_particles"));
  p.bulk_particles = static_cast<std::uint64_t>(deck.integer("scene.bulk_particles"));
  p.radius = deck.real("scene.radius");
  p.centre = deck.vector3("scene.center");
  p.angular_velocity = deck.vector3("kinematic.angular_velocity");
  p.box_min = deck.vector3("kinematic.box_min");
  p.box_max = deck.vector3("kinematic.box_max");
  p.film_field = deck.string("kinematic.film_velocity") == "swirl" ? KinematicField::kSwirl : KinematicField::kRotation;
  p.bulk_field = deck.string("kinematic.bulk_velocity") == "swirl" ? KinematicField::kSwirl : KinematicField::kRotation;
  p.swirl_period = deck.real("kinematic.swirl_period");
  p.support_radius = deck.real("kinematic.support_radius");
  p.cfl = deck.real("run.cfl");
  p.seed = static_cast<std::uint64_t>(deck.integer("run.seed"));
  for (int k = 0; k < 3; ++k)
    if (!(p.box_max[k] > p.box_min[k]))
      throw Error(deck.origin("kinematic.box_max") + ": 'kinematic.box_max' must exceed 'kinematic.box_min' in every component");
  if (std::sqrt(dot(p.angular_velocity, p.angular_velocity)) == 0 &&
      (p.film_field == KinematicField::kRotation || p.bulk_field == KinematicField::kRotation))
    throw Error(deck.origin("kinematic.angular_velocity") + ": 'kinematic.angular_velocity' must not be zero");
  return p;
}

std::array<double, 3> kinematic_initial_position(const KinematicParams& p, Species s, std::uint64_t id) {
  if (s == Species::kFilm) {
    // Fibonacci sphere: even spacing, a pure function of the id.
    const double n = static_cast<double>(p.film_particles);
    const double z = 1.0 - (2.0 * static_cast<double>(id) + 1.0) / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = static_cast<double>(id) * M_PI * (3.0 - std::sqrt(5.0));
    return {p.centre[0] + p.radius * rho * std::cos(phi), p.centre[1] + p.radius * rho * std::sin(phi), p.centre[2] + p.radius * z};
  }
  CounterRandom random(p.seed);
  Vec x;
  for (int k = 0; k < 3; ++k)
    x[k] = p.box_min[k] + (p.box_max[k] - p.box_min[k]) * random.uniform(id, 0, RandomStream::kInitialJitter, static_cast<std::uint32_t>(k));
  return x;
}

std::array<double, 3> kinematic_position(const KinematicParams& p, Species s, const std::array<double, 3>& x0, double t) {
  const Vec c = field_centre(p, s);
  const Vec r{x0[0] - c[0], x0[1] - c[1], x0[2] - c[2]};
  const Vec moved = rotate(r, unit(p.angular_velocity), angular_speed(p, s, r) * t);
  return {c[0] + moved[0], c[1] + moved[1], c[2] + moved[2]};
}

bool KinematicPhysics::uses_species(Species s) const {
  return s == Species::kFilm ? p_.film_particles > 0 : p_.bulk_particles > 0;
}

void KinematicPhysics::declare_fields(Species s, FieldRegistry& registry) {
  Ids& ids = ids_[static_cast<size_t>(s)];
  ids.position = registry.declare({"position", 3, kStateField, "m", "position"});
  ids.velocity = registry.declare({"velocity", 3, kStateField, "m/s", "prescribed velocity"});
  ids.neighbour_weight =
      registry.declare({"neighbour_weight", 1, kGhosted | kOutput, "1", "sum of (1 - r^2/H^2)^3 over neighbours within H"});
}

void KinematicPhysics::create_particles(StepContext& context, int rank, int size) {
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!uses_species(s)) continue;
    const std::uint64_t n = s == Species::kFilm ? p_.film_particles : p_.bulk_particles;
    ParticleSet& particles = context.particles(s);
    const Ids& ids = ids_[static_cast<size_t>(s)];
    // Round-robin share by id: independent of the later decomposition.
    for (std::uint64_t id = static_cast<std::uint64_t>(rank); id < n; id += static_cast<std::uint64_t>(size)) {
      const size_t i = particles.add_owned(id);
      const Vec x = kinematic_initial_position(p_, s, id);
      std::copy(x.begin(), x.end(), particles.data(ids.position) + 3 * i);
    }
  }
}

void KinematicPhysics::initialize(StepContext& context, bool restart) {
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!uses_species(s)) continue;
    if (restart) {  // velocity is checkpointed state: recomputing it would differ in the last bit
      update_neighbour_weight(context, s);
      continue;
    }
    ParticleSet& particles = context.particles(s);
    const Ids& ids = ids_[static_cast<size_t>(s)];
    const Vec c = field_centre(p_, s), axis = unit(p_.angular_velocity);
    for (size_t i = 0; i < particles.n_owned(); ++i) {
      const double* x = particles.data(ids.position) + 3 * i;
      const Vec r{x[0] - c[0], x[1] - c[1], x[2] - c[2]};
      const Vec v = cross(axis, r);
      const double w = angular_speed(p_, s, r);
      for (int k = 0; k < 3; ++k) particles.data(ids.velocity)[3 * i + k] = w * v[k];
    }
    update_neighbour_weight(context, s);
  }
}

double KinematicPhysics::stable_dt(StepContext& context) {
  double fastest = 0;
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!uses_species(s)) continue;
    const ParticleSet& particles = context.particles(s);
    const double* v = particles.data(ids_[static_cast<size_t>(s)].velocity);
    for (size_t i = 0; i < particles.n_owned(); ++i)
      fastest = std::max(fastest, std::sqrt(v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]));
  }
  fastest = context.max(fastest);
  return fastest > 0 ? p_.cfl * p_.support_radius / fastest : std::numeric_limits<double>::infinity();
}

void KinematicPhysics::advance(StepContext& context, double /*time*/, double dt, std::uint64_t /*step*/) {
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!uses_species(s)) continue;
    ParticleSet& particles = context.particles(s);
    const Ids& ids = ids_[static_cast<size_t>(s)];
    const Vec c = field_centre(p_, s), axis = unit(p_.angular_velocity);
    double* x = particles.data(ids.position);
    double* v = particles.data(ids.velocity);
    for (size_t i = 0; i < particles.n_owned(); ++i) {
      const Vec r{x[3 * i] - c[0], x[3 * i + 1] - c[1], x[3 * i + 2] - c[2]};
      const double w = angular_speed(p_, s, r);
      const Vec moved = rotate(r, axis, w * dt);
      const Vec u = cross(axis, moved);
      for (int k = 0; k < 3; ++k) {
        x[3 * i + k] = c[k] + moved[k];
        v[3 * i + k] = w * u[k];
      }
    }
    const FieldId written[] = {ids.velocity};
    context.mark_written(s, written);
    context.positions_moved(s);
    update_neighbour_weight(context, s);
  }
}

void KinematicPhysics::update_neighbour_weight(StepContext& context, Species s) {
  const Ids& ids = ids_[static_cast<size_t>(s)];
  Pass pass{"KinematicNeighbourWeight", s, {ids.position}, {ids.neighbour_weight}, [this, s, &ids](StepContext& ctx) {
              ParticleSet& particles = ctx.particles(s);
              const NeighborList& list = ctx.neighbors(s);
              const double* x = particles.data(ids.position);
              double* w = particles.data(ids.neighbour_weight);
              const double h2 = p_.support_radius * p_.support_radius;
              for (size_t i = 0; i < particles.n_owned(); ++i) {
                double sum = 1.0;  // self
                for (std::uint32_t j : list.of(i)) {
                  double d2 = 0;
                  for (int k = 0; k < 3; ++k) d2 += (x[3 * j + k] - x[3 * i + k]) * (x[3 * j + k] - x[3 * i + k]);
                  if (d2 < h2) {
                    const double q = 1 - d2 / h2;
                    sum += q * q * q;
                  }
                }
                w[i] = sum;
              }
            }};
  run_pass(context, pass);
}

std::vector<std::string> KinematicPhysics::diagnostic_columns() const {
  return {"film_mean_neighbour_weight", "bulk_mean_neighbour_weight", "max_speed_m_per_s"};
}

std::vector<double> KinematicPhysics::diagnostics(StepContext& context) {
  std::vector<double> row;
  double fastest = 0;
  for (Species s : {Species::kFilm, Species::kBulk}) {
    if (!uses_species(s)) {
      row.push_back(0);
      continue;
    }
    const ParticleSet& particles = context.particles(s);
    const Ids& ids = ids_[static_cast<size_t>(s)];
    ExactAccumulator sums[2];
    for (size_t i = 0; i < particles.n_owned(); ++i) {
      sums[0].add(particles.data(ids.neighbour_weight)[i]);
      sums[1].add(1.0);
      const double* v = particles.data(ids.velocity) + 3 * i;
      fastest = std::max(fastest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    context.sum(sums);
    row.push_back(sums[1].value() > 0 ? sums[0].value() / sums[1].value() : 0);
  }
  row.push_back(context.max(fastest));
  return row;
}

}  // namespace tfsph
