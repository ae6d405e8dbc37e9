#include "boundary/implicit_solid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace tfsph {

namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 axpy(double s, const V3& a, const V3& b) { return {b[0] + s * a[0], b[1] + s * a[1], b[2] + s * a[2]}; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

// Some unit vector perpendicular to unit a (for the degenerate points on an axis).
V3 perpendicular(const V3& a) {
  const V3 e = std::fabs(a[0]) < 0.9 ? V3{1.0, 0.0, 0.0} : V3{0.0, 1.0, 0.0};
  V3 p = axpy(-dot(e, a), a, e);
  const double len = norm(p);
  return {p[0] / len, p[1] / len, p[2] / len};
}

SolidDistance make(double phi, const V3& normal) {
  SolidDistance d;
  d.phi = phi;
  for (int k = 0; k < 3; ++k) d.normal[k] = normal[static_cast<size_t>(k)];
  return d;
}

// Distance from p to the point q, with the unit direction q → p (fallback when p = q).
SolidDistance from_point(const V3& p, const V3& q, double wire_radius, const V3& fallback) {
  const V3 d = sub(p, q);
  const double len = norm(d);
  if (!(len > 0.0)) return make(-wire_radius, fallback);
  return make(len - wire_radius, {d[0] / len, d[1] / len, d[2] / len});
}

}  // namespace

SolidDistance solid_distance(const ImplicitSolid& s, const double* x, double time) {
  const V3 c = axpy(time, s.velocity, s.center);  // rigid translation
  const V3 p{x[0], x[1], x[2]};
  const V3 d = sub(p, c);
  const V3& a = s.axis;
  switch (s.type) {
    case SolidType::kPlane:
      return make(dot(d, a), a);
    case SolidType::kTube:
    case SolidType::kCircularRim: {
      const double z = dot(d, a);
      const V3 radial = axpy(-z, a, d);
      const double rho = norm(radial);
      const V3 rho_hat = rho > 0.0 ? V3{radial[0] / rho, radial[1] / rho, radial[2] / rho} : perpendicular(a);
      if (s.type == SolidType::kTube) {
        if (s.inside) return make(s.radius - rho, {-rho_hat[0], -rho_hat[1], -rho_hat[2]});
        return make(rho - s.radius, rho_hat);
      }
      // Nearest point of the ring's centre line, then a solid torus of the wire radius.
      const V3 q = axpy(s.radius, rho_hat, c);
      return from_point(p, q, s.wire_radius, a);
    }
    case SolidType::kSquareFrame: {
      const V3& e = s.edge_direction;
      const V3 f = cross(a, e);
      // Four edges: at ±R f along e, and at ±R e along f, each from −R to R.
      const V3 offsets[4] = {f, {-f[0], -f[1], -f[2]}, e, {-e[0], -e[1], -e[2]}};
      const V3 directions[4] = {e, e, f, f};
      double best = std::numeric_limits<double>::infinity();
      V3 nearest = c;
      for (int k = 0; k < 4; ++k) {
        const V3 mid = axpy(s.radius, offsets[k], c);
        const double t = std::clamp(dot(sub(p, mid), directions[k]), -s.radius, s.radius);
        const V3 q = axpy(t, directions[k], mid);
        const double dist = norm(sub(p, q));
        if (dist < best) {
          best = dist;
          nearest = q;
        }
      }
      return from_point(p, nearest, s.wire_radius, a);
    }
  }
  return make(std::numeric_limits<double>::infinity(), a);
}

SolidDistance nearest_solid(const std::vector<ImplicitSolid>& solids, const double* x, double time, int* index) {
  SolidDistance best = make(std::numeric_limits<double>::infinity(), {0.0, 0.0, 1.0});
  int best_index = -1;
  for (size_t k = 0; k < solids.size(); ++k) {
    const SolidDistance d = solid_distance(solids[k], x, time);
    if (d.phi < best.phi) {  // ties keep the first solid: deterministic
      best = d;
      best_index = static_cast<int>(k);
    }
  }
  if (index) *index = best_index;
  return best;
}

void wall_distances(const std::vector<ImplicitSolid>& solids, size_t n, const double* x, double time, double* phi) {
  for (size_t i = 0; i < n; ++i) phi[i] = nearest_solid(solids, &x[3 * i], time).phi;
}

void validate_solid(const ImplicitSolid& s) {
  // Messages name the entry's key, e.g. "boundaries[0].axis must be a unit vector (circular_rim)".
  const size_t paren = s.name.find(" (");
  const std::string entry = s.name.empty() ? "solid" : s.name.substr(0, paren);
  const std::string kind = paren == std::string::npos ? "" : s.name.substr(paren);
  auto require = [&](bool ok, const std::string& what) {
    if (!ok) fail(entry + "." + what + kind);
  };
  auto finite = [](const V3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  require(finite(s.center), "center must be finite");
  require(finite(s.axis), "axis must be finite");
  require(finite(s.edge_direction), "edge_direction must be finite");
  require(finite(s.velocity), "velocity must be finite");
  require(std::fabs(norm(s.axis) - 1.0) < 1e-9, "axis must be a unit vector");
  require(std::isfinite(s.radius) && s.radius > 0.0, "radius must be > 0 (m)");
  require(std::isfinite(s.wire_radius) && s.wire_radius >= 0.0, "wire_radius must be >= 0 (m)");
  if (s.type == SolidType::kCircularRim || s.type == SolidType::kSquareFrame)
    require(s.wire_radius < s.radius, "wire_radius must be smaller than " + entry + ".radius");
  if (s.type == SolidType::kSquareFrame) {
    require(std::fabs(norm(s.edge_direction) - 1.0) < 1e-9, "edge_direction must be a unit vector");
    require(std::fabs(dot(s.edge_direction, s.axis)) < 1e-6,
            "edge_direction must be perpendicular to " + entry + ".axis (their cosine is " +
                std::to_string(dot(s.edge_direction, s.axis)) + ")");
  }
}

}  // namespace tfsph
