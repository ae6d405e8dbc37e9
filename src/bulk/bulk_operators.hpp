#pragma once
// The bulk SPH operators as plain functions over particle arrays. Loops run over the owned
// particles [0, n) and gather from their neighbour lists (owned or ghost indices, ascending id),
// so every sum has the same order on any rank count. Neighbours farther than H (the list is a
// superset between rebuilds) are skipped.
#include <cstddef>

#include "bulk/bulk_params.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// ρ_i = m_i W(0) + Σ_j m_j W(r_ij), cubic spline (bulk_kernels.hpp).
void compute_bulk_density(size_t n, const double* x, const double* mass, const NeighborList& neighbors, double H,
                          double* density);

// The state equation: eq. (18) or Tait (bulk_params.hpp), clamped at zero when asked.
void compute_bulk_pressure(size_t n, const double* density, const BulkParams& params, double* pressure);

// Akinci's colour-field normal n_i = H Σ_j (m_j/ρ_j) ∇_i W(r_ij) (their eq. 4), pointing INTO the
// fluid; |n| is about 1 on a flat free surface and about 0 inside. With this sign the curvature
// term pushes the surface layer out and the layer below in, against the clumping that cohesion
// alone gives; the outward sign made the cube of docs/validation/bulk.md boil off particles.
void compute_bulk_normals(size_t n, const double* x, const double* mass, const double* density,
                          const NeighborList& neighbors, double H, double* normal);

enum BulkForceTerm : unsigned {
  kBulkPressureForce = 1u << 0,
  kBulkViscousForce = 1u << 1,
  kBulkCohesionForce = 1u << 2,
  kBulkCurvatureForce = 1u << 3,
};

struct BulkForceInput {
  size_t n_owned = 0;
  const double* x = nullptr;
  const double* velocity = nullptr;
  const double* mass = nullptr;
  const double* density = nullptr;
  const double* pressure = nullptr;
  const double* normal = nullptr;
  const NeighborList* neighbors = nullptr;
  double H = 0.0;                 // support radius [m]
  double rest_density = 1000.0;   // ρ0 [kg/m³], for Akinci's K_ij = 2ρ0/(ρ_i + ρ_j)
  double viscosity = 0.0;         // μ [Pa·s]
  double gamma_akinci = 0.0;      // γ_A [N·m³/kg²]
  double curvature_weight = 0.0;  // w_c (dimensionless)
};

// Add the pair forces, as accelerations, to a (3 per particle). Every pair term is antisymmetric
// in i, j, so Σ m_i a_i = 0 over a closed set of particles (momentum is conserved):
//   pressure   a_i −= Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_spiky                  (symmetric form)
//   viscous    a_i += Σ m_j 2μ/(ρ_i ρ_j) (r_ij·∇_i W)/(r² + 0.01 H²) (u_i − u_j)  (Morris et al. 1997)
//   cohesion   a_i −= Σ K_ij γ_A m_j C(r) r̂_ij                                  (Akinci eq. 1)
//   curvature  a_i −= Σ K_ij γ_A w_c (m_j/H³) (n_i − n_j)                       (Akinci eq. 3)
void add_bulk_forces(const BulkForceInput& in, unsigned terms, double* acceleration);

// The cohesion force's share of the mechanical (Irving–Kirkwood virial) pressure, per particle:
// p_i^coh = (ρ_i/(6 m_i)) Σ_j r_ij·F_ij^coh = −(ρ_i/6) Σ_j K_ij γ_A m_j C(r) r (each pair's virial
// split half to each). The pressure inside a drop is p + p^coh: the state-equation pressure alone
// also carries the R-independent cohesive pressure of a flat surface (docs/validation/bulk.md).
void compute_cohesion_virial_pressure(size_t n, const double* x, const double* mass, const double* density,
                                      const NeighborList& neighbors, double H, double rest_density, double gamma_akinci,
                                      double* pressure);

// a_i += g.
void add_bulk_gravity(size_t n, const double* gravity, double* acceleration);

}  // namespace tfsph
