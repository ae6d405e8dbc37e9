// Full-size film validations (tools/film_validation.sh): writes one CSV per case and prints a
// summary line per case. Usage: film_validation <case> <output.csv> [size options]
//   flat-rest | flat-jitter | flat-bump | capillary-wave | capillary-modes | bubble-rest | height
#include <mpi.h>
#include <petscsys.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "validation_cases.hpp"

using namespace tfsph;
using namespace tfsph::validation;

namespace {

double option(int argc, char** argv, const char* name, double fallback) {
  for (int k = 3; k + 1 < argc; ++k)
    if (std::strcmp(argv[k], name) == 0) return std::atof(argv[k + 1]);
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  int code = 0;
  try {
    if (argc < 3) fail("usage: film_validation <case> <output.csv> [--name value ...]");
    const std::string which = argv[1], csv = argv[2];
    if (which.rfind("flat", 0) == 0) {
      FlatFilmCase c;
      c.params.gamma0 = option(argc, argv, "--gamma0", 1e-3);
      c.params.rest_half_thickness = 4e-7;
      c.params.viscosity = option(argc, argv, "--mu", 1e-3);
      c.params.alpha_h = option(argc, argv, "--alpha_h", 1.0);
      c.params.height_pressure_offset = option(argc, argv, "--offset", 0.0) != 0.0;
      c.params.kernel_radius = option(argc, argv, "--kernel_radius", 4.0);
      c.params.cfl = option(argc, argv, "--cfl", 0.1);
      c.fluid_side = static_cast<int>(option(argc, argv, "--side", 40));
      c.end_time = option(argc, argv, "--end", 0.5);
      c.jitter = which == "flat-jitter" ? option(argc, argv, "--jitter", 0.25) : 0.0;
      c.bump_amplitude = which == "flat-bump" ? option(argc, argv, "--bump", 0.5) : 0.0;
      c.bump_width = option(argc, argv, "--width", 0.05);
      c.rim = option(argc, argv, "--rim", 1.0) != 0.0;
      c.hexagonal = option(argc, argv, "--hexagonal", 1.0) != 0.0;
      const FlatFilmResult r = run_flat_film(c);
      r.series.write_csv(csv);
      std::printf("%s: %zu particles, %zu steps, c_s %.3g m/s, h std %.4g -> %.4g, peak %.4g -> %.4g, min distance "
                  "%.3g dx, max speed %.3g m/s (round-off bound %.3g), |Σmu| %.3g of Σm|u| %.3g\n",
                  which.c_str(), r.particles, r.steps, r.sound_speed, r.initial_h_std, r.final_h_std, r.initial_peak,
                  r.final_peak, r.min_distance, r.max_speed, r.round_off_speed_bound, r.momentum_drift, r.momentum_scale);
    } else if (which == "capillary-wave") {
      CapillaryWaveCase c;
      c.params.gamma0 = 1.1e-5;
      c.params.gamma_a = 0.0;
      c.params.rest_half_thickness = 4e-7;
      c.params.viscosity = 0.0;
      c.params.kernel_radius = option(argc, argv, "--kernel_radius", 4.0);
      c.params.cfl = option(argc, argv, "--cfl", 0.2);
      c.particles = static_cast<size_t>(option(argc, argv, "--particles", 4000));
      c.end_time = option(argc, argv, "--end", 10.0);
      c.bins = static_cast<int>(option(argc, argv, "--bins", 0));
      c.front_threshold = option(argc, argv, "--threshold", 0.5);
      c.fit_from = option(argc, argv, "--fit_from", 0.4);
      c.fit_to = option(argc, argv, "--fit_to", 1.6);
      c.impulse_radius = option(argc, argv, "--impulse_radius", 0.2);
      c.impulse_duration = option(argc, argv, "--impulse_duration", 0.2);
      c.impulse_acceleration = option(argc, argv, "--impulse_acceleration", 0.05);
      const CapillaryWaveResult r = run_capillary_wave(c);
      r.series.write_csv(csv);
      // Space-time map of the wave: one row per step, one column per polar-angle bin.
      if (FILE* out = std::fopen((csv + ".profile.csv").c_str(), "w")) {
        std::fprintf(out, "time_s");
        for (double s : r.bin_s) std::fprintf(out, ",s=%.6g", s);
        std::fprintf(out, "\n");
        for (size_t k = 0; k < r.times.size(); ++k) {
          std::fprintf(out, "%.9g", r.times[k]);
          for (double w : r.history[k]) std::fprintf(out, ",%.6g", w);
          std::fprintf(out, "\n");
        }
        std::fclose(out);
      }
      std::printf("capillary-wave: %zu particles, %zu steps, expected %.4f m/s, fitted %.4f m/s (%+.2f%%, R² %.4f, %zu "
                  "points), radius drift %.2e\n",
                  c.particles, r.steps, r.expected_speed, r.fitted_speed, 100 * (r.fitted_speed / r.expected_speed - 1),
                  r.fit_r2, r.fit_points, r.max_radius_error);
    } else if (which == "capillary-modes") {
      FilmParams p;
      p.gamma0 = 1.1e-5;
      p.gamma_a = 0.0;
      p.rest_half_thickness = 4e-7;
      p.viscosity = 0.0;
      p.kernel_radius = option(argc, argv, "--kernel_radius", 4.0);
      p.cfl = option(argc, argv, "--cfl", 0.2);
      const size_t n = static_cast<size_t>(option(argc, argv, "--particles", 4000));
      const auto modes = run_capillary_modes(p, n, 0.8, {2, 3, 4, 6, 8, 10, 12, 16});
      FILE* out = std::fopen(csv.c_str(), "w");
      if (out) std::fprintf(out, "l,kH,omega_theory_1_s,omega_simulated_1_s,ratio\n");
      for (const auto& m : modes) {
        std::printf("capillary-modes: %zu particles, kernel radius %g: l = %2d, kH = %.2f, ω theory %.4f, simulated %.4f "
                    "(ratio %.4f)\n", n, p.kernel_radius, m.l, m.kH, m.theory, m.simulated, m.simulated / m.theory);
        if (out) std::fprintf(out, "%d,%.6g,%.9g,%.9g,%.6g\n", m.l, m.kH, m.theory, m.simulated, m.simulated / m.theory);
      }
      if (out) std::fclose(out);
    } else if (which == "bubble-rest") {
      BubbleRestCase c;
      c.params.gamma0 = 1.1e-5;
      c.params.gamma_a = 0.0;
      c.params.rest_half_thickness = 4e-7;
      c.params.alpha_h = option(argc, argv, "--alpha_h", 1.0);
      c.params.kernel_radius = option(argc, argv, "--kernel_radius", 4.0);
      c.params.cfl = option(argc, argv, "--cfl", 0.2);
      c.particles = static_cast<size_t>(option(argc, argv, "--particles", 4000));
      c.end_time = option(argc, argv, "--end", 10.0);
      const BubbleRestResult r = run_bubble_rest(c);
      r.series.write_csv(csv);
      std::printf("bubble-rest: %zu particles, %zu steps, max radius error %.3e, max speed %.3g m/s\n", c.particles,
                  r.steps, r.max_radius_error, r.max_speed);
    } else if (which == "height") {
      HeightCase c;
      c.params.gamma0 = option(argc, argv, "--gamma0", 1e-4);
      c.params.rest_half_thickness = 4e-7;
      c.params.alpha_h = option(argc, argv, "--alpha_h", 1.0);
      c.params.kernel_radius = option(argc, argv, "--kernel_radius", 4.0);
      c.params.cfl = option(argc, argv, "--cfl", 0.2);
      c.spacing = option(argc, argv, "--spacing", 0.008);
      c.frames = static_cast<int>(option(argc, argv, "--frames", 100));
      const HeightResult r = run_height_comparison(c);
      r.series.write_csv(csv);
      std::printf("height: %zu particles, %zu steps, %d frames, max mean |h - h_adv|/h %.4f\n", r.particles, r.steps,
                  c.frames, r.max_mean_rel_diff);
    } else {
      fail("unknown case '" + which + "'");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "film_validation: %s\n", e.what());
    code = 1;
  }
  PetscFinalize();
  return code;
}
