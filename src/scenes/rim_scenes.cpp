#include "scenes/rim_scenes.hpp"

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "boundary/solids_from_deck.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "geometry/vec3.hpp"

namespace tfsph {

namespace {

using Vec = std::array<double, 3>;
constexpr double kPi = std::numbers::pi;
const double kRowPitch = std::sqrt(3.0) / 2.0;  // hexagonal row spacing / particle spacing

Vec add(const Vec& c, const Vec& a, double sa, const Vec& b, double sb, const Vec& n = {0, 0, 0}, double sn = 0) {
  return {c[0] + sa * a[0] + sb * b[0] + sn * n[0], c[1] + sa * a[1] + sb * b[1] + sn * n[1],
          c[2] + sa * a[2] + sb * b[2] + sn * n[2]};
}

// Orthonormal frame (e1, e2, n) of the film plane / rim axis: n = scene.axis, e1 = the edge
// direction made perpendicular to n, e2 = n × e1.
struct Frame {
  Vec e1, e2, n;
};
Frame scene_frame(const Deck& deck) {
  Frame f;
  f.n = deck.vector3("scene.axis");
  double len = vec3::norm(f.n.data());
  if (!(len > 0)) throw Error(deck.origin("scene.axis") + ": scene.axis must be a non-zero vector");
  for (double& v : f.n) v /= len;
  f.e1 = deck.vector3("scene.edge_direction");
  const double along = vec3::dot(f.e1.data(), f.n.data());
  for (int k = 0; k < 3; ++k) f.e1[static_cast<size_t>(k)] -= along * f.n[static_cast<size_t>(k)];
  len = vec3::norm(f.e1.data());
  if (!(len > 1e-6))
    throw Error(deck.origin("scene.edge_direction") + ": scene.edge_direction must not be parallel to scene.axis");
  for (double& v : f.e1) v /= len;
  vec3::cross(f.n.data(), f.e1.data(), f.e2.data());
  return f;
}

// Δx from scene.spacing, or from scene.film_particles over `area`.
double scene_spacing(const Deck& deck, double area) {
  const double dx = deck.real("scene.spacing");
  if (dx > 0) return dx;
  const auto n = deck.integer("scene.film_particles");
  if (n <= 0) throw Error(deck.origin("scene.film_particles") + ": give scene.spacing or scene.film_particles > 0");
  return std::sqrt(area / static_cast<double>(n));
}

// Fluid lattice points (in-plane coordinates) within `inside(u, v)`, hexagonal or square,
// jittered by scene.jitter with draws keyed by the lattice index; returns the area per point.
template <class Inside>
double planar_lattice(const Deck& deck, double dx, double extent, Inside inside, std::vector<std::array<double, 2>>& out) {
  const bool hex = deck.string("scene.lattice") == "hexagonal";
  const double dy = hex ? kRowPitch * dx : dx;
  const long long nx = static_cast<long long>(std::ceil(extent / dx)) + 1;
  const long long ny = static_cast<long long>(std::ceil(extent / dy)) + 1;
  if (nx > 20000 || nx < 2) throw Error(deck.origin("scene.spacing") + ": spacing gives an unusable lattice");
  const double jitter = deck.real("scene.jitter");
  const CounterRandom random(static_cast<std::uint64_t>(deck.integer("run.seed")));
  for (long long j = -ny; j <= ny; ++j)
    for (long long i = -nx; i <= nx; ++i) {
      double u = (static_cast<double>(i) + (hex && (j & 1) ? 0.5 : 0.0)) * dx, v = static_cast<double>(j) * dy;
      if (!inside(u, v)) continue;
      if (jitter > 0) {
        const auto key = static_cast<std::uint64_t>((j + ny) * (2 * nx + 1) + (i + nx));
        u += jitter * dx * (2 * random.uniform(key, 0, RandomStream::kInitialJitter, 0) - 1);
        v += jitter * dx * (2 * random.uniform(key, 0, RandomStream::kInitialJitter, 1) - 1);
      }
      out.push_back({u, v});
    }
  return dx * dy;
}

// scene.rim_rows, refused where the solver assumes one row: the clone-stamp compensation mirrors
// about a single rim row and every rim particle with a fluid neighbour may reseed
// (film/film_solver.hpp), so with walls a band of rows needs both off.
long long rim_rows(const Deck& deck) {
  const long long rows = deck.integer("scene.rim_rows");
  if (rows > 1 && !solids_from_deck(deck).empty()) {
    const char* on = deck.boolean("film.boundary.compensation") ? "film.boundary.compensation"
                     : deck.boolean("film.reseeding.enabled")   ? "film.reseeding.enabled"
                                                                 : nullptr;
    if (on)
      throw Error(deck.origin("scene.rim_rows") + ": scene.rim_rows = " + std::to_string(rows) + " with boundaries needs " +
                  on + " = false (the compensation and the reseeding assume one rim row)");
  }
  return rows;
}

// The deck's `boundaries` entry k must be the solid the scene's rim particles are fixed to: its
// type, centre, axis (either sign) and radius as the scene's geometry. No table: rims without
// walls (fixed particles only), allowed.
void check_solid(const Deck& deck, size_t k, SolidType type, const char* type_name, const Vec& centre,
                 const Vec& axis, double radius) {
  const std::vector<ImplicitSolid> solids = solids_from_deck(deck);
  if (solids.empty()) return;
  const std::string scene = deck.string("scene.type");
  const std::string where = deck.origin("scene.type") + ": scene " + scene + " needs boundaries[" + std::to_string(k) + "]";
  if (solids.size() <= k) throw Error(where + " (a " + type_name + "), but the table has " + std::to_string(solids.size()));
  const ImplicitSolid& b = solids[k];
  const double tol = 1e-9 * std::max(1.0, radius);
  double d[3];
  vec3::sub(b.center.data(), centre.data(), d);
  // A plane's point may be anywhere in the plane: only its offset along the axis counts.
  const double offset = type == SolidType::kPlane ? std::fabs(vec3::dot(d, axis.data())) : vec3::norm(d);
  const bool same = b.type == type && offset <= tol &&
                    std::fabs(std::fabs(vec3::dot(b.axis.data(), axis.data())) - 1.0) <= 1e-9 &&
                    (radius <= 0 || std::fabs(b.radius - radius) <= tol);
  if (!same)
    throw Error(where + " to be a " + type_name + " at the scene's centre, axis and radius (" + std::to_string(radius) +
                " m); " + b.name + " differs");
}

// The seeded interface of the Rayleigh–Taylor disk: the halves meet at height
// η(s) = A √(2/M) Σ_{n=n0..n1} cos(π n s/R + φ_n) along scene.up, s the in-plane coordinate
// across it, M = n1 − n0 + 1 modes, so A is the rms over s; φ_n uniform from run.seed (keyed by
// n, step 1 of the jitter stream, apart from the lattice jitter at step 0).
struct InterfaceModes {
  Vec up{0, 0, 0}, across{0, 0, 0};  // unit, in the film plane
  double amplitude = 0.0, radius = 1.0;
  std::vector<std::pair<double, double>> modes;  // (n, φ_n)
  double displacement(double s) const {
    double eta = 0.0;
    for (const auto& [n, phase] : modes) eta += std::cos(kPi * n * s / radius + phase);
    return modes.empty() ? 0.0 : amplitude * std::sqrt(2.0 / static_cast<double>(modes.size())) * eta;
  }
};
InterfaceModes interface_modes(const Deck& deck, const Frame& fr, const Vec& up, double R) {
  InterfaceModes m;
  m.amplitude = deck.real("scene.interface_amplitude");
  m.radius = R;
  if (m.amplitude == 0.0) return m;
  if (!(m.amplitude < 0.5 * R)) throw Error(deck.origin("scene.interface_amplitude") + ": must be below half the radius");
  vec3::cross(up.data(), fr.n.data(), m.across.data());  // in the film plane, perpendicular to up
  const double len = vec3::norm(m.across.data());
  if (!(len > 1e-6)) throw Error(deck.origin("scene.up") + ": scene.up must not be along scene.axis with an interface_amplitude");
  for (double& v : m.across) v /= len;
  vec3::cross(fr.n.data(), m.across.data(), m.up.data());  // scene.up projected into the plane
  const auto n0 = deck.integer("scene.interface_mode_min"), n1 = deck.integer("scene.interface_mode_max");
  if (n1 < n0) throw Error(deck.origin("scene.interface_mode_max") + ": must be at least scene.interface_mode_min");
  const CounterRandom random(static_cast<std::uint64_t>(deck.integer("run.seed")));
  for (long long n = n0; n <= n1; ++n)
    m.modes.emplace_back(static_cast<double>(n),
                         2 * kPi * random.uniform(static_cast<std::uint64_t>(n), 1, RandomStream::kInitialJitter, 0));
  return m;
}

}  // namespace

void make_rim_disk(const Deck& deck, FilmSceneParticles& s) {
  const Frame fr = scene_frame(deck);
  const Vec c = deck.vector3("scene.center");
  const double R = deck.real("scene.radius"), h0 = deck.real("film.rest_half_thickness");
  const double rho = deck.real("film.density");
  const double dx = scene_spacing(deck, kPi * R * R);
  if (!(dx < 0.25 * R)) throw Error(deck.origin("scene.spacing") + ": rim_disk needs a spacing below R/4");
  std::vector<std::array<double, 2>> points;
  const double inner = R - dx;
  const double cell = planar_lattice(deck, dx, R, [&](double u, double v) { return std::hypot(u, v) <= inner; }, points);
  const double volume = h0 * cell;
  Vec up = deck.vector3("scene.up");
  const double up_len = vec3::norm(up.data());
  if (!(up_len > 0)) throw Error(deck.origin("scene.up") + ": scene.up must be a non-zero vector");
  const double upper_mass = deck.real("scene.upper_density_factor"), lower_height = deck.real("scene.lower_height_factor");
  const InterfaceModes interface = interface_modes(deck, fr, up, R);
  // Fluid and rim particles get the same two-half treatment, so h is continuous at the rim.
  auto place = [&](double u, double v, double rim) {
    const Vec x = add(c, fr.e1, u, fr.e2, v);
    double d[3];
    vec3::sub(x.data(), c.data(), d);
    const bool upper =
        interface.modes.empty() ? vec3::dot(d, up.data()) > 0
                                : vec3::dot(d, interface.up.data()) > interface.displacement(vec3::dot(d, interface.across.data()));
    const double V = upper ? volume : volume * lower_height;
    const double m = upper && upper_mass != 1.0 ? rho * V * upper_mass : 0.0;  // 0: the solver sets ρV
    s.add(x, fr.n, V, {0, 0, 0}, rim, m);
  };
  for (const auto& p : points) place(p[0], p[1], 0.0);
  const auto rows = rim_rows(deck);
  for (long long k = 0; k < rows; ++k) {
    const double r = R + static_cast<double>(k) * kRowPitch * dx;
    const auto count = static_cast<long long>(std::llround(2 * kPi * r / dx));
    const double offset = (k & 1) ? 0.5 : 0.0;
    for (long long q = 0; q < count; ++q) {
      const double theta = 2 * kPi * (static_cast<double>(q) + offset) / static_cast<double>(count);
      place(r * std::cos(theta), r * std::sin(theta), 1.0);
    }
  }
  check_solid(deck, 0, SolidType::kCircularRim, "circular_rim", c, fr.n, R);
  s.spacing = dx;
  s.closed = false;
  s.centre = c;
}

void make_square_frame(const Deck& deck, FilmSceneParticles& s) {
  const Frame fr = scene_frame(deck);
  const Vec c = deck.vector3("scene.center");
  const double L = deck.real("scene.size"), h0 = deck.real("film.rest_half_thickness");
  const double dx = scene_spacing(deck, L * L);
  if (!(dx < 0.125 * L)) throw Error(deck.origin("scene.spacing") + ": square_frame needs a spacing below side/8");
  const double inner = 0.5 * L - dx;
  std::vector<std::array<double, 2>> points;
  const double cell = planar_lattice(
      deck, dx, 0.5 * L, [&](double u, double v) { return std::fabs(u) <= inner && std::fabs(v) <= inner; }, points);
  const double volume = h0 * cell;
  for (const auto& p : points) s.add(add(c, fr.e1, p[0], fr.e2, p[1]), fr.n, volume);
  // Rim squares of half-side a: each edge split into round(2a/Δx) segments, one particle at the
  // start of each, so the corners appear once.
  const auto rows = rim_rows(deck);
  for (long long k = 0; k < rows; ++k) {
    const double a = 0.5 * L + static_cast<double>(k) * dx;
    const auto segments = static_cast<long long>(std::llround(2 * a / dx));
    const double step = 2 * a / static_cast<double>(segments);
    const double corner[4][2] = {{-a, -a}, {a, -a}, {a, a}, {-a, a}};
    const double dir[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for (int e = 0; e < 4; ++e)
      for (long long q = 0; q < segments; ++q) {
        const double t = static_cast<double>(q) * step;
        s.add(add(c, fr.e1, corner[e][0] + t * dir[e][0], fr.e2, corner[e][1] + t * dir[e][1]), fr.n, volume,
              {0, 0, 0}, 1.0);
      }
  }
  check_solid(deck, 0, SolidType::kSquareFrame, "square_frame", c, fr.n, 0.5 * L);
  s.spacing = dx;
  s.closed = false;
  s.centre = c;
}

void make_catenoid(const Deck& deck, FilmSceneParticles& s) {
  const Frame fr = scene_frame(deck);
  const Vec c = deck.vector3("scene.center");
  const double R = deck.real("scene.radius"), d = deck.real("scene.separation");
  const double h0 = deck.real("film.rest_half_thickness");
  const double dx0 = scene_spacing(deck, 2 * kPi * R * d);
  const auto around = static_cast<long long>(std::llround(2 * kPi * R / dx0));
  if (around < 12) throw Error(deck.origin("scene.spacing") + ": catenoid needs at least 12 particles around a rim");
  const double dx = 2 * kPi * R / static_cast<double>(around);
  // Rows: the end rows sit exactly on the rims, the pitch is the nearest to √3/2 Δx that fits.
  const auto intervals = std::max<long long>(2, std::llround(d / (kRowPitch * dx)));
  const double pitch = d / static_cast<double>(intervals);
  const double volume = h0 * dx * pitch;
  const auto rows = rim_rows(deck);
  const double jitter = deck.real("scene.jitter");
  const CounterRandom random(static_cast<std::uint64_t>(deck.integer("run.seed")));
  for (long long j = -(rows - 1); j <= intervals + rows - 1; ++j) {
    const double rim = j <= 0 ? 1.0 : (j >= intervals ? 2.0 : 0.0);
    const double z = -0.5 * d + static_cast<double>(j) * pitch;
    for (long long q = 0; q < around; ++q) {
      double theta = 2 * kPi * (static_cast<double>(q) + ((j & 1) ? 0.5 : 0.0)) / static_cast<double>(around);
      double zz = z;
      if (rim == 0.0 && jitter > 0) {
        const auto key = static_cast<std::uint64_t>((j + rows) * around + q);
        theta += jitter * dx / R * (2 * random.uniform(key, 0, RandomStream::kInitialJitter, 0) - 1);
        zz += jitter * pitch * (2 * random.uniform(key, 0, RandomStream::kInitialJitter, 1) - 1);
      }
      const Vec radial = add({0, 0, 0}, fr.e1, std::cos(theta), fr.e2, std::sin(theta));
      s.add(add(c, radial, R, fr.n, zz), radial, volume, {0, 0, 0}, rim);
    }
  }
  check_solid(deck, 0, SolidType::kCircularRim, "circular_rim", add(c, fr.n, -0.5 * d, fr.n, 0), fr.n, R);
  check_solid(deck, 1, SolidType::kCircularRim, "circular_rim", add(c, fr.n, 0.5 * d, fr.n, 0), fr.n, R);
  s.spacing = dx;
  s.closed = false;
  s.centre = c;
}

void make_half_bubble(const Deck& deck, FilmSceneParticles& s) {
  const Frame fr = scene_frame(deck);
  const Vec c = deck.vector3("scene.center");
  const double R = deck.real("scene.radius"), h0 = deck.real("film.rest_half_thickness");
  const double dx = scene_spacing(deck, 2 * kPi * R * R);  // film_particles counts the hemisphere
  const auto n_sphere = static_cast<size_t>(std::llround(4 * kPi * R * R / (dx * dx)));
  if (n_sphere < 80) throw Error(deck.origin("scene.film_particles") + ": half_bubble needs at least 40 particles");
  const double origin[3] = {0, 0, 0};
  const SurfacePoints sphere = sample_sphere_even(n_sphere, 1.0, origin);
  const double volume = h0 * 4 * kPi * R * R / static_cast<double>(n_sphere);
  const bool mirror = deck.boolean("scene.mirror_closure");
  const double band = (static_cast<double>(rim_rows(deck)) - 0.5) * dx;
  for (size_t i = 0; i < sphere.size(); ++i) {
    const double* p = &sphere.position[3 * i];  // unit sphere, pole along z
    const Vec radial = add({0, 0, 0}, fr.e1, p[0], fr.e2, p[1], fr.n, p[2]);
    const double height = R * p[2];             // above the plane
    if (!mirror && height < -band) continue;
    const double rim = height < 0.5 * dx ? 1.0 : 0.0;
    s.add(add(c, radial, R, {0, 0, 0}, 0), radial, volume, {0, 0, 0}, rim);
  }
  check_solid(deck, 0, SolidType::kPlane, "plane", c, fr.n, 0.0);
  s.spacing = std::sqrt(4 * kPi * R * R / static_cast<double>(n_sphere));
  s.closed = true;
  s.centre = c;
}

void make_hanging_hemisphere(const Deck& deck, FilmSceneParticles& s) {
  // The lower hemisphere (along −scene.axis) of a sphere of radius R about scene.center, hanging
  // from a circular rim on its equator (Fig. 14, dripping): particles within Δx/2 of the equator
  // and above it (scene.rim_rows − 1 more rows) are fixed to solid 0. An open film: no gas.
  const Frame fr = scene_frame(deck);
  const Vec c = deck.vector3("scene.center");
  const double R = deck.real("scene.radius"), h0 = deck.real("film.rest_half_thickness");
  const double dx = scene_spacing(deck, 2 * kPi * R * R);  // film_particles counts the hemisphere
  const auto n_sphere = static_cast<size_t>(std::llround(4 * kPi * R * R / (dx * dx)));
  if (n_sphere < 80) throw Error(deck.origin("scene.film_particles") + ": hanging_hemisphere needs at least 40 particles");
  const double origin[3] = {0, 0, 0};
  const SurfacePoints sphere = sample_sphere_even(n_sphere, 1.0, origin);
  const double volume = h0 * 4 * kPi * R * R / static_cast<double>(n_sphere);
  const double band = (static_cast<double>(rim_rows(deck)) - 0.5) * dx;
  for (size_t i = 0; i < sphere.size(); ++i) {
    const double* p = &sphere.position[3 * i];  // unit sphere, pole along z
    const Vec radial = add({0, 0, 0}, fr.e1, p[0], fr.e2, p[1], fr.n, p[2]);
    const double height = R * p[2];             // above the rim's plane
    if (height > band) continue;
    const double rim = height > -0.5 * dx ? 1.0 : 0.0;
    s.add(add(c, radial, R, {0, 0, 0}, 0), radial, volume, {0, 0, 0}, rim);
  }
  check_solid(deck, 0, SolidType::kCircularRim, "circular_rim", c, fr.n, R);
  s.spacing = std::sqrt(4 * kPi * R * R / static_cast<double>(n_sphere));
  s.closed = false;
  s.centre = c;
}

}  // namespace tfsph
