#include "validation_cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>

#include "core/exact_sum.hpp"
#include "film/film_solver.hpp"
#include "film_test_support.hpp"
#include "geometry/vec3.hpp"

namespace tfsph::validation {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr Species kFilm = Species::kFilm;

size_t column_index(const Series& s, const std::string& column) {
  for (size_t k = 0; k < s.columns.size(); ++k)
    if (s.columns[k] == column) return k;
  return s.columns.size();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

double Series::last(const std::string& column) const {
  const size_t k = column_index(*this, column);
  return rows.empty() || k >= columns.size() ? 0.0 : rows.back().values[k];
}

double Series::column_max(const std::string& column) const {
  const size_t k = column_index(*this, column);
  double m = -std::numeric_limits<double>::infinity();
  for (const Sample& r : rows) m = std::max(m, r.values[k]);
  return m;
}

bool Series::write_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return false;
  out << "time_s";
  for (const std::string& c : columns) out << "," << c;
  out << "\n";
  char buffer[64];
  for (const Sample& r : rows) {
    std::snprintf(buffer, sizeof buffer, "%.9g", r.time);
    out << buffer;
    for (double v : r.values) {
      std::snprintf(buffer, sizeof buffer, ",%.9g", v);
      out << buffer;
    }
    out << "\n";
  }
  return static_cast<bool>(out);
}

// ---------------------------------------------------------------------------------------------
// Flat film

FlatFilmResult run_flat_film(const FlatFilmCase& c) {
  FlatFilmResult result;
  FilmSolver solver(c.params);
  const double dx = c.spacing, H = c.params.kernel_radius * dx;
  const int band = c.rim ? static_cast<int>(std::ceil(2.0 * H / dx - 1e-9)) : 0;
  const double rim_width = c.rim ? band * dx - 0.5 * dx : 0.0;
  const int side = c.fluid_side + 2 * band;
  testing::Layout layout = c.hexagonal ? testing::hexagonal_patch(side, dx, band * dx, c.jitter, c.seed)
                                       : testing::square_patch(side, dx, rim_width, c.jitter, c.seed);
  const double h0 = c.params.rest_half_thickness;
  auto context = testing::make_context(solver, layout, h0);
  ParticleSet& ps = context->particles(kFilm);
  const FilmFields& f = solver.fields();
  const size_t n = ps.n_owned();
  result.particles = n;
  if (c.bump_amplitude != 0.0) {
    for (size_t i = 0; i < n; ++i) {
      const double* x = &ps.data(f.position)[3 * i];
      const double r2 = x[0] * x[0] + x[1] * x[1];
      ps.data(f.half_volume)[i] *= 1.0 + c.bump_amplitude * std::exp(-r2 / (2.0 * c.bump_width * c.bump_width));
    }
  }
  solver.setup(*context, {dx, {}, {0, 0, 1}});

  // Rest height: h of the rim particles at least H inside the band's outer edge (full
  // neighbourhoods on the lattice, never moving).
  double half = 0.0;
  for (size_t i = 0; i < n; ++i) half = std::max(half, std::fabs(ps.data(f.position)[3 * i]));
  std::vector<double> rest;
  for (size_t i = 0; i < n; ++i) {
    const double* x = &ps.data(f.position)[3 * i];
    const double edge = std::min(half - std::fabs(x[0]), half - std::fabs(x[1]));
    if ((ps.data(f.boundary)[i] != 0.0 || !c.rim) && edge >= H) rest.push_back(ps.data(f.h)[i]);
  }
  const double h_rest = median(rest);

  const double p0 = c.params.alpha_h * c.params.height_pressure_scale();
  result.sound_speed = std::sqrt(2.0 * c.params.alpha_h * c.params.gamma0 / (c.params.density * h0));
  result.series.columns = {"max_speed_m_s", "h_std_rel", "bump_peak_rel", "min_distance_rel", "kinetic_energy_J",
                           "momentum_N_s"};
  result.min_distance = std::numeric_limits<double>::infinity();
  auto sample = [&](double t) {
    const double* x = ps.data(f.position);
    const double* u = ps.data(f.velocity);
    const double* h = ps.data(f.h);
    const double* m = ps.data(f.mass);
    const double* boundary = ps.data(f.boundary);
    double sum = 0.0, sum2 = 0.0, count = 0.0, peak = -1.0, speed = 0.0, energy = 0.0, min_d = 1e300, scale = 0.0;
    ExactAccumulator momentum[3];
    const NeighborList& list = context->neighbors(kFilm);
    for (size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) momentum[k].add(m[i] * u[3 * i + k]);
      scale += m[i] * vec3::norm(&u[3 * i]);
      if (boundary[i] != 0.0) continue;
      const double rel = h[i] / h_rest - 1.0;
      sum += rel;
      sum2 += rel * rel;
      count += 1.0;
      peak = std::max(peak, rel);
      const double s = vec3::norm(&u[3 * i]);
      speed = std::max(speed, s);
      energy += m[i] * s * s;
      for (std::uint32_t j : list.of(i)) {
        double d[3];
        vec3::sub(&x[3 * i], &x[3 * j], d);
        min_d = std::min(min_d, vec3::norm(d));
      }
    }
    const double mean = sum / count;
    const double std_rel = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
    const double p = std::sqrt(std::pow(momentum[0].value(), 2) + std::pow(momentum[1].value(), 2) +
                               std::pow(momentum[2].value(), 2));
    result.series.rows.push_back({t, {speed, std_rel, peak, min_d / dx, energy, p}});
    result.min_distance = std::min(result.min_distance, min_d / dx);
    result.max_speed = std::max(result.max_speed, speed);
    result.momentum_drift = std::max(result.momentum_drift, p);
    result.momentum_scale = std::max(result.momentum_scale, scale);
  };
  sample(0.0);
  result.initial_h_std = result.series.rows[0].values[1];
  result.initial_peak = result.series.rows[0].values[2];
  double t = 0.0, dt_sum = 0.0;
  while (t < c.end_time * (1 - 1e-12)) {
    double dt = std::min(solver.stable_dt(*context), c.end_time - t);
    solver.advance(*context, dt, t, result.steps);
    t += dt;
    dt_sum += dt;
    result.dt = dt;
    ++result.steps;
    if (result.steps % static_cast<size_t>(c.sample_every) == 0 || t >= c.end_time * (1 - 1e-12)) sample(t);
  }
  result.final_h_std = result.series.last("h_std_rel");
  result.final_peak = result.series.last("bump_peak_rel");
  // Round-off bound for a film that should stay at rest: the pair terms of the pressure force
  // sum to |a| ≈ 2 p Σ_j A_j |∇W| /ρ ≈ 10 p/(ρH) per particle, each step's forces carry at most
  // 64 eps of that (summation of ~50 terms), and the errors add up over the run.
  result.round_off_speed_bound = dt_sum * 64 * kEps * 10.0 * (p0 * 1.5) / (c.params.density * H);
  return result;
}

