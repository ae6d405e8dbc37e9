#pragma once
// Local tangent frames of film particles (paper §4, Fig. 2). Frames are used for projection only;
// vectors are stored in world coordinates (decisions.md item 5), so the tangents are regenerated
// from the normal whenever they are needed rather than transported.
#include <cmath>

#include "geometry/vec3.hpp"

namespace tfsph {

// Orthonormal tangents of a unit normal n with e1 × e2 = n (right-handed), a pure function of n.
// Construction of Duff et al., "Building an orthonormal basis, revisited" (JCGT 2017): no
// normalisation or branches on magnitudes; the only branch is on the sign of n_z, where the frame
// jumps (harmless: no quantity we compute depends on the in-plane orientation of the frame).
inline void tangent_basis(const double n[3], double e1[3], double e2[3]) {
  const double sign = std::copysign(1.0, n[2]);
  const double a = -1.0 / (sign + n[2]);
  const double b = n[0] * n[1] * a;
  e1[0] = 1.0 + sign * n[0] * n[0] * a;
  e1[1] = sign * b;
  e1[2] = -sign * n[0];
  e2[0] = b;
  e2[1] = sign + n[1] * n[1] * a;
  e2[2] = -n[1];
}

// Tangential part of r with respect to unit normal n: r − (r·n) n (the r~ of §6.2).
inline void tangential_part(const double r[3], const double n[3], double out[3]) {
  const double rn = vec3::dot(r, n);
  out[0] = r[0] - rn * n[0];
  out[1] = r[1] - rn * n[1];
  out[2] = r[2] - rn * n[2];
}

// |r − (r·n) n|, computed without cancellation trouble for small tangential parts.
inline double tangential_distance(const double r[3], const double n[3]) {
  double t[3];
  tangential_part(r, n, t);
  return vec3::norm(t);
}

}  // namespace tfsph
