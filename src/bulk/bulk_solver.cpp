#include "bulk/bulk_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "boundary/solids_from_deck.hpp"
#include "boundary/velocity_correction.hpp"
#include "bulk/bulk_kernels.hpp"
#include "bulk/bulk_operators.hpp"
#include "config/deck.hpp"
#include "core/error.hpp"
#include "core/log.hpp"

namespace tfsph {

namespace {

constexpr Species kBulk = Species::kBulk;

std::string particle_name(const ParticleSet& ps, size_t i) { return "bulk particle id " + std::to_string(ps.ids()[i]); }

}  // namespace

BulkSolver::BulkSolver(const BulkParams& params) : params_(params) { validate_bulk_params(params_); }

BulkSolver::BulkSolver(const Deck& deck) : params_(bulk_params_from_deck(deck)), solids_(solids_from_deck(deck)) {
  // Every rank makes the solver; Log::info prints on rank 0 only, so this is said once.
  if (params_.adhesion > 0.0 && solids_.empty())
    Log::info("warning: " + deck.origin("bulk.adhesion") + ": bulk.adhesion > 0 but the deck has no `boundaries`; no adhesion acts");
}

const BulkFields& BulkSolver::declare_fields(FieldRegistry& registry) {
  fields_ = declare_bulk_fields(registry);
  fields_declared_ = true;
  return fields_;
}

double BulkSolver::gamma_akinci() const {
  return params_.surface_tension_calibration *
         bulk::akinci_gamma_from_surface_tension(params_.surface_tension, params_.density, support_radius());
}

double BulkSolver::lattice_mass() const {
  const double H = support_radius();
  const int reach = static_cast<int>(std::ceil(params_.kernel_radius));
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c)
        sum += bulk::cubic_spline3d(spacing_ * std::sqrt(static_cast<double>(a * a + b * b + c * c)), H);
  return params_.density / sum;
}

void BulkSolver::setup(StepContext& context, const BulkSetupOptions& options) {
  if (!fields_declared_) throw std::logic_error("BulkSolver::setup before declare_fields");
  if (!(options.spacing > 0.0 && std::isfinite(options.spacing)))
    fail("bulk setup: the particle spacing must be > 0 (got " + std::to_string(options.spacing) + " m)");
  spacing_ = options.spacing;
  ParticleSet& ps = context.particles(kBulk);
  const size_t n = ps.n_owned();
  const double m0 = lattice_mass();
  const double* x = ps.data(fields_.position);
  double* m = ps.data(fields_.mass);
  std::string problem;
  for (size_t i = 0; i < n && problem.empty(); ++i) {
    if (!(std::isfinite(x[3 * i]) && std::isfinite(x[3 * i + 1]) && std::isfinite(x[3 * i + 2])))
      problem = particle_name(ps, i) + " has a non-finite position";
    else if (m[i] == 0.0)
      m[i] = m0;
    else if (!(m[i] > 0.0 && std::isfinite(m[i])))
      problem = particle_name(ps, i) + " has mass " + std::to_string(m[i]) + " kg; it must be > 0";
  }
  check_collective(context.comm(), problem);
  context.mark_written(kBulk, std::span<const FieldId>(&fields_.mass, 1));
  restore(context, spacing_);
}

void BulkSolver::restore(StepContext& context, double spacing) {
  if (!fields_declared_) throw std::logic_error("BulkSolver::restore before declare_fields");
  if (!(spacing > 0.0 && std::isfinite(spacing))) fail("bulk restart: the particle spacing must be > 0");
  spacing_ = spacing;
  const BulkFields& f = fields_;
  run_pass(context, Pass{"BulkDensity", kBulk, {f.position, f.mass}, {f.density, f.pressure},
                         [this](StepContext& c) { run_density(c); }});
  run_pass(context, Pass{"BulkNormals", kBulk, {f.position, f.mass, f.density}, {f.normal},
                         [this](StepContext& c) { run_normals(c); }});
}

