#pragma once
// Codimension-1 SPH operators of eq. (13) (paper §6.2). Each operator evaluates owned particles
// only, gathering from film neighbours (owned or ghost) in neighbour-list order, so results do
// not depend on the rank count. A_j = V_j/h_j is the area a particle stands for.
//
// Kernel gradient, eq. (14): ∇_s W_ij = g_i⁻¹ (dW/dr~) r~_ij/|r~_ij| with the 2D Spiky kernel and
// g_i = I (the authors' metric is ≈ I, reference-code.md §1.4; F1's curvature validation reports
// the effect of g). r_ij = x_i − x_j and r~_ij = r_ij − (r_ij·n_i) n_i.
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "film/film_neighbors.hpp"
#include "geometry/local_frame.hpp"
#include "geometry/vec3.hpp"
#include "kernels/kernels2d.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// Floor of |r~| in the 1/|r~| of Laplacian weights, as a fraction of H (the same as F1's
// curvature): two particles stacked along the normal would otherwise get an unbounded weight,
// since the Spiky slope stays finite at r~ = 0. The time-step rule bounds the resulting stiffness
// (film_stable_dt uses the actual Σ_j A_j L_ij), so the floor never destabilises a step.
inline constexpr double kLaplacianFloor = 1e-3;

// Geometry of a film pair (i, j) seen from i.
struct FilmPair {
  double r[3];    // r_ij = x_i − x_j
  double rt[3];   // r~_ij, the part of r_ij tangential to n_i
  double rt_len;  // |r~_ij|
};

// True (and the pair geometry filled in) when j is a film neighbour of i.
inline bool film_pair(const FilmNeighborRule& rule, const double* xi, const double* ni, const double* xj,
                      const double* nj, FilmPair& pair) {
  if (!is_film_neighbor(rule, xi, ni, xj, nj)) return false;
  vec3::sub(xi, xj, pair.r);
  tangential_part(pair.r, ni, pair.rt);
  pair.rt_len = vec3::norm(pair.rt);
  return true;
}

// ∇_s W_ij, eq. (14) with g = I. Zero when r~ = 0 exactly (no direction).
inline void spiky_gradient(const FilmPair& pair, double H, double grad[3]) {
  if (!(pair.rt_len > 0.0)) {
    grad[0] = grad[1] = grad[2] = 0.0;
    return;
  }
  const double s = kernels::spiky2d_derivative(pair.rt_len, H) / pair.rt_len;
  grad[0] = s * pair.rt[0];
  grad[1] = s * pair.rt[1];
  grad[2] = s * pair.rt[2];
}

// Laplacian weight 2|∇_s W_ij|/|r~_ij| of eq. (13) (Brookshaw's form; exact for quadratics in the
// continuum: ∫ r² cos²θ · 2|W'|/r dA = 2 for a 2D-normalised W).
inline double laplacian_weight(double rt_len, double H) {
  return -2.0 * kernels::spiky2d_derivative(rt_len, H) / (rt_len > kLaplacianFloor * H ? rt_len : kLaplacianFloor * H);
}

// The kernel factors of a pass with the H-only coefficients evaluated once: the same expressions
// as kernels::spiky2d_derivative, kernels::quintic2d and laplacian_weight (so the same bits), with
// the division by powers of H hoisted out of the neighbour loops.
struct FilmKernels {
  double H;
  double spiky_slope_coefficient;  // −30/(π H⁵)
  double quintic_coefficient;      // 63/(478 π H²)
  double laplacian_floor;          // kLaplacianFloor H

  explicit FilmKernels(double support)
      : H(support),
        spiky_slope_coefficient(-30.0 / (std::numbers::pi * support * support * support * support * support)),
        quintic_coefficient(63.0 / (478.0 * std::numbers::pi * support * support)),
        laplacian_floor(kLaplacianFloor * support) {}

  double spiky_derivative(double r) const {
    if (r >= H) return 0.0;
    const double d = H - r;
    return spiky_slope_coefficient * d * d;
  }
  double quintic(double r) const { return quintic_coefficient * kernels::detail::quintic_spline(r, H); }
  double laplacian_weight(double rt_len) const {
    return -2.0 * spiky_derivative(rt_len) / (rt_len > laplacian_floor ? rt_len : laplacian_floor);
  }
  void spiky_gradient(const FilmPair& pair, double grad[3]) const {
    if (!(pair.rt_len > 0.0)) {
      grad[0] = grad[1] = grad[2] = 0.0;
      return;
    }
    const double s = spiky_derivative(pair.rt_len) / pair.rt_len;
    grad[0] = s * pair.rt[0];
    grad[1] = s * pair.rt[1];
    grad[2] = s * pair.rt[2];
  }
};

