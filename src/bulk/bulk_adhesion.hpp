#pragma once
// Adhesion of bulk particles to the implicit solids (Akinci et al. 2013, "Versatile surface tension
// and adhesion for SPH fluids", §4, eqs. 6–7), as plain functions.
//
// Akinci's adhesion on fluid particle i from boundary samples k is
//   F_i = −β_A m_i Σ_k Ψ_k A(|x_i − x_k|) (x_i − x_k)/|x_i − x_k|,          (eq. 6)
//   A(r) = 0.007/H^3.25 · (−4r²/H + 6r − 2H)^(1/4) for H/2 < r <= H, else 0, (eq. 7)
// with Ψ_k = ρ0 V_k the boundary sample's "mass" (its volume V_k = 1/Σ_l W_kl times the fluid's rest
// density). Our solids are implicit (boundary/implicit_solid.hpp, φ and ∇φ), not sampled, so the
// sum is taken in its continuum limit — a solid of density ρ0 filling the shape:
//   F_i = −β_A m_i ρ0 ∫_solid A(|x_i − y|) (x_i − y)/|x_i − y| dy = −β_A m_i ρ0 g(φ_i) n_i,
// n_i = ∇φ (into the fluid), g >= 0 dimensionless (A r³ is H-free, so g depends on φ/H only for a
// plane). β_A = bulk.adhesion × γ_A (the deck's β is relative to Akinci's cohesion coefficient γ_A,
// bulk_params.hpp), so a = −β γ_A ρ0 g(φ) n, attractive, zero for φ >= H.
//   plane          g(δ) = π·0.007 ∫_{max(δ,1/2)}^1 q(s)^(1/4) (s² − δ²) ds, δ = φ/H,
//                  q(s) = −4s² + 6s − 2 (the half-space integral in spherical shells);
//   tube           the tangent plane's g (a tube's radius is ≫ H in every deck);
//   circular_rim,  a straight wire of radius a (the ring's radius and a square frame's side are ≫ H):
//   square_frame   g by quadrature over the cylinder's cross-section and length (midpoint rule).
// Each g is tabulated once per solid and support H (256 intervals over 0 <= φ <= H, linear
// interpolation); inside the solid (φ < 0) the table's φ = 0 value is used.
#include <cstddef>
#include <vector>

#include "boundary/implicit_solid.hpp"

namespace tfsph {

namespace bulk {

// Akinci's adhesion kernel A(r), eq. (7) [1/m³].
double akinci_adhesion_kernel(double r, double H);

}  // namespace bulk

// g(φ) of one solid for a bulk support H (see above).
class SolidAdhesionTable {
 public:
  SolidAdhesionTable(const ImplicitSolid& solid, double H);
  // g(φ) (dimensionless, >= 0); 0 for φ >= H.
  double operator()(double phi) const;
  double support() const { return H_; }

 private:
  double H_;
  std::vector<double> g_;  // g at φ = k H / (size − 1)
};

// One table per solid, in the solids' order.
std::vector<SolidAdhesionTable> make_adhesion_tables(const std::vector<ImplicitSolid>& solids, double H);

// a_i −= coefficient · Σ_solids g_s(φ_s(x_i, time)) n_s(x_i, time) for the n particles (x, a: 3 per
// particle), coefficient = β γ_A ρ0 [m/s²]. Every solid within H acts (a particle between two
// walls feels both). The solids are infinitely heavy: this force changes the bulk's momentum.
void add_solid_adhesion(size_t n, const double* x, const std::vector<ImplicitSolid>& solids,
                        const std::vector<SolidAdhesionTable>& tables, double time, double coefficient,
                        double* acceleration);

}  // namespace tfsph
