#pragma once
// Time-step rule of the film (decisions.md item 8) and the speed limit.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tfsph {

struct FilmParams;

// Global (already reduced) state the limits depend on.
struct FilmTimeStepInput {
  double spacing = 0.0;              // Δx [m]
  double max_speed = 0.0;            // max |u| [m/s]
  double min_h = 0.0, max_h = 0.0;   // numerical half-height range [m]
  double max_gamma = 0.0;            // [N/m]
  double laplacian_stiffness = 0.0;  // s = max_i Σ_j A_j 2|∇W_ij|/|r~_ij| [1/m²] (laplacian_stiffness())
  double breathing_frequency = 0.0;  // largest ω of the closed bubbles [1/s]
};

// Each limit in seconds (infinity when it does not apply). The discrete Laplacian's spectrum is
// bounded by λ <= 2s (Gershgorin), so an oscillator z'' = −c²λz integrated by symplectic Euler is
// stable for dt < 2/(c√(2s)), and a diffusion c' = −Dλc by explicit Euler for dt < 1/(D s); the
// stability limits below take half of those.
struct FilmTimeStepLimits {
  double cfl = 0.0;             // C Δx / max|u|
  double capillary = 0.0;       // normal (membrane) waves, speed √(γ/(ρ h_min)): min(C Δx/c, 1/(c√(2s)))
  double sound = 0.0;           // the α_h height pressure, c_s² = 2 α_h γ0 h_max/(ρ h0²): same form
  double thickness_wave = 0.0;  // the α_k κ_h pressure, ω = k²√(α_k γ h/ρ) with k² <= 2s: 1/ω
  double viscous = 0.0;         // shear μ and the α_d bulk term 2α_d μ: 1/(2 ν s), ν = μ(1 + 2α_d)/ρ
  double diffusion = 0.0;       // surfactant and vorticity: 1/(2 D s)
  double breathing = 0.0;       // closed bubbles: 0.15/ω ≈ period/40

  double dt() const;             // the smallest
  const char* binding() const;   // the name of the smallest
};

FilmTimeStepLimits film_time_step_limits(const FilmParams& params, const FilmTimeStepInput& input);
double film_stable_dt(const FilmParams& params, const FilmTimeStepInput& input);

// Owned particles with |u| > max_speed or a non-finite velocity: "" when none, else a message
// naming the limit and up to `max_listed` of them (id, position, velocity, speed).
std::string describe_fast_particles(size_t n_owned, const std::uint64_t* ids, const double* x, const double* velocity,
                                    double max_speed, size_t max_listed = 10);

// Collective: every rank throws the same tfsph::Error when any rank has a fast particle.
void check_film_speeds(MPI_Comm comm, size_t n_owned, const std::uint64_t* ids, const double* x,
                       const double* velocity, double max_speed);

}  // namespace tfsph
