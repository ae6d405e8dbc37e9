// The cube-relaxation validation at reduced size (docs/validation/bulk.md; full size through
// tools/bulk_relaxation.py), on the parallel engine at 1, 2 and 3 ranks:
// - the state after some steps is bitwise the same as a one-rank run (every rank computes that
//   reference on MPI_COMM_SELF);
// - a cube of fluid with surface tension and no gravity relaxes to a sphere whose mechanical
//   pressure is the Laplace value 2γ/R.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <map>

#include "bulk/bulk_block.hpp"
#include "bulk/bulk_solver.hpp"
#include "bulk_run.hpp"
#include "bulk_shape.hpp"
#include "engine/engine.hpp"

namespace tfsph {
namespace {

// The deck input/cube_relaxation.yaml (its bulk.* keys and run.cfl), at 12 particles per edge
// instead of 30.
BulkParams relaxation_params() {
  BulkParams p;
  p.density = 1000;
  p.sound_speed = 6;
  p.viscosity = 0.2;
  p.surface_tension = 0.072;
  p.kernel_radius = 2.3;
  p.cfl = 0.2;
  return p;  // curvature weight and calibration s: the defaults (bulk_params.hpp, docs/validation/bulk.md)
}

constexpr int kPerEdge = 12;
constexpr double kEdge = 0.01;  // m
constexpr double kSpacing = kEdge / kPerEdge;
constexpr double kJitter = 0.1;  // scene.jitter of the deck

BulkBlock cube_block(int per_edge) {
  BulkBlock block;
  block.spacing = kSpacing;
  block.per_edge = per_edge;
  block.jitter = kJitter;
  return block;
}

struct CubeRun : testing::BulkRun {
  explicit CubeRun(MPI_Comm comm, const BulkParams& params = relaxation_params(), int per_edge = kPerEdge,
                   std::vector<ImplicitSolid> solids = {})
      : BulkRun(comm, params, kSpacing, cube_block(per_edge).size(),
                [block = cube_block(per_edge)](std::uint64_t k) { return block.position(k); }, std::move(solids),
                EngineSettings{0.15, 1.2, 50}) {}
};

TEST(BulkRelaxation, StateIsBitwiseIndependentOfTheRankCount) {
  CubeRun serial(MPI_COMM_SELF), parallel(MPI_COMM_WORLD);
  // 100 steps: the corners have rounded and particles have crossed rank boundaries and rebuilt
  // the lists several times.
  serial.run_steps(100);
  parallel.run_steps(100);
  EXPECT_EQ(serial.time, parallel.time);
  for (FieldId f : {serial.fields.position, serial.fields.velocity, serial.fields.density, serial.fields.pressure,
                    serial.fields.normal}) {
    const int c = serial.engine.particles(Species::kBulk).fields().spec(f).components;
    const std::vector<double> a = serial.gather(f, c), b = parallel.gather(f, c);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0)
        << "field " << serial.engine.particles(Species::kBulk).fields().spec(f).name;
  }
  const BulkDiagnostics ds = serial.solver.diagnostics(serial.engine), dp = parallel.solver.diagnostics(parallel.engine);
  EXPECT_EQ(ds.kinetic_energy, dp.kinetic_energy);
  EXPECT_EQ(ds.core_total_pressure, dp.core_total_pressure);
}

TEST(BulkRelaxation, CubeRelaxesToASphereAtTheLaplacePressure) {
  CubeRun run(MPI_COMM_WORLD);
  const BulkDiagnostics start = run.solver.diagnostics(run.engine);
  const testing::DropShape cube = testing::drop_shape(run.gather(run.fields.position, 3), run.gather(run.fields.normal, 3),
                                                      run.gather(run.fields.mass, 1));
  run.run_to(0.15);  // 2400 steps; the drop is at rest from about 0.1 s (docs/validation/bulk.md)
  const BulkDiagnostics end = run.solver.diagnostics(run.engine);
  const testing::DropShape drop = testing::drop_shape(run.gather(run.fields.position, 3), run.gather(run.fields.normal, 3),
                                                      run.gather(run.fields.mass, 1));
  // The cube's own deviation is 12%; the measure must see it.
  EXPECT_GT(cube.sphericity_deviation, 0.10);
  // Sphericity within 2% (the validation criterion; 1.1% measured at this size, 12% for the cube).
  EXPECT_LT(drop.sphericity_deviation, 0.02);
  // Mechanical pressure inside within 10% of 2γ/R (the validation criterion; −0.2% measured).
  EXPECT_NEAR(end.core_total_pressure, end.laplace_pressure, 0.10 * end.laplace_pressure);
  // Mass is exact (constant masses); momentum stays zero to the rounding of the antisymmetric pair
  // sums: 1e-15 kg·m/s is 2e-11 of the total mass times the peak speed (1e-3 kg × 0.05 m/s).
  EXPECT_EQ(end.mass, start.mass);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(end.momentum[k], 0.0, 1e-15);
  // It has come to rest: the kinetic energy left is below 0.1% of the surface energy the
  // relaxation released, γ (6 L² − 4πR²) = 8.4e-6 J (measured: 1.5e-9 J, 0.02%).
  const double released = relaxation_params().surface_tension * (6 * kEdge * kEdge - 4 * M_PI * std::pow(3 * kEdge * kEdge * kEdge / (4 * M_PI), 2.0 / 3.0));
  EXPECT_LT(end.kinetic_energy, 1e-3 * released);
  if (int rank = 0; MPI_Comm_rank(MPI_COMM_WORLD, &rank) == MPI_SUCCESS && rank == 0)
    std::printf("bulk relaxation %d^3: sphericity deviation %.4f (cube %.4f), core pressure %.3f Pa (EOS %.3f), "
                "Laplace %.3f Pa, kinetic energy %.3g J, %llu steps\n",
                kPerEdge, drop.sphericity_deviation, cube.sphericity_deviation, end.core_total_pressure, end.core_pressure,
                end.laplace_pressure, end.kinetic_energy, static_cast<unsigned long long>(run.step));
}

// Adhesion to a solid through the solver (bulk.adhesion, bulk_adhesion.hpp): a small cube whose
// bottom row is 0.4 H above a plane. With β = 1 the plane pulls the drop down: the bulk's momentum
// (conserved by every pair force) turns negative along −z, the centre of mass sinks below that of
// the same drop with β = 0, and the state is still bitwise the one-rank state.
TEST(BulkRelaxation, AdhesionPullsADropOntoAPlane) {
  constexpr int per_edge = 6;
  const double H = relaxation_params().kernel_radius * kSpacing;
  ImplicitSolid plane;
  plane.type = SolidType::kPlane;
  plane.name = "floor";
  plane.center = {0.0, 0.0, -(0.5 * (per_edge - 1) * kSpacing + 0.4 * H)};
  plane.axis = {0.0, 0.0, 1.0};
  BulkParams sticky = relaxation_params();
  sticky.adhesion = 1.0;
  CubeRun on(MPI_COMM_WORLD, sticky, per_edge, {plane}), off(MPI_COMM_WORLD, relaxation_params(), per_edge, {plane});
  CubeRun serial(MPI_COMM_SELF, sticky, per_edge, {plane});
  const BulkDiagnostics start = on.solver.diagnostics(on.engine);
  on.run_steps(200);
  off.run_steps(200);
  serial.run_steps(200);
  const BulkDiagnostics a = on.solver.diagnostics(on.engine), b = off.solver.diagnostics(off.engine);
  // Pulled down. The estimate: β γ_A ρ0 = 3220 m/s² (γ_A = s γ/(4ρ0²H²J) = 3.22 m⁴/(kg s²) at
  // H = 1.92 mm); the bottom layer (36 particles of m ≈ ρ0Δx³ = 5.8e-7 kg) starts at φ = 0.4 H,
  // g = 3.88e-3 → 12.5 m/s², the second at 0.835 H, g = 2.5e-3 → 8.0 m/s², the third beyond H.
  // 200 steps are 0.0125 s. Held at those rates the pull would give 36 m (12.5 + 8.0) 0.0125 =
  // 5.3e-6 kg·m/s; but the bottom layer reaches the wall stop (φ = 0.5 Δx, 0.35 mm lower) after
  // √(2·0.35e-3/12.5) ≈ 7.5 ms, and the wall correction takes its normal momentum, so at least
  // that layer's pull until contact, 36 m 12.5 · 7.5e-3 = 2.0e-6, remains (measured −3.05e-6;
  // +1.2e-7 without adhesion, the wall correction alone, upwards as the rounding cube bulges onto
  // the plane). Bounds: at least 1.5e-6 (3/4 of the contact estimate) below the β = 0 run, and
  // less than 8e-6 (1.5× the unimpeded two-layer pull, layers moving into g's peak at 0.54 H): the
  // pull scaled by 1/3 or by 3 (a normalisation error of that size) fails one of them.
  EXPECT_LT(a.momentum[2], 0.0);
  EXPECT_LT(a.momentum[2], b.momentum[2] - 1.5e-6);
  EXPECT_GT(a.momentum[2], -8e-6);
  EXPECT_LT(a.centre[2], start.centre[2]);
  EXPECT_LT(a.centre[2], b.centre[2]);
  // Sideways the plane pulls nothing (the pull is along its normal; the drop is symmetric to rounding).
  EXPECT_NEAR(a.momentum[0], 0.0, 1e-6 * std::fabs(a.momentum[2]));
  EXPECT_NEAR(a.momentum[1], 0.0, 1e-6 * std::fabs(a.momentum[2]));
  // Rank independence with the adhesion term.
  const std::vector<double> xs = serial.gather(serial.fields.position, 3), xp = on.gather(on.fields.position, 3);
  ASSERT_EQ(xs.size(), xp.size());
  EXPECT_EQ(std::memcmp(xs.data(), xp.data(), sizeof(double) * xs.size()), 0);
  if (int rank = 0; MPI_Comm_rank(MPI_COMM_WORLD, &rank) == MPI_SUCCESS && rank == 0)
    std::printf("adhesion: momentum_z %.3g kg m/s (off: %.3g), centre z %.4g -> %.4g m (off: %.4g), %.4g s, coefficient %.4g m/s^2\n",
                a.momentum[2], b.momentum[2], start.centre[2], a.centre[2], b.centre[2], on.time,
                sticky.adhesion * on.solver.gamma_akinci() * sticky.density);
}

}  // namespace
}  // namespace tfsph