// 1 + the largest local index in the lists (at least n_owned): how far per-particle tables built
// for a pass must reach into the ghosts. Set by every list builder and kept by the partition
// (NeighborList::index_extent); the scan is for a list whose extent was reset by hand.
inline size_t neighbor_extent(const NeighborList& neighbors, size_t n_owned) {
  size_t extent = neighbors.index_extent;
  if (extent == 0 && neighbors.total() != 0) extent = static_cast<size_t>(largest_neighbor_index(neighbors)) + 1;
  return extent > n_owned ? extent : n_owned;
}

// Symmetric gradient of eq. (13): (∇_s f)_i = h_i Σ_j V_j (f_i/h_i² + f_j/h_j²) ∇_s W_ij.
// out: 3 per owned particle, tangential to n_i.
void symmetric_gradient(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                        const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                        double* out);

// Difference gradient of eq. (13): (∇_s f)_i = Σ_j A_j (f_j − f_i) ∇_s W_ij.
void difference_gradient(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                         const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                         double* out);

// ũ_ij of eqs. (15)–(17): j's velocity carried to i's frame by passing its coordinates in the
// two-frame construction (great-circle transport), minus u_i. The frames are
// ẽ1 = unit tangential part of r_ij at each particle (reference-code.md §1.6; eq. 15 as printed
// uses r_ij itself, which is not tangential, and has the typo ñ_i = n_j for n_i),
// ẽ2 = n × ẽ1. The result lies in i's tangent plane. Zero when r_ij is (numerically) normal to
// either plane, where ẽ1 is undefined.
void nominal_velocity_difference(const double* xi, const double* ni, const double* ui, const double* xj,
                                 const double* nj, const double* uj, double out[3]);

// Surface divergence of eq. (13): (∇_s·u_s)_i = Σ_j A_j ũ_ij·∇_s W_ij. With `boundary` (0 fluid,
// != 0 rim; used when solids exist) a rim neighbour's area is replaced by A_i, as in the other
// difference operators near walls (reference-code.md §1.12): a rim particle's own h is that of a
// half neighbourhood, so its V/h would double its weight.
void surface_divergence(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                        const double* h, const double* velocity, const NeighborList& neighbors,
                        const FilmNeighborRule& rule, double* divergence, const double* boundary = nullptr);

// Surface Laplacian of eq. (13): (∇²_s f)_i = Σ_j A_j (f_j − f_i) 2|∇_s W_ij|/|r~_ij|.
// Optional skip mask (owned and ghosts; null = none): particles with skip != 0 get 0 and are left
// out of the others' sums.
void surface_laplacian(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                       const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double* laplacian, const double* skip = nullptr);

// surface_divergence (no rims) and surface_laplacian of f (no skip mask) in one neighbour loop:
// the same two outputs, bit for bit, for about the cost of the divergence alone.
void surface_divergence_and_laplacian(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                                      const double* h, const double* velocity, const double* f,
                                      const NeighborList& neighbors, const FilmNeighborRule& rule, double* divergence,
                                      double* laplacian);

// surface_divergence_and_laplacian, then laplacian_stiffness (its return value): the fallback of
// the step-start loop (compute_divergence_kappa_h_and_curvature) where it cannot run, with the
// same bits.
double surface_divergence_laplacian_and_stiffness(size_t n_owned, const double* x, const double* normal,
                                                  const double* half_volume, const double* h, const double* velocity,
                                                  const double* f, const NeighborList& neighbors,
                                                  const FilmNeighborRule& rule, double* divergence, double* laplacian);

// max_i Σ_j A_j 2|∇_s W_ij|/|r~_ij| over owned particles: bounds the spectrum of the discrete
// Laplacian (Gershgorin: |λ| <= 2 × this), for the explicit time-step limits. 0 when empty.
double laplacian_stiffness(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                           const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule);

// A_j = V_j/h_j for j < extent, once per particle rather than once per pair (the same division,
// so the same bits); for loops outside this file that fuse several operators (curvature.cpp).
namespace detail {
std::vector<double> particle_areas(size_t extent, const double* half_volume, const double* h);
}  // namespace detail

}  // namespace tfsph