void BulkSolver::save_state(PhysicsState& state) const { state.scalars["bulk.spacing"] = spacing_; }

void BulkSolver::load_state(StepContext& context, const PhysicsState& state) {
  auto spacing = state.scalars.find("bulk.spacing");
  if (spacing == state.scalars.end()) fail("bulk restart: the checkpoint has no 'bulk.spacing'");
  restore(context, spacing->second);
}

std::vector<std::string> BulkSolver::diagnostic_columns() const {
  return {"bulk_mass_kg",       "bulk_volume_m3",     "bulk_kinetic_energy_J", "bulk_momentum_x_kg_m_s",
          "bulk_momentum_y_kg_m_s", "bulk_momentum_z_kg_m_s", "bulk_centre_x_m", "bulk_centre_y_m",
          "bulk_centre_z_m",    "bulk_gyration_radius_m", "bulk_sph_volume_m3", "bulk_core_pressure_Pa",
          "bulk_core_total_pressure_Pa", "bulk_laplace_pressure_Pa", "bulk_density_min_kg_m3",
          "bulk_density_max_kg_m3", "bulk_max_speed_m_s"};
}

std::vector<double> BulkSolver::diagnostic_row(const BulkDiagnostics& d) const {
  return {d.mass,      d.volume,    d.kinetic_energy, d.momentum[0],    d.momentum[1],
          d.momentum[2], d.centre[0], d.centre[1],      d.centre[2],      d.gyration_radius,
          d.sph_volume, d.core_pressure, d.core_total_pressure, d.laplace_pressure,
          d.min_density, d.max_density, d.max_speed};
}

// ---------------------------------------------------------------------------------------------
// The step

std::vector<Pass> BulkSolver::step_passes(double dt, double time, std::uint64_t /*step*/) {
  const BulkFields& f = fields_;
  std::vector<Pass> passes;
  std::vector<FieldId> force_reads = {f.position, f.mass, f.density, f.pressure};
  if (params_.viscosity != 0.0) force_reads.push_back(f.velocity);
  if (params_.surface_tension != 0.0 && params_.curvature_weight != 0.0) force_reads.push_back(f.normal);
  passes.push_back({"BulkForces", kBulk, force_reads, {f.acceleration}, [this, time](StepContext& c) { run_forces(c, time); }});
  // Integrate moves the particles and tells the engine by positions_moved().
  passes.push_back({"BulkIntegrate", kBulk, {}, {f.velocity},
                    [this, dt, time](StepContext& c) { run_integrate(c, dt, time); }});
  passes.push_back({"BulkDensity", kBulk, {f.position, f.mass}, {f.density, f.pressure},
                    [this](StepContext& c) { run_density(c); }});
  passes.push_back({"BulkNormals", kBulk, {f.position, f.mass, f.density}, {f.normal},
                    [this](StepContext& c) { run_normals(c); }});
  return passes;
}

void BulkSolver::advance(StepContext& context, double dt, double time, std::uint64_t step) {
  if (!(dt > 0.0 && std::isfinite(dt))) fail("bulk step " + std::to_string(step) + ": time step " + std::to_string(dt) + " s must be > 0");
  for (const Pass& pass : step_passes(dt, time, step)) run_pass(context, pass);
}

void BulkSolver::run_density(StepContext& context) {
  ParticleSet& ps = context.particles(kBulk);
  const size_t n = ps.n_owned();
  double* rho = ps.data(fields_.density);
  compute_bulk_density(n, ps.data(fields_.position), ps.data(fields_.mass), context.neighbors(kBulk), support_radius(), rho);
  compute_bulk_pressure(n, rho, params_, ps.data(fields_.pressure));
}