// ---------------------------------------------------------------------------------------------
// Capillary wave

namespace {

// Normal velocity relative to the bubble's translation and breathing, binned by polar angle.
std::vector<double> binned_normal_speed(ParticleSet& ps, const FilmFields& f, int bins, std::vector<double>& bin_s,
                                        double radius) {
  const size_t n = ps.n_owned();
  const double* x = ps.data(f.position);
  const double* u = ps.data(f.velocity);
  const double* nrm = ps.data(f.normal);
  const double* m = ps.data(f.mass);
  double centre[3] = {0, 0, 0}, mean_u[3] = {0, 0, 0}, mass = 0.0;
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      centre[k] += x[3 * i + k] / static_cast<double>(n);
      mean_u[k] += m[i] * u[3 * i + k];
    }
    mass += m[i];
  }
  for (double& v : mean_u) v /= mass;
  std::vector<double> w(n);
  double w_mean = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double du[3];
    vec3::sub(&u[3 * i], mean_u, du);
    w[i] = vec3::dot(du, &nrm[3 * i]);
    w_mean += w[i] / static_cast<double>(n);
  }
  std::vector<double> sum(static_cast<size_t>(bins), 0.0), count(static_cast<size_t>(bins), 0.0);
  for (size_t i = 0; i < n; ++i) {
    double d[3];
    vec3::sub(&x[3 * i], centre, d);
    const double theta = std::acos(std::clamp(d[2] / vec3::norm(d), -1.0, 1.0));
    const int b = std::min(bins - 1, static_cast<int>(theta / std::numbers::pi * bins));
    sum[static_cast<size_t>(b)] += w[i] - w_mean;
    count[static_cast<size_t>(b)] += 1.0;
  }
  bin_s.resize(static_cast<size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    bin_s[static_cast<size_t>(b)] = radius * (b + 0.5) * std::numbers::pi / bins;
    if (count[static_cast<size_t>(b)] > 0) sum[static_cast<size_t>(b)] /= count[static_cast<size_t>(b)];
  }
  return sum;
}

}  // namespace

