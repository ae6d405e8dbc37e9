#pragma once
// Solid boundaries as implicit shapes (paper §7.4): a signed distance φ(x, t) > 0 on the fluid
// side, its unit gradient (the wall normal, pointing into the fluid) and a rigid translation
// x(t) = x(0) + velocity·t. Used by both species for the velocity correction and, on the film,
// to find neighbourhoods cut by a wall. Plain value types and functions: no deck, no MPI.
//
// Shapes (deck table `boundaries`, docs/deck.md):
//   plane         point `center`, normal `axis`; fluid where (x − c)·axis > 0
//   circular_rim  a wire ring: centre, axis (ring-plane normal), `radius` R of the ring's centre
//                 line, `wire_radius` a; φ = distance to the centre line − a (a solid torus)
//   square_frame  four straight wires: centre, axis (frame-plane normal), `radius` = half the
//                 side, `wire_radius` a, `edge_direction` one edge's direction (⟂ axis);
//                 φ = distance to the nearest edge segment − a
//   tube          a cylinder of `radius` about the line through centre along axis; `inside`
//                 true: fluid inside (φ = R − ρ), false: fluid outside (φ = ρ − R)
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tfsph {

enum class SolidType { kPlane, kCircularRim, kSquareFrame, kTube };

struct ImplicitSolid {
  SolidType type = SolidType::kPlane;
  std::string name;                                 // for messages, e.g. "boundaries[1] (circular_rim)"
  std::array<double, 3> center{0.0, 0.0, 0.0};      // m, at t = 0
  std::array<double, 3> axis{0.0, 0.0, 1.0};        // unit
  std::array<double, 3> edge_direction{1.0, 0.0, 0.0};  // square_frame only, unit, ⟂ axis
  double radius = 1.0;                              // m
  double wire_radius = 0.0;                         // m
  bool inside = true;                               // tube only
  std::array<double, 3> velocity{0.0, 0.0, 0.0};    // m/s, rigid translation
};

// Distance and wall normal at x (world coordinates) at time t.
struct SolidDistance {
  double phi;        // signed distance, > 0 on the fluid side [m]
  double normal[3];  // unit ∇φ, into the fluid
};

SolidDistance solid_distance(const ImplicitSolid& solid, const double* x, double time);

// The nearest wall among several (smallest φ); phi = +inf when the list is empty.
// `index` receives the solid's index (−1 when empty).
SolidDistance nearest_solid(const std::vector<ImplicitSolid>& solids, const double* x, double time, int* index = nullptr);

// The solid a particle's `boundary` marker names (boundary = k + 1 for solids[k]); null for a
// fluid particle (0) or a marker outside the list.
inline const ImplicitSolid* solid_of(const std::vector<ImplicitSolid>& solids, double boundary) {
  if (!(boundary >= 1.0)) return nullptr;
  const auto k = static_cast<size_t>(boundary) - 1;
  return k < solids.size() ? &solids[k] : nullptr;
}

// phi[i] = nearest_solid(solids, x_i, time).phi for n particles (x: 3 per particle).
void wall_distances(const std::vector<ImplicitSolid>& solids, size_t n, const double* x, double time, double* phi);

// Throws tfsph::Error naming solid.name when a parameter is out of range (non-unit axis is
// normalised by the reader, so here: radius > 0, wire_radius >= 0, edge ⟂ axis, finite values).
void validate_solid(const ImplicitSolid& solid);

}  // namespace tfsph