void BulkSolver::run_normals(StepContext& context) {
  ParticleSet& ps = context.particles(kBulk);
  compute_bulk_normals(ps.n_owned(), ps.data(fields_.position), ps.data(fields_.mass), ps.data(fields_.density),
                       context.neighbors(kBulk), support_radius(), ps.data(fields_.normal));
}

void BulkSolver::run_forces(StepContext& context, double time) {
  ParticleSet& ps = context.particles(kBulk);
  const size_t n = ps.n_owned();
  double* a = ps.data(fields_.acceleration);
  std::fill(a, a + 3 * n, 0.0);
  BulkForceInput in;
  in.n_owned = n;
  in.x = ps.data(fields_.position);
  in.velocity = ps.data(fields_.velocity);
  in.mass = ps.data(fields_.mass);
  in.density = ps.data(fields_.density);
  in.pressure = ps.data(fields_.pressure);
  in.normal = ps.data(fields_.normal);
  in.neighbors = &context.neighbors(kBulk);
  in.H = support_radius();
  in.rest_density = params_.density;
  in.viscosity = params_.viscosity;
  in.gamma_akinci = params_.surface_tension != 0.0 ? gamma_akinci() : 0.0;
  in.curvature_weight = params_.curvature_weight;
  add_bulk_forces(in, kBulkPressureForce | kBulkViscousForce | kBulkCohesionForce | kBulkCurvatureForce, a);
  add_bulk_gravity(n, params_.gravity.data(), a);
  // Adhesion to the solids (Akinci et al. 2013 eq. 6), β relative to γ_A: a = −β γ_A ρ0 g(φ) n.
  if (params_.adhesion > 0.0 && in.gamma_akinci != 0.0 && !solids_.empty()) {
    if (adhesion_tables_.size() != solids_.size() || adhesion_tables_.front().support() != in.H) {
      adhesion_tables_ = make_adhesion_tables(solids_, in.H);
      for (const std::string& w : adhesion_warnings(solids_, in.H)) Log::info("warning: " + w);
    }
    add_solid_adhesion(n, in.x, solids_, adhesion_tables_, time, params_.adhesion * in.gamma_akinci * params_.density, a);
  }
}

void BulkSolver::run_integrate(StepContext& context, double dt, double time) {
  ParticleSet& ps = context.particles(kBulk);
  const size_t n = ps.n_owned();
  double* x = ps.data(fields_.position);
  double* u = ps.data(fields_.velocity);
  const double* a = ps.data(fields_.acceleration);
  // Symplectic Euler, as the film (Algorithm 3 lines 6–7): the new velocity moves the particle.
  for (size_t i = 0; i < 3 * n; ++i) u[i] += a[i] * dt;
  // Solid boundaries (§7.4): the film's velocity correction, against the walls where they will be
  // at time + dt, with the margin of half a bulk spacing.
  correct_wall_velocities(solids_, n, x, nullptr, time + dt, dt, 0.5 * spacing_, u);
  std::string problem;
  const double limit2 = params_.max_speed * params_.max_speed;
  for (size_t i = 0; i < n && problem.empty(); ++i) {
    const double s2 = u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] + u[3 * i + 2] * u[3 * i + 2];
    if (!(s2 <= limit2))
      problem = particle_name(ps, i) + " moves at " + std::to_string(std::sqrt(s2)) + " m/s, above run.max_speed = " +
                std::to_string(params_.max_speed) + " m/s (unstable: lower run.cfl or raise bulk.sound_speed)";
  }
  check_collective(context.comm(), problem);
  for (size_t i = 0; i < 3 * n; ++i) x[i] += u[i] * dt;
  context.positions_moved(kBulk);
}

// ---------------------------------------------------------------------------------------------
// Time step, diagnostics

BulkTimeStepLimits BulkSolver::time_step_limits(StepContext& context) {
  ParticleSet& ps = context.particles(kBulk);
  const double* u = ps.data(fields_.velocity);
  double speed2 = 0.0;
  for (size_t i = 0; i < ps.n_owned(); ++i)
    speed2 = std::max(speed2, u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] + u[3 * i + 2] * u[3 * i + 2]);
  return bulk_time_step_limits(params_, spacing_, std::sqrt(context.max(speed2)));
}

