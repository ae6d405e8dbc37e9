#pragma once
// Rim layouts for the boundary tests (§7.4): evenly sampled films with one row of rim particles
// on an implicit solid.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "boundary/implicit_solid.hpp"
#include "core/random.hpp"
#include "film/film_solver.hpp"
#include "film_test_support.hpp"

namespace tfsph::testing {

// A disk of concentric rings k = 0..rings at radius k·dx, ring k holding round(2πk) particles
// (area per particle 2πk dx²/n_k ≈ dx²); ring `rim_ring` and beyond are rim particles
// (boundary 1 = solid 0). `area` is each particle's ring area, so V = h0·area gives h ≈ h0.
struct RingDisk {
  Layout layout;
  std::vector<double> area;
  std::vector<int> ring;
};

inline RingDisk ring_disk(int rings, int rim_ring, double dx) {
  RingDisk d;
  d.layout.spacing = dx;
  d.layout.area_per_particle = dx * dx;
  for (int k = 0; k <= rings; ++k) {
    const int count = k == 0 ? 1 : static_cast<int>(std::lround(2.0 * std::numbers::pi * k));
    const double area = k == 0 ? std::numbers::pi * 0.25 * dx * dx : 2.0 * std::numbers::pi * k * dx * dx / count;
    for (int m = 0; m < count; ++m) {
      const double a = 0.5 * k + 2.0 * std::numbers::pi * m / count;
      d.layout.x.insert(d.layout.x.end(), {k * dx * std::cos(a), k * dx * std::sin(a), 0.0});
      d.layout.normal.insert(d.layout.normal.end(), {0.0, 0.0, 1.0});
      d.layout.rim.push_back(k >= rim_ring ? 1 : 0);
      d.area.push_back(area);
      d.ring.push_back(k);
    }
  }
  return d;
}

// The circular rim through the rim ring's centre line (wire radius 0).
inline ImplicitSolid ring_solid(double radius) {
  ImplicitSolid s;
  s.type = SolidType::kCircularRim;
  s.name = "test rim";
  s.radius = radius;
  return s;
}

// Particles for a solver from a ring disk: V = h0·area per particle.
inline ParticleSet ring_disk_particles(FilmSolver& solver, const RingDisk& disk, double h0) {
  ParticleSet ps = make_film_particles(solver, disk.layout, h0);
  const FieldId V = solver.fields().half_volume;
  for (size_t i = 0; i < ps.n_owned(); ++i) ps.data(V)[i] = h0 * disk.area[i];
  return ps;
}

}  // namespace tfsph::testing
