#pragma once
// Small helpers on 3-vectors stored as double[3] (world coordinates, interleaved arrays).
#include <cmath>

namespace tfsph::vec3 {

inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const double* a) { return std::sqrt(dot(a, a)); }
// |a − b|², summed in x, y, z order (the same double as accumulating the squares in a loop from 0).
inline double distance2(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
inline void sub(const double* a, const double* b, double* out) {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
}
inline void cross(const double* a, const double* b, double* out) {
  const double x = a[1] * b[2] - a[2] * b[1];
  const double y = a[2] * b[0] - a[0] * b[2];
  const double z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
}
// Scale to unit length; returns the old length (a zero vector is left unchanged).
inline double normalize(double* a) {
  const double len = norm(a);
  if (len > 0.0) {
    a[0] /= len;
    a[1] /= len;
    a[2] /= len;
  }
  return len;
}

}  // namespace tfsph::vec3
