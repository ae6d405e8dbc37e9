#pragma once
// Forces of Algorithm 2 as accelerations a_i += f_i/m_i (m = the half mass, f the force on it).
// Every function adds into `acceleration` (3 per owned particle) and reads neighbours only by
// gather, in list order.
#include <cstddef>
#include <vector>

#include "film/film_neighbors.hpp"
#include "film/film_params.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// The pair (tangential) terms of Algorithm 2, selectable for tests and for
// film.tangential_terms = false.
enum FilmForceTerm : unsigned {
  kPressureForce = 1u << 0,
  kMarangoniForce = 1u << 1,
  kViscousForce = 1u << 2,
  kVorticityForce = 1u << 3,
  kAllTangentialForces = kPressureForce | kMarangoniForce | kViscousForce | kVorticityForce,
};

struct FilmForceInput {
  size_t n_owned = 0;
  const double* x = nullptr;
  const double* normal = nullptr;
  const double* velocity = nullptr;
  const double* half_volume = nullptr;
  const double* mass = nullptr;
  const double* h = nullptr;
  const double* pressure = nullptr;   // kPressureForce
  const double* gamma = nullptr;      // kMarangoniForce
  const double* vorticity = nullptr;  // kVorticityForce
  const NeighborList* neighbors = nullptr;
  FilmNeighborRule rule{0.0, 0.2};
  double viscosity = 0.0;              // μ [Pa·s]
  double vorticity_confinement = 0.0;  // c_ζ
  // Near-wall treatment (§6.2, §7.4; reference-code.md §1.12), used when boundary != null:
  //  * a fluid particle with wall_distance[i] < near_wall_distance takes the pressure force in
  //    the difference form over its fluid neighbours, f_i = −V_i Σ_{j fluid} A_j (p_j − p_i) ∇W_ij
  //    (zero for a uniform p however the neighbourhood is cut; the symmetric form would push it
  //    into the wall), unless near_wall_difference is false; rim neighbours are left out of the
  //    pressure sum in both forms;
  //  * in the Marangoni (difference) and viscous (Laplacian) sums a rim neighbour's area A_j
  //    (and h_j in h̄_ij) is replaced by i's, since a rim particle's own h is that of a half disk.
  const double* boundary = nullptr;       // 0 fluid, != 0 rim (film_fields.hpp)
  const double* wall_distance = nullptr;  // φ of the nearest solid, per owned particle [m]
  double near_wall_distance = 0.0;        // [m]
  bool near_wall_difference = true;
};

// One neighbour loop for the selected terms:
//
// Pressure (Alg. 2 line 4 with the sign of eq. 7 and no factor 2, decisions.md item 2): the
// force −V_i (∇_s p)_i in the symmetric form of eq. (13), written pairwise as
//     f_i = −Σ_j V_i V_j h̄_ij (p_i/h_i² + p_j/h_j²) ∇_s W_ij,   h̄_ij = ½(h_i + h_j).
// Eq. (13) has h_i where we put h̄_ij; with h_i the pair forces differ by the factor h_i/h_j and
// linear momentum is not conserved where h varies. With h̄_ij the pair coefficient is symmetric
// bit for bit, so on a flat film (∇W_ji = −∇W_ij) the pressure force conserves momentum to
// round-off (test_film_forces). The two agree where h is uniform; in general h̄ adds
// (p/h)∇h, i.e. the force is −(V/h)∇(hp), which changes no linearised dynamics when the
// height term keeps its offset, and doubles the background term α_h ρc² ∇h/h0 otherwise.
//
// Marangoni (Alg. 2 line 5, difference form): f_i = (V_i/h_i) Σ_j A_j (γ_j − γ_i) ∇_s W_ij,
// i.e. a = ∇_s γ/(ρh): both faces pull on the film's mass 2ρh per area.
//
// Viscosity (Alg. 2 line 7): f_i = μ Σ_j A_i A_j h̄_ij (u_j − u_i)_t 2|∇_s W_ij|/|r~_ij|, with
// (·)_t the part tangential to n_i. Where h is uniform this is V_i μ ∇²_s u_t as in Alg. 2; the
// symmetric pair weight makes it ≈ V_i (μ/h) ∇·(h ∇u), the thin-sheet form, and conserves
// momentum on a flat film.
//
// Vorticity confinement (§6.4): the paper's f_i = −Σ_j r~_ij × (ζ_j n_j) is neither normalised
// nor dimensionally a force. We use its kernel-weighted, normalised form (as the authors' code,
// reference-code.md §1.8 item 2):
//     a_i = c_ζ Σ_j A_j W(r~_ij) ζ_j |ζ_j| (n_i × r~_ij),   W = quintic2d,
// where n_i keeps it tangential at i, |ζ_j| makes c_ζ dimensionless (ζ² r has units of an
// acceleration), and n_i × r~_ij turns i around j in the sense of ζ_j. A uniform ζ gives no
// force (Σ A_j W r~_ij ≈ 0); it acts on vorticity gradients like the velocity of a vortex blob.
void add_tangential_forces(const FilmForceInput& input, unsigned terms, double* acceleration);

// Capillary force (Alg. 2 line 6, decisions.md item 3): f_i = (2γ_i V_i/h_i) κ_c,i n_i, i.e.
// a = 2γκ_c/(ρh): the Laplace pressure of two faces on the mass 2ρh per area. Normal waves then
// travel at √(γ/(ρh)) (eq. 30). `two_kappa_c` is eq. (21).
void add_capillary_force(size_t n_owned, const double* normal, const double* half_volume, const double* mass,
                         const double* h, const double* gamma, const double* two_kappa_c, double* acceleration);

// Uniform acceleration g.
void add_gravity(size_t n_owned, const std::array<double, 3>& gravity, double* acceleration);

// Scripted impulses: every particle within `radius` of `center` during start <= t < end gets
// `acceleration` along `direction` (normalised), or along −n_i when the direction is zero.
void add_impulses(size_t n_owned, const double* x, const double* normal, const std::vector<FilmImpulse>& impulses,
                  double time, double* acceleration);

// The rotating force of §9: a = β[(cos α, sin α, 0) + (0, cos 2α, sin 2α)], α = 2πt/T.
void add_periodic_force(size_t n_owned, double amplitude, double period, double time, double* acceleration);

}  // namespace tfsph
