#pragma once
// Gas enclosed by a closed bubble (paper §7.2, decisions.md item 3). Each bubble b holds an
// ideal gas, p_b V_b = const, with V_b from the pyramid sum about the centroid of its particles.
//
// Force. The gas pushes the film's inner face outward with p_b, the air its outer face inward
// with p_a, so a particle's area A = V/h feels (p_b − p_a) A along its outward normal. That acts
// on the particle's full mass 2ρV, while our m = ρV is the half mass (paper §6.1), so
//     f_i = (p_b − p_a) V_i/(2 h_i) n_i,     a = (p_b − p_a)/(2ρh) n.
// Balance with the capillary force (2γV/h) κ_c n at rest on a sphere, κ_c = −1/R:
//     (p_b − p_a) V/(2h) = 2γV/(hR)  ⇔  p_b − p_a = 4γ/R,
// the Young–Laplace jump of a two-faced soap film (test_bubble_gas checks it to round-off).
#include <cstddef>
#include <span>
#include <vector>

#include "core/exact_sum.hpp"

namespace tfsph {

// Per-bubble state. gas_constant and ambient_pressure are fixed at setup and belong in
// checkpoints; the rest is refreshed by every evaluation.
struct BubbleGas {
  double gas_constant = 0.0;      // p_b V_b [J], fixed at the first step
  double ambient_pressure = 0.0;  // p_a [Pa]
  double volume = 0.0;            // V_b [m³], pyramid sum
  double pressure = 0.0;          // p_b = gas_constant / V_b [Pa]
  double centroid[3] = {0.0, 0.0, 0.0};
  double area = 0.0;              // Σ A_i [m²]
  double half_volume = 0.0;       // Σ V_i [m³] of the film of this bubble
  double mean_gamma = 0.0;        // area-weighted mean γ [N/m], of Γ at the step's start (before diffusion)
  double particles = 0.0;         // number of particles

  double pressure_jump() const { return pressure - ambient_pressure; }
  double equivalent_radius() const;  // (3 V_b / 4π)^(1/3)
  double mean_half_thickness() const { return area > 0.0 ? half_volume / area : 0.0; }
};

// Number of accumulators per bubble of each sum.
inline constexpr size_t kCentroidSums = 4;  // count, Σx, Σy, Σz
inline constexpr size_t kVolumeSums = 4;    // pyramid volume, area, half volume, Σ A γ

// Bubble index of particle i, or −1 (the field holds it as a double).
inline long bubble_of(const double* bubble, size_t i) { return static_cast<long>(bubble[i]); }

// Local parts of the centroid sums (kCentroidSums per bubble, bubbles.size() bubbles).
void add_bubble_centroid_sums(size_t n_owned, const double* x, const double* bubble, size_t n_bubbles,
                              std::span<ExactAccumulator> sums);
// Store count and centroid from the reduced sums.
void set_bubble_centroids(std::span<const ExactAccumulator> sums, std::span<BubbleGas> bubbles);

// Local parts of the volume sums about each bubble's centroid: V_b = Σ_i ⅓ A_i n_i·(x_i − c_b),
// signed (outward normals), so a non-convex bubble is still measured right.
void add_bubble_volume_sums(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                            const double* h, const double* gamma, const double* bubble,
                            std::span<const BubbleGas> bubbles, std::span<ExactAccumulator> sums);
// Store volume, area, half volume, mean γ and p_b = gas_constant/V_b from the reduced sums.
void set_bubble_volumes(std::span<const ExactAccumulator> sums, std::span<BubbleGas> bubbles);

// Fix the gas constants at the first step: p_a = `ambient_pressure`, or 10 × the Laplace jump
// 4γ̄/R (R the equivalent radius) when that is 0 (decisions.md item 3); p_b = p_a + 4γ̄/R and
// gas_constant = p_b V_b. Needs set_bubble_volumes first. A bubble with V_b <= 0 (inward normals,
// or not closed) is an Error.
void initialise_bubble_gas(double ambient_pressure, std::span<BubbleGas> bubbles);

// a_i += (p_b − p_a) V_i/(2 h_i m_i) n_i for particles of a bubble.
void add_gas_pressure_force(size_t n_owned, const double* normal, const double* half_volume, const double* mass,
                            const double* h, const double* bubble, std::span<const BubbleGas> bubbles,
                            double* acceleration);

// Angular frequency of the bubble's breathing mode, ω² = 3 p_b/(ρ·2h·R) (isothermal gas; the
// surface-tension term is smaller by 4γ/(R p_b)).
double breathing_frequency(const BubbleGas& bubble, double density);

}  // namespace tfsph
