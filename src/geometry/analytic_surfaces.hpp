#pragma once
// Point samplings of analytic surfaces with their exact normals and mean curvatures: the sphere,
// torus and trigonometric height field of the paper's curvature validation (Appendix B, Fig. 16),
// and an even sphere sampling for initial bubbles. Plain functions; random draws come from the
// counter-based generator (core/random.hpp) keyed by (seed, point index), so a sampling is a pure
// function of its arguments.
#include <cstdint>
#include <string_view>
#include <vector>

namespace tfsph {

struct SurfacePoints {
  std::vector<double> position;        // 3 per point [m]
  std::vector<double> normal;          // exact unit normal, 3 per point: outward on closed surfaces
  std::vector<double> mean_curvature;  // exact κ_c = (κ1 + κ2)/2 [1/m]; negative where the surface
                                       // bends away from the normal (sphere, outward normal: −1/R)
  std::vector<double> edge_distance;   // lower bound of the 3D distance to an open edge [m]
                                       // (+infinity on closed surfaces)
  double area = 0.0;                   // exact area of the whole surface [m²]
  size_t size() const { return mean_curvature.size(); }
  double mean_spacing() const;         // sqrt(area / size())
};

// The three surfaces of Fig. 16: a unit sphere at the origin; the torus
// x = (c + a cos v) cos u, y = a sin v, z = (c + a cos v) sin u with c = 0.8, a = 0.3; and the
// height field y = 0.1 (3 sin x + 2 cos z + 4 sin(2x + z)) over x, z in [0, 2π] (normal +y side).
enum class AnalyticSurface { kSphere, kTorus, kTrigonometric };
inline constexpr double kValidationTorusCentreRadius = 0.8;
inline constexpr double kValidationTorusTubeRadius = 0.3;

// "sphere", "torus" or "trig"; anything else throws tfsph::Error.
AnalyticSurface parse_analytic_surface(std::string_view name);
const char* analytic_surface_name(AnalyticSurface surface);

// n points uniformly distributed by area (independent, so unevenly spaced) on a Fig. 16 surface.
SurfacePoints sample_random(AnalyticSurface surface, size_t n, std::uint64_t seed);

// The individual uniform-by-area samplers.
SurfacePoints sample_sphere_random(size_t n, double radius, const double centre[3], std::uint64_t seed);
SurfacePoints sample_torus_random(size_t n, double centre_radius, double tube_radius, std::uint64_t seed);
SurfacePoints sample_trigonometric_random(size_t n, std::uint64_t seed);

// Deterministic even sampling of a sphere by the Fibonacci (golden-angle) spiral: point k at
// height z = 1 − (2k + 1)/n and azimuth k·π(3 − √5). Every point covers area 4πR²/n; with
// spacing s = sqrt(4πR²/n), nearest-neighbour distances are 0.87–1.00 s (mean 0.97 s, n = 4000),
// the smallest near the poles.
SurfacePoints sample_sphere_even(size_t n, double radius, const double centre[3]);

// Exact area of the trigonometric height field (periodic trapezoidal rule, converged to round-off).
double trigonometric_surface_area();

}  // namespace tfsph
