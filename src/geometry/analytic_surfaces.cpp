#include "geometry/analytic_surfaces.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tfsph {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::uint32_t kMaxRejections = 10000;  // acceptance rates here are above 1/3

void reserve(SurfacePoints& s, size_t n) {
  s.position.reserve(3 * n);
  s.normal.reserve(3 * n);
  s.mean_curvature.reserve(n);
  s.edge_distance.reserve(n);
}

void push(SurfacePoints& s, const double x[3], const double n[3], double kappa, double edge) {
  for (int k = 0; k < 3; ++k) s.position.push_back(x[k]);
  for (int k = 0; k < 3; ++k) s.normal.push_back(n[k]);
  s.mean_curvature.push_back(kappa);
  s.edge_distance.push_back(edge);
}

void check_count(size_t n, const char* what) {
  if (n == 0) fail(std::string(what) + ": the number of points must be positive");
  if (n > (size_t{1} << 40)) fail(std::string(what) + ": too many points requested");
}

// Height field y = f(x, z) of Fig. 16 and its derivatives.
struct TrigHeight {
  double f, fx, fz, fxx, fzz, fxz;
};
TrigHeight trig_height(double x, double z) {
  const double s = std::sin(2.0 * x + z), c = std::cos(2.0 * x + z);
  return {0.1 * (3.0 * std::sin(x) + 2.0 * std::cos(z) + 4.0 * s), 0.1 * (3.0 * std::cos(x) + 8.0 * c),
          0.1 * (-2.0 * std::sin(z) + 4.0 * c),                    0.1 * (-3.0 * std::sin(x) - 16.0 * s),
          0.1 * (-2.0 * std::cos(z) - 4.0 * s),                    0.1 * (-8.0 * s)};
}

}  // namespace

double SurfacePoints::mean_spacing() const { return size() ? std::sqrt(area / static_cast<double>(size())) : 0.0; }

AnalyticSurface parse_analytic_surface(std::string_view name) {
  if (name == "sphere") return AnalyticSurface::kSphere;
  if (name == "torus") return AnalyticSurface::kTorus;
  if (name == "trig") return AnalyticSurface::kTrigonometric;
  fail("unknown surface '" + std::string(name) + "': expected sphere, torus or trig");
}

const char* analytic_surface_name(AnalyticSurface surface) {
  switch (surface) {
    case AnalyticSurface::kSphere: return "sphere";
    case AnalyticSurface::kTorus: return "torus";
    case AnalyticSurface::kTrigonometric: return "trig";
  }
  return "?";
}

SurfacePoints sample_random(AnalyticSurface surface, size_t n, std::uint64_t seed) {
  const double origin[3] = {0.0, 0.0, 0.0};
  switch (surface) {
    case AnalyticSurface::kSphere: return sample_sphere_random(n, 1.0, origin, seed);
    case AnalyticSurface::kTorus:
      return sample_torus_random(n, kValidationTorusCentreRadius, kValidationTorusTubeRadius, seed);
    case AnalyticSurface::kTrigonometric: return sample_trigonometric_random(n, seed);
  }
  fail("sample_random: unknown surface");
}

SurfacePoints sample_sphere_random(size_t n, double radius, const double centre[3], std::uint64_t seed) {
  check_count(n, "sample_sphere_random");
  if (!(radius > 0.0) || !std::isfinite(radius)) fail("sample_sphere_random: the radius must be positive");
  const CounterRandom rng(seed);
  SurfacePoints s;
  reserve(s, n);
  s.area = 4.0 * std::numbers::pi * radius * radius;
  for (size_t k = 0; k < n; ++k) {
    // Archimedes: z uniform in [−1, 1] and azimuth uniform give a uniform density by area.
    const double z = 1.0 - 2.0 * rng.uniform(k, 0, RandomStream::kInitialJitter, 0);
    const double phi = kTwoPi * rng.uniform(k, 0, RandomStream::kInitialJitter, 1);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double nrm[3] = {rho * std::cos(phi), rho * std::sin(phi), z};
    const double x[3] = {centre[0] + radius * nrm[0], centre[1] + radius * nrm[1], centre[2] + radius * nrm[2]};
    push(s, x, nrm, -1.0 / radius, std::numeric_limits<double>::infinity());
  }
  return s;
}

