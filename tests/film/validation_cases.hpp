#pragma once
// The film validations of the acceptance list as functions, shared by the ctest tests (small
// sizes) and the full-size driver film_validation (tools/film_validation.sh → docs/validation/).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "film/film_params.hpp"

namespace tfsph::validation {

// One row of a time series.
struct Sample {
  double time = 0.0;
  std::vector<double> values;
};
struct Series {
  std::vector<std::string> columns;  // names with units, without "time_s"
  std::vector<Sample> rows;
  double last(const std::string& column) const;
  double column_max(const std::string& column) const;
  bool write_csv(const std::string& path) const;
};

// ---- Validation 4 (and 5, momentum): a flat film in a fixed rim band -------------------------
struct FlatFilmCase {
  FilmParams params;
  int fluid_side = 30;         // fluid particles per side; the rim band adds 2H each side
  bool rim = true;             // false: free edges (no fixed particles), for momentum conservation
  // Hexagonal lattice (SPH's stable arrangement under a background pressure), else square: a
  // square lattice at rest is unstable and rearranges, growing from round-off.
  bool hexagonal = true;
  double spacing = 0.01;       // m
  double jitter = 0.0;         // fraction of the spacing
  double bump_amplitude = 0.0; // V = h0 A (1 + a exp(−r²/2σ²))
  double bump_width = 0.05;    // σ [m]
  double end_time = 0.1;       // s
  int sample_every = 10;       // steps
  std::uint64_t seed = 1;
};
struct FlatFilmResult {
  Series series;  // max_speed_m_s, h_std_rel, bump_peak_rel, min_distance_rel, kinetic_energy_J, momentum_N_s
  size_t particles = 0, steps = 0;
  double initial_h_std = 0.0, final_h_std = 0.0;
  double initial_peak = 0.0, final_peak = 0.0;   // max over fluid of h/h_rest − 1
  double min_distance = 0.0;                     // smallest pair distance over the run / Δx
  double max_speed = 0.0;                        // largest speed over the run
  double momentum_drift = 0.0;                   // max |Σ m u| over the run (exact sums)
  double momentum_scale = 0.0;                   // max Σ m |u| over the run
  double sound_speed = 0.0;                      // c_s of the height pressure
  double dt = 0.0;                               // last step
  double round_off_speed_bound = 0.0;            // see run_flat_film
};
FlatFilmResult run_flat_film(const FlatFilmCase& c);

// ---- Validation 2: capillary wave on a bubble (Fig. 18) --------------------------------------
struct CapillaryWaveCase {
  FilmParams params;            // γ, h0, ρ; tangential terms off, closed bubble on
  size_t particles = 2000;
  double radius = 0.8;          // m
  double impulse_radius = 0.2;  // m, around the north pole
  double impulse_acceleration = 0.05;  // m/s² along −n
  double impulse_duration = 0.2;       // s
  double end_time = 8.0;        // s
  int bins = 0;                 // polar-angle bins for the front; 0: about one spacing wide
  double front_threshold = 0.5; // arrival: the jump of the normal speed across a bin edge reaches this × its maximum
  double fit_from = 0.4, fit_to = 1.6;  // geodesic range [m] of the fitted front
};
struct CapillaryWaveResult {
  Series series;                // front_m, peak_normal_speed_m_s, radius_m
  double expected_speed = 0.0;  // √(γ/(ρh0))
  double fitted_speed = 0.0;    // slope of front vs time over the fit range
  double fit_r2 = 0.0;
  size_t fit_points = 0;
  size_t steps = 0;
  double max_radius_error = 0.0;  // max |R_eq/R − 1|
  // The wave's normal speed (pushed minus reference run) per step and polar-angle bin.
  std::vector<double> times, bin_s;
  std::vector<std::vector<double>> history;
};
CapillaryWaveResult run_capillary_wave(const CapillaryWaveCase& c);

// Standing waves of the bubble: start from r = R(1 + ε P_l(cos θ)) and time the first zero of
// the P_l amplitude, against Lamb's ω_l² = (γ/(ρ h R²))(l − 1)(l + 2) for a soap bubble.
struct CapillaryModeResult {
  int l = 0;
  double theory = 0.0, simulated = 0.0;  // angular frequencies [1/s]
  double kH = 0.0;                        // √(l(l+1))/R × support radius
};
std::vector<CapillaryModeResult> run_capillary_modes(const FilmParams& params, size_t particles, double radius,
                                                     const std::vector<int>& degrees);

// ---- Validation 5: a closed bubble at rest keeps its radius -----------------------------------
struct BubbleRestCase {
  FilmParams params;
  size_t particles = 2000;
  double radius = 0.8;
  double end_time = 1.0;
  int sample_every = 5;
};
struct BubbleRestResult {
  Series series;  // radius_m, pressure_jump_Pa, max_speed_m_s, kinetic_energy_J
  double max_radius_error = 0.0;  // max |R_eq(t)/R_eq(0) − 1|
  double max_speed = 0.0;
  size_t steps = 0;
};
BubbleRestResult run_bubble_rest(const BubbleRestCase& c);

// ---- Validation 3: numerical vs advected height on a disk (Fig. 19) --------------------------
struct HeightCase {
  FilmParams params;
  double radius = 0.2;            // m, disk in a fixed rim band of width H
  double spacing = 0.008;         // m
  double centripetal_rate = 0.3;  // 1/s, u = −rate·x inside 0.7 R
  double frame_interval = 0.1;    // s
  int frames = 100;
};
struct HeightResult {
  Series series;                  // mean_rel_diff, max_rel_diff, h_mean_m, max_speed_m_s
  double max_mean_rel_diff = 0.0; // max over frames of mean |h − ĥ|/h (fluid particles)
  size_t particles = 0, steps = 0;
};
HeightResult run_height_comparison(const HeightCase& c);

}  // namespace tfsph::validation