CapillaryWaveResult run_capillary_wave(const CapillaryWaveCase& c) {
  CapillaryWaveResult result;
  FilmParams p = c.params;
  p.tangential_terms = false;
  p.closed_bubble = true;
  FilmParams reference_params = p;
  FilmImpulse impulse;
  impulse.center = {0.0, 0.0, c.radius};
  impulse.radius = c.impulse_radius;
  impulse.acceleration = c.impulse_acceleration;
  impulse.start = 0.0;
  impulse.end = c.impulse_duration;
  p.impulses = {impulse};
  reference_params.impulses.clear();
  // Two runs from the same state, one pushed: their difference is the wave alone (the linear
  // response), without the slow settling of the discretised sphere towards its own equilibrium.
  FilmSolver solver(p), reference(reference_params);
  testing::Layout layout = testing::fibonacci_sphere(c.particles, c.radius);
  auto context = testing::make_context(solver, layout, p.rest_half_thickness, 0.0);
  auto reference_context = testing::make_context(reference, layout, p.rest_half_thickness, 0.0);
  solver.setup(*context, {layout.spacing, {}, {0, 0, 1}});
  reference.setup(*reference_context, {layout.spacing, {}, {0, 0, 1}});
  result.expected_speed = std::sqrt(p.gamma0 / (p.density * p.rest_half_thickness));
  result.series.columns = {"front_m", "peak_normal_speed_m_s", "radius_m"};
  ParticleSet& ps = context->particles(kFilm);
  ParticleSet& rs = reference_context->particles(kFilm);
  const double r0 = solver.bubbles()[0].equivalent_radius();
  const int bins = c.bins > 0 ? c.bins : std::max(8, static_cast<int>(std::lround(std::numbers::pi * c.radius / layout.spacing)));
  std::vector<double>& times = result.times;
  std::vector<double>& bin_s = result.bin_s;
  std::vector<std::vector<double>>& history = result.history;  // [step][bin]
  double t = 0.0;
  while (t < c.end_time * (1 - 1e-12)) {
    const double dt = std::min({solver.stable_dt(*context), reference.stable_dt(*reference_context), c.end_time - t});
    solver.advance(*context, dt, t, result.steps);
    reference.advance(*reference_context, dt, t, result.steps);
    t += dt;
    ++result.steps;
    std::vector<double> pushed = binned_normal_speed(ps, solver.fields(), bins, bin_s, c.radius);
    const std::vector<double> still = binned_normal_speed(rs, reference.fields(), bins, bin_s, c.radius);
    double peak = 0.0;
    for (size_t b = 0; b < pushed.size(); ++b) {
      pushed[b] -= still[b];
      peak = std::max(peak, std::fabs(pushed[b]));
    }
    times.push_back(t);
    history.push_back(pushed);
    const double radius = solver.bubbles()[0].equivalent_radius();
    result.max_radius_error = std::max(result.max_radius_error, std::fabs(radius / r0 - 1.0));
    result.series.rows.push_back({t, {0.0, peak, radius}});
  }
  // Arrival time of the front at each bin edge: when the jump of the normal speed between
  // neighbouring bins first reaches `front_threshold` of its largest value (linear
  // interpolation between steps). The jump (∂w/∂s) ignores the bubble's breathing, which the
  // gas spreads over the whole surface at once, and each bin edge normalises itself, so the
  // spreading of the ring does not bias the front. For the exact linear response of a soap
  // bubble (Lamb's modes, ω_l² = (v/R)²(l−1)(l+2)) to the same push this measure gives v to
  // 0.2% (docs/validation/capillary_wave.md).
  std::vector<double> ts, fronts;
  for (size_t b = 0; b + 1 < bin_s.size(); ++b) {
    const double edge = 0.5 * (bin_s[b] + bin_s[b + 1]);
    if (edge < c.fit_from || edge > c.fit_to) continue;
    double largest = 0.0;
    size_t largest_at = 0;
    for (size_t k = 0; k < history.size(); ++k) {
      const double jump = std::fabs(history[k][b + 1] - history[k][b]);
      if (jump > largest) largest = jump, largest_at = k;
    }
    // A bin edge whose largest jump comes at the very end may not have seen the pulse's peak.
    if (times[largest_at] > 0.9 * c.end_time) continue;
    const double level = c.front_threshold * largest;
    double previous = 0.0;
    for (size_t k = 0; k < history.size(); ++k) {
      const double jump = std::fabs(history[k][b + 1] - history[k][b]);
      if (jump >= level) {
        const double t0 = k > 0 ? times[k - 1] : 0.0;
        ts.push_back(t0 + (times[k] - t0) * (level - previous) / (jump - previous));
        fronts.push_back(edge);
        break;
      }
      previous = jump;
    }
  }
  // The front per step, for the CSV: the farthest bin the wave has reached.
  for (size_t k = 0; k < result.series.rows.size(); ++k)
    for (size_t q = 0; q < ts.size(); ++q)
      if (ts[q] <= times[k]) result.series.rows[k].values[0] = std::max(result.series.rows[k].values[0], fronts[q]);
  // Least-squares line s = a + v t through the arrivals.
  result.fit_points = ts.size();
  if (ts.size() >= 3) {
    double st = 0, sf = 0, stt = 0, stf = 0;
    const double k = static_cast<double>(ts.size());
    for (size_t i = 0; i < ts.size(); ++i) {
      st += ts[i];
      sf += fronts[i];
      stt += ts[i] * ts[i];
      stf += ts[i] * fronts[i];
    }
    result.fitted_speed = (k * stf - st * sf) / (k * stt - st * st);
    const double a = (sf - result.fitted_speed * st) / k, mean_f = sf / k;
    double ss_res = 0, ss_tot = 0;
    for (size_t i = 0; i < ts.size(); ++i) {
      ss_res += std::pow(fronts[i] - (a + result.fitted_speed * ts[i]), 2);
      ss_tot += std::pow(fronts[i] - mean_f, 2);
    }
    result.fit_r2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 0.0;
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Standing capillary waves

namespace {

double legendre(int l, double x) {
  double p0 = 1.0, p1 = x;
  if (l == 0) return 1.0;
  for (int k = 2; k <= l; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

}  // namespace

std::vector<CapillaryModeResult> run_capillary_modes(const FilmParams& params, size_t particles, double radius,
                                                     const std::vector<int>& degrees) {
  std::vector<CapillaryModeResult> results;
  for (int l : degrees) {
    FilmParams p = params;
    p.tangential_terms = false;
    p.closed_bubble = true;
    FilmSolver solver(p);
    const double amplitude = 2e-3;
    testing::Layout layout = testing::fibonacci_sphere(particles, radius);
    for (size_t i = 0; i < particles; ++i) {
      double* x = &layout.x[3 * i];
      const double scale = 1.0 + amplitude * legendre(l, x[2] / radius);
      for (int k = 0; k < 3; ++k) x[k] *= scale;
    }
    auto context = testing::make_context(solver, layout, p.rest_half_thickness, 0.0);
    solver.setup(*context, {layout.spacing, {}, {0, 0, 1}});
    ParticleSet& ps = context->particles(kFilm);
    auto projection = [&]() {
      const double* x = ps.data(solver.fields().position);
      double a = 0.0;
      for (size_t i = 0; i < particles; ++i) {
        const double r = vec3::norm(&x[3 * i]);
        a += (r / radius - 1.0) * legendre(l, x[3 * i + 2] / r);
      }
      return a * (2.0 * l + 1.0) / static_cast<double>(particles);
    };
    CapillaryModeResult m;
    m.l = l;
    m.theory = std::sqrt(p.gamma0 / (p.density * p.rest_half_thickness)) / radius * std::sqrt((l - 1.0) * (l + 2.0));
    m.kH = std::sqrt(l * (l + 1.0)) / radius * solver.support_radius();
    double t = 0.0, previous = projection(), zero = -1.0;
    const double limit = 2.0 * (std::numbers::pi / 2.0) / m.theory;
    for (std::uint64_t step = 0; t < limit && zero < 0.0; ++step) {
      const double dt = std::min(solver.stable_dt(*context), 0.01 / m.theory);
      solver.advance(*context, dt, t, step);
      t += dt;
      const double a = projection();
      if (previous > 0.0 && a <= 0.0) zero = t - dt * a / (a - previous);
      previous = a;
    }
    m.simulated = zero > 0.0 ? (std::numbers::pi / 2.0) / zero : 0.0;
    results.push_back(m);
  }
  return results;
}

// ---------------------------------------------------------------------------------------------
// Bubble at rest

BubbleRestResult run_bubble_rest(const BubbleRestCase& c) {
  BubbleRestResult result;
  FilmParams p = c.params;
  p.closed_bubble = true;
  FilmSolver solver(p);
  testing::Layout layout = testing::fibonacci_sphere(c.particles, c.radius);
  auto context = testing::make_context(solver, layout, p.rest_half_thickness, 0.0);
  solver.setup(*context, {layout.spacing, {}, {0, 0, 1}});
  const double r0 = solver.bubbles()[0].equivalent_radius();
  result.series.columns = {"radius_m", "pressure_jump_Pa", "max_speed_m_s", "kinetic_energy_J"};
  auto sample = [&](double t) {
    const FilmDiagnostics d = solver.diagnostics(*context);
    const double R = d.bubbles[0].equivalent_radius();
    result.series.rows.push_back({t, {R, d.bubbles[0].pressure_jump(), d.max_speed, d.kinetic_energy}});
    result.max_radius_error = std::max(result.max_radius_error, std::fabs(R / r0 - 1.0));
    result.max_speed = std::max(result.max_speed, d.max_speed);
  };
  sample(0.0);
  double t = 0.0;
  while (t < c.end_time * (1 - 1e-12)) {
    const double dt = std::min(solver.stable_dt(*context), c.end_time - t);
    solver.advance(*context, dt, t, result.steps);
    t += dt;
    ++result.steps;
    if (result.steps % static_cast<size_t>(c.sample_every) == 0 || t >= c.end_time * (1 - 1e-12)) sample(t);
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Numerical vs advected height

HeightResult run_height_comparison(const HeightCase& c) {
  HeightResult result;
  FilmSolver solver(c.params);
  const double dx = c.spacing, H = c.params.kernel_radius * dx;
  testing::Layout layout = testing::disk_with_rim(c.radius, dx, 2.0 * H);
  auto context = testing::make_context(solver, layout, c.params.rest_half_thickness);
  ParticleSet& ps = context->particles(kFilm);
  const FilmFields& f = solver.fields();
  const size_t n = ps.n_owned();
  result.particles = n;
  for (size_t i = 0; i < n; ++i) {
    const double* x = &ps.data(f.position)[3 * i];
    if (std::hypot(x[0], x[1]) < 0.7 * c.radius)
      for (int k = 0; k < 2; ++k) ps.data(f.velocity)[3 * i + k] = -c.centripetal_rate * x[k];
  }
  solver.setup(*context, {dx, {}, {0, 0, 1}});
  result.series.columns = {"mean_rel_diff", "max_rel_diff", "h_mean_m", "max_speed_m_s"};
  auto sample = [&](double t) {
    const double* h = ps.data(f.h);
    const double* h_adv = ps.data(f.h_adv);
    const double* u = ps.data(f.velocity);
    double sum = 0.0, worst = 0.0, count = 0.0, h_sum = 0.0, speed = 0.0;
    for (size_t i = 0; i < n; ++i) {
      if (ps.data(f.boundary)[i] != 0.0) continue;
      const double d = std::fabs(h[i] - h_adv[i]) / h[i];
      sum += d;
      worst = std::max(worst, d);
      h_sum += h[i];
      count += 1.0;
      speed = std::max(speed, vec3::norm(&u[3 * i]));
    }
    result.series.rows.push_back({t, {sum / count, worst, h_sum / count, speed}});
    result.max_mean_rel_diff = std::max(result.max_mean_rel_diff, sum / count);
  };
  sample(0.0);
  double t = 0.0;
  for (int frame = 1; frame <= c.frames; ++frame) {
    const double frame_end = frame * c.frame_interval;
    while (t < frame_end * (1 - 1e-12)) {
      double dt = std::min(solver.stable_dt(*context), frame_end - t);
      solver.advance(*context, dt, t, result.steps);
      t += dt;
      ++result.steps;
    }
    t = frame_end;
    sample(t);
  }
  return result;
}

}  // namespace tfsph::validation
