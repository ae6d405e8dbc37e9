#include "film/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "film/film_params.hpp"

namespace tfsph {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Oscillator of wave speed c on the particle Laplacian: min(C Δx/c, 1/(c √(2s))).
double wave_limit(double courant, double spacing, double speed, double stiffness) {
  if (!(speed > 0.0)) return kInfinity;
  double dt = courant * spacing / speed;
  if (stiffness > 0.0) dt = std::min(dt, 1.0 / (speed * std::sqrt(2.0 * stiffness)));
  return dt;
}

double rate_limit(double rate) { return rate > 0.0 ? 1.0 / rate : kInfinity; }

}  // namespace

double FilmTimeStepLimits::dt() const {
  return std::min({cfl, capillary, sound, thickness_wave, viscous, diffusion, breathing});
}

const char* FilmTimeStepLimits::binding() const {
  const double d = dt();
  if (d == cfl) return "CFL";
  if (d == capillary) return "capillary wave";
  if (d == sound) return "height pressure";
  if (d == thickness_wave) return "thickness wave";
  if (d == viscous) return "viscosity";
  if (d == diffusion) return "diffusion";
  return "bubble breathing";
}

FilmTimeStepLimits film_time_step_limits(const FilmParams& p, const FilmTimeStepInput& in) {
  FilmTimeStepLimits limits;
  const double C = p.cfl, dx = in.spacing, s = in.laplacian_stiffness, rho = p.density;
  limits.cfl = in.max_speed > 0.0 ? C * dx / in.max_speed : kInfinity;
  const double gamma = std::max(in.max_gamma, 0.0);
  limits.capillary = in.min_h > 0.0 ? wave_limit(C, dx, std::sqrt(gamma / (rho * in.min_h)), s) : 0.0;
  if (!p.tangential_terms) {
    limits.sound = limits.thickness_wave = limits.viscous = limits.diffusion = kInfinity;
  } else {
    const double h0 = p.rest_half_thickness;
    const double sound_speed = std::sqrt(2.0 * p.alpha_h * p.gamma0 * in.max_h / (rho * h0 * h0));
    limits.sound = wave_limit(C, dx, sound_speed, s);
    limits.thickness_wave = rate_limit(2.0 * s * std::sqrt(p.alpha_k * gamma * in.max_h / rho));
    limits.viscous = rate_limit(2.0 * s * p.viscosity * (1.0 + 2.0 * p.alpha_d) / rho);
    limits.diffusion = rate_limit(2.0 * s * std::max(p.surfactant_diffusivity, p.vorticity_diffusivity));
  }
  limits.breathing = in.breathing_frequency > 0.0 ? 0.15 / in.breathing_frequency : kInfinity;
  return limits;
}

double film_stable_dt(const FilmParams& params, const FilmTimeStepInput& input) {
  return film_time_step_limits(params, input).dt();
}

std::string describe_fast_particles(size_t n_owned, const std::uint64_t* ids, const double* x, const double* u,
                                    double max_speed, size_t max_listed) {
  size_t count = 0;
  std::string list;
  for (size_t i = 0; i < n_owned; ++i) {
    const double speed = std::sqrt(u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] + u[3 * i + 2] * u[3 * i + 2]);
    if (speed <= max_speed) continue;  // NaN fails this test too
    if (count++ >= max_listed) continue;
    char line[320];
    std::snprintf(line, sizeof line, "\n  id %llu at (%.9g, %.9g, %.9g) m, velocity (%.6g, %.6g, %.6g) m/s, |u| = %.6g m/s",
                  static_cast<unsigned long long>(ids[i]), x[3 * i], x[3 * i + 1], x[3 * i + 2], u[3 * i], u[3 * i + 1],
                  u[3 * i + 2], speed);
    list += line;
  }
  if (count == 0) return "";
  char head[200];
  std::snprintf(head, sizeof head, "%zu film particle(s) faster than run.max_speed = %g m/s (the film is unstable: "
                "try a smaller run.cfl or softer film parameters)%s:", count, max_speed,
                count > max_listed ? ", the first listed" : "");
  return head + list;
}

void check_film_speeds(MPI_Comm comm, size_t n_owned, const std::uint64_t* ids, const double* x,
                       const double* velocity, double max_speed) {
  check_collective(comm, describe_fast_particles(n_owned, ids, x, velocity, max_speed));
}

}  // namespace tfsph