SurfacePoints sample_torus_random(size_t n, double c, double a, std::uint64_t seed) {
  check_count(n, "sample_torus_random");
  if (!(a > 0.0) || !(c > a) || !std::isfinite(c))
    fail("sample_torus_random: need 0 < tube radius < centre-circle radius");
  const CounterRandom rng(seed);
  SurfacePoints s;
  reserve(s, n);
  s.area = 4.0 * std::numbers::pi * std::numbers::pi * a * c;
  for (size_t k = 0; k < n; ++k) {
    // Area element a (c + a cos v) du dv: u uniform, v by rejection against its maximum c + a.
    double v = 0.0;
    bool accepted = false;
    for (std::uint32_t attempt = 0; attempt < kMaxRejections && !accepted; ++attempt) {
      v = kTwoPi * rng.uniform(k, 0, RandomStream::kInitialJitter, 2 * attempt + 1);
      const double test = rng.uniform(k, 0, RandomStream::kInitialJitter, 2 * attempt + 2);
      accepted = test * (c + a) < c + a * std::cos(v);
    }
    if (!accepted) fail("sample_torus_random: rejection sampling did not converge");
    const double u = kTwoPi * rng.uniform(k, 0, RandomStream::kInitialJitter, 0);
    const double ring = c + a * std::cos(v);
    const double x[3] = {ring * std::cos(u), a * std::sin(v), ring * std::sin(u)};
    const double nrm[3] = {std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u)};
    // Principal curvatures with the outward normal: −1/a around the tube, −cos v/(c + a cos v)
    // around the axis; κ_c is their mean.
    const double kappa = -(c + 2.0 * a * std::cos(v)) / (2.0 * a * ring);
    push(s, x, nrm, kappa, std::numeric_limits<double>::infinity());
  }
  return s;
}

double trigonometric_surface_area() {
  // The area element sqrt(1 + f_x² + f_z²) is smooth and 2π-periodic in x and z, so the
  // trapezoidal rule converges geometrically; 512² nodes reach round-off.
  constexpr int kNodes = 512;
  const double step = kTwoPi / kNodes;
  double total = 0.0;
  for (int ix = 0; ix < kNodes; ++ix) {
    double row = 0.0;
    for (int iz = 0; iz < kNodes; ++iz) {
      const TrigHeight t = trig_height(ix * step, iz * step);
      row += std::sqrt(1.0 + t.fx * t.fx + t.fz * t.fz);
    }
    total += row;
  }
  return total * step * step;
}

SurfacePoints sample_trigonometric_random(size_t n, std::uint64_t seed) {
  check_count(n, "sample_trigonometric_random");
  const CounterRandom rng(seed);
  SurfacePoints s;
  reserve(s, n);
  s.area = trigonometric_surface_area();
  // |f_x| <= 1.1 and |f_z| <= 0.6 bound the area element by sqrt(1 + 1.21 + 0.36).
  const double element_bound = std::sqrt(2.57);
  for (size_t k = 0; k < n; ++k) {
    double x = 0.0, z = 0.0;
    TrigHeight t{};
    bool accepted = false;
    for (std::uint32_t attempt = 0; attempt < kMaxRejections && !accepted; ++attempt) {
      x = kTwoPi * rng.uniform(k, 0, RandomStream::kInitialJitter, 3 * attempt);
      z = kTwoPi * rng.uniform(k, 0, RandomStream::kInitialJitter, 3 * attempt + 1);
      const double test = rng.uniform(k, 0, RandomStream::kInitialJitter, 3 * attempt + 2);
      t = trig_height(x, z);
      accepted = test * element_bound < std::sqrt(1.0 + t.fx * t.fx + t.fz * t.fz);
    }
    if (!accepted) fail("sample_trigonometric_random: rejection sampling did not converge");
    const double g = 1.0 + t.fx * t.fx + t.fz * t.fz;
    const double root = std::sqrt(g);
    const double pos[3] = {x, t.f, z};
    const double nrm[3] = {-t.fx / root, 1.0 / root, -t.fz / root};
    // Mean curvature of a graph, positive where it bends towards the +y normal:
    // [(1 + f_z²) f_xx − 2 f_x f_z f_xz + (1 + f_x²) f_zz] / (2 g^{3/2}).
    const double kappa =
        ((1.0 + t.fz * t.fz) * t.fxx - 2.0 * t.fx * t.fz * t.fxz + (1.0 + t.fx * t.fx) * t.fzz) / (2.0 * g * root);
    // Projection onto the (x, z) plane shortens distances, so the distance in the parameter square
    // to its border bounds the 3D distance to the edge curve from below.
    const double edge = std::min(std::min(x, kTwoPi - x), std::min(z, kTwoPi - z));
    push(s, pos, nrm, kappa, edge);
  }
  return s;
}

SurfacePoints sample_sphere_even(size_t n, double radius, const double centre[3]) {
  check_count(n, "sample_sphere_even");
  if (!(radius > 0.0) || !std::isfinite(radius)) fail("sample_sphere_even: the radius must be positive");
  SurfacePoints s;
  reserve(s, n);
  s.area = 4.0 * std::numbers::pi * radius * radius;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double count = static_cast<double>(n);
  for (size_t k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * static_cast<double>(k) + 1.0) / count;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    // k·golden_angle carries a rounding error of ~1e-16·k rad, far below the spacing for any n.
    const double phi = std::fmod(static_cast<double>(k) * golden_angle, kTwoPi);
    const double nrm[3] = {rho * std::cos(phi), rho * std::sin(phi), z};
    const double x[3] = {centre[0] + radius * nrm[0], centre[1] + radius * nrm[1], centre[2] + radius * nrm[2]};
    push(s, x, nrm, -1.0 / radius, std::numeric_limits<double>::infinity());
  }
  return s;
}

}  // namespace tfsph
