#pragma once
// Adhesion of bulk particles to the implicit solids (Akinci et al. 2013, "Versatile surface tension
// and adhesion for SPH fluids", §4, eqs. 6–7), as plain functions.
//
// Akinci's adhesion on fluid particle i from boundary samples k is
//   F_i = −β_A m_i Σ_k Ψ_k A(|x_i − x_k|) (x_i − x_k)/|x_i − x_k|,          (eq. 6)
//   A(r) = 0.007/H^3.25 · (−4r²/H + 6r − 2H)^(1/4) for H/2 < r <= H, else 0, (eq. 7)
// Ψ_k = ρ0 V_k, V_k = 1/Σ_l W(x_k − x_l) over the boundary samples l (Akinci et al. 2012): ONE
// sampled layer on the solid's surface, normalised so the sum does not depend on the sampling.
// Our solids are implicit (boundary/implicit_solid.hpp, φ and ∇φ), not sampled, so we take the
// sum's continuum limit. With samples of area density n_s on the surface S,
//   Σ_l W(y − x_l) → n_s w_s(y),  w_s(y) = ∫_S W(y − z) dA_z   [1/m]
//   Σ_k Ψ_k f(x_k) → n_s ∫_S ρ0 f(y) / (n_s w_s(y)) dA_y = ρ0 ∫_S f(y)/w_s(y) dA_y,
// n_s cancels, so with β_A = β γ_A (bulk.adhesion β relative to Akinci's cohesion γ_A,
// bulk_params.hpp):
//   a_i = −β γ_A ρ0 ∫_S A(|x_i − y|) (x_i − y)/|x_i − y| / w_s(y) dA_y = −β γ_A ρ0 g(φ_i) n_i,
// n_i = ∇φ (into the fluid), g >= 0 dimensionless. W is the bulk's density kernel (the M4 cubic
// spline, bulk_kernels.hpp). For a zero-radius wire the surface is a line, samples of line density
// n_l, and w_l = ∫_line W dt [1/m²]: the same ratio, a length integral over w_l.
//   plane, tube    S the (tangent) plane: w_s = 2π∫_0^H W(s) s ds = 1.4/H, and in rings of radius
//                  ρ about the foot point (r² = ρ² + φ², ρ dρ = r dr)
//                    g(φ) = 2π φ/w_s ∫_{max(φ,H/2)}^H A(r) dr;
//                  g(0) = 0 (all samples beside the particle), peak 4.96e-3 at φ = 0.54 H.
//   circular_rim,  S the cylinder of radius a (wire_radius) about a straight axis, w_s by
//   square_frame   quadrature over it at a point of it; g(φ) = ∫_S A(r) (D − a cos ψ)/r a dψ dt / w_s,
//                  D = a + φ, r² = D² + a² − 2Da cos ψ + t² (midpoint rule in ψ and t);
//                  a = 0: the line, w_l = 2∫_0^H W dt = 6/(π H²), g(φ) = 2φ/w_l ∫ A(r)/r dt,
//                  r² = φ² + t² — peak 3.17e-3 at φ = 0.62 H, 64% of the plane's peak.
// Approximations (each within ~H/R of the curved shape's sum): a tube is its tangent plane, a ring
// the straight wire along its centre line's tangent, and a square frame's corner takes the nearest
// side alone (within H of a corner both sides would pull). adhesion_warnings() lists solids whose
// radius is below 10 H, where these approximations lose more than ~10%.
// Each g is tabulated once per solid and support H (256 intervals over 0 <= φ <= H, linear
// interpolation); inside the solid (φ < 0) the φ = 0 value is used (the velocity correction keeps
// particles out; a penetrating particle is not pulled further in).
#include <cstddef>
#include <string>
#include <vector>

#include "boundary/implicit_solid.hpp"

namespace tfsph {

namespace bulk {

// Akinci's adhesion kernel A(r), eq. (7) [1/m³].
double akinci_adhesion_kernel(double r, double H);

// w_s of a plane, ∫_plane W dA = 1.4/H [1/m], and of a line, ∫_line W dt = 6/(π H²) [1/m²], for the
// bulk's cubic spline W of support H.
double plane_kernel_integral(double H);
double line_kernel_integral(double H);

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

// One message per solid whose curvature radius (a tube's or ring's radius, a frame's half side) is
// below 10 H, where the tangent-plane / straight-wire / nearest-side approximations are coarse.
std::vector<std::string> adhesion_warnings(const std::vector<ImplicitSolid>& solids, double H);

// a_i −= coefficient · Σ_solids g_s(φ_s(x_i, time)) n_s(x_i, time) for the n particles (x, a: 3 per
// particle), coefficient = β γ_A ρ0 [m/s²]. Every solid within H acts (a particle between two
// walls feels both). The solids are infinitely heavy: this force changes the bulk's momentum.
void add_solid_adhesion(size_t n, const double* x, const std::vector<ImplicitSolid>& solids,
                        const std::vector<SolidAdhesionTable>& tables, double time, double coefficient,
                        double* acceleration);

}  // namespace tfsph