BulkDiagnostics BulkSolver::diagnostics(StepContext& context) {
  // The virial pressure reads neighbours' positions and densities.
  const FieldId reads[] = {fields_.position, fields_.mass, fields_.density};
  context.update_ghosts(kBulk, reads);
  ParticleSet& ps = context.particles(kBulk);
  const size_t n = ps.n_owned();
  const double* x = ps.data(fields_.position);
  const double* u = ps.data(fields_.velocity);
  const double* m = ps.data(fields_.mass);
  const double* rho = ps.data(fields_.density);
  const double* p = ps.data(fields_.pressure);
  enum { kCount, kMass, kEnergy, kPx, kPy, kPz, kMx, kMy, kMz, kVolume, kSums };
  std::vector<ExactAccumulator> sums(kSums);
  double rho_min = std::numeric_limits<double>::infinity(), rho_max = -rho_min, speed2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double* ui = &u[3 * i];
    const double u2 = ui[0] * ui[0] + ui[1] * ui[1] + ui[2] * ui[2];
    sums[kCount].add(1.0);
    sums[kMass].add(m[i]);
    sums[kEnergy].add(0.5 * m[i] * u2);
    for (int k = 0; k < 3; ++k) {
      sums[kPx + k].add(m[i] * ui[k]);
      sums[kMx + k].add(m[i] * x[3 * i + k]);
    }
    sums[kVolume].add(m[i] / rho[i]);
    rho_min = std::min(rho_min, rho[i]);
    rho_max = std::max(rho_max, rho[i]);
    speed2 = std::max(speed2, u2);
  }
  context.sum(sums);
  BulkDiagnostics d;
  d.particles = sums[kCount].value();
  d.mass = sums[kMass].value();
  d.volume = d.mass / params_.density;
  d.sph_volume = sums[kVolume].value();
  d.kinetic_energy = sums[kEnergy].value();
  for (int k = 0; k < 3; ++k) {
    d.momentum[k] = sums[kPx + k].value();
    d.centre[k] = d.mass > 0.0 ? sums[kMx + k].value() / d.mass : 0.0;
  }
  d.min_density = context.min(rho_min);
  d.max_density = context.max(rho_max);
  d.max_speed = std::sqrt(context.max(speed2));
  // Second pass about the centre: gyration radius and the core pressures.
  const double radius = std::cbrt(3.0 * d.sph_volume / (4.0 * std::numbers::pi));
  const double r_core = 0.5 * radius;
  d.laplace_pressure = radius > 0.0 ? 2.0 * params_.surface_tension / radius : 0.0;
  std::vector<double> virial(n, 0.0);
  if (params_.surface_tension != 0.0) {
    compute_cohesion_virial_pressure(n, x, m, rho, context.neighbors(kBulk), support_radius(), params_.density,
                                     gamma_akinci(), virial.data());
  }
  ExactAccumulator second[4];
  for (size_t i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) r2 += (x[3 * i + k] - d.centre[k]) * (x[3 * i + k] - d.centre[k]);
    second[0].add(m[i] * r2);
    if (r2 < r_core * r_core) {
      second[1].add(1.0);
      second[2].add(p[i]);
      second[3].add(p[i] + virial[i]);
    }
  }
  context.sum(second);
  d.gyration_radius = d.mass > 0.0 ? std::sqrt(second[0].value() / d.mass) : 0.0;
  d.core_pressure = second[1].value() > 0.0 ? second[2].value() / second[1].value() : 0.0;
  d.core_total_pressure = second[1].value() > 0.0 ? second[3].value() / second[1].value() : 0.0;
  return d;
}

}  // namespace tfsph
