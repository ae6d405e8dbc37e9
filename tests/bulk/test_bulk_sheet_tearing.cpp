// A torn film's sheet under the bulk's tension limit (bulk.tensile_pressure_limit τ,
// docs/validation/rupture.md "The tension limit"): film particles that leave the film become bulk
// side by side, a sheet one particle thick. The bubble-rupture deck's bulk of that time (1e-3 Pa·s,
// c = 1 m/s) on a flat square sheet of the deck's film spacing: its density sum is 0.32 ρ0 (self
// term and 8 neighbours of the cubic spline), so the linear state equation gives p = −0.68 ρ0c²,
// below the floor −τρ0c² at τ = 0.15.
//   clamped (p >= 0)  only cohesion acts: the sheet holds;
//   τ = 1             the full tension tears it within 0.02 s into short chains and drops;
//   τ = 0.15          the limited tension tears it 3.5–4.8× later, into a few large pieces.
// τ = 0.15 at c = 1 m/s is the deck's floor pressure, 0.0115 Pa; the deck now has it at c = 3 m/s
// (τ = 0.0167) and a viscosity scaled to water's Ohnesorge number, test_bulk_thin_patches.cpp.
// Pieces are friends-of-friends clusters at 1.5 bulk spacings, the linking length of
// tools/rupture_structures.py. The torn state is bitwise the same at 1, 2 and 3 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "bulk_pieces.hpp"
#include "bulk_run.hpp"
#include "core/random.hpp"

namespace tfsph {
namespace {

// input/bubble_rupture.yaml: bulk spacing Δx_b and the bulk.* keys it set before the viscosity change
// (water's 1e-3 Pa·s, c = 1 m/s).
constexpr double kBulkSpacing = 0.0127;                      // m
constexpr double kFilmSpacing = 0.01772;                     // m, √(4π R²/N) at R = 0.5 m, N = 10,000
constexpr std::uint64_t kPerEdge = 24;                                // 576 particles, 0.41 m across
constexpr double kLinking = 1.5 * kBulkSpacing;              // tools/rupture_structures.py

BulkParams sheet_params(bool clamp, double tau) {
  BulkParams p;
  p.density = 0.0767;  // ρ0 = m/Δx_b³ for the film particle's mass 1.57e-7 kg (the sheet gets the
                       // lattice mass of BulkSolver::setup, 1.566e-7 kg)
  p.sound_speed = 1.0;
  p.viscosity = 1e-3;
  p.surface_tension = 1e-5;
  p.kernel_radius = 2.3;
  p.clamp_negative_pressure = clamp;
  p.tensile_pressure_limit = tau;
  p.cfl = 0.1;
  return p;
}

// A film's particles are not on a lattice: ±3% jitter in the plane (keyed by the index); at most
// 1.06 × 1.772 cm between lattice neighbours, inside the 1.905 cm linking length.
std::array<double, 3> sheet_position(std::uint64_t k) {
  static const CounterRandom random(2021);
  const double jitter_x = 0.06 * (random.uniform(k, 0, RandomStream::kTest, 0) - 0.5);
  const double jitter_y = 0.06 * (random.uniform(k, 0, RandomStream::kTest, 1) - 0.5);
  const auto column = static_cast<double>(k % kPerEdge), row = static_cast<double>(k / kPerEdge);
  return {(column - 0.5 * (kPerEdge - 1) + jitter_x) * kFilmSpacing, (row - 0.5 * (kPerEdge - 1) + jitter_y) * kFilmSpacing, 0.0};
}

struct SheetRun : testing::BulkRun {
  SheetRun(MPI_Comm comm, const BulkParams& params)
      : BulkRun(comm, params, kBulkSpacing, kPerEdge * kPerEdge, sheet_position) {}
  std::vector<double> positions() { return gather(fields.position, 3); }
};

// Sizes of the friends-of-friends clusters at the linking length, largest first.
std::vector<size_t> piece_sizes(const std::vector<double>& x) {
  std::vector<size_t> pieces;
  for (size_t label : testing::piece_labels(x, kLinking)) {
    if (label >= pieces.size()) pieces.resize(label + 1, 0);
    ++pieces[label];
  }
  std::sort(pieces.rbegin(), pieces.rend());
  return pieces;
}

// Run until the sheet is in more than one piece or `limit` is reached; the time it tore at, or
// `limit` if it held.
double tear_time(SheetRun& run, double limit) {
  while (run.time < limit) {
    run.step_once(std::min(run.solver.stable_dt(run.engine), limit - run.time));
    if (piece_sizes(run.positions()).size() > 1) return run.time;
  }
  return limit;
}

// Tear times measured with this sheet (7 jitter seeds, 1 rank; the sheet held to 0.4 s at τ <= 0.05):
//   τ = 1: 0.013–0.019 s,  0.5: 0.017–0.023,  0.3: 0.028–0.039,  0.15: 0.064–0.071,  0.1: 0.105–0.21.
// The bounds below sit a factor 1.6–2.1 outside those ranges, so a tension floor that is not applied
// (τ = 0.15 tearing like τ = 1) or applied as the clamp (never tearing) fails.
TEST(BulkSheetTearing, TheTensionLimitDelaysTheTear) {
  SheetRun clamped(MPI_COMM_WORLD, sheet_params(true, 1.0)), full(MPI_COMM_WORLD, sheet_params(false, 1.0)),
      limited(MPI_COMM_WORLD, sheet_params(false, 0.15));
  ASSERT_EQ(piece_sizes(clamped.positions()).size(), 1u) << "the sheet must start as one piece at the linking length";
  // Clamped, only cohesion acts: the sheet holds (0.2 s, 100 steps, ten times the full tension's tear time).
  EXPECT_EQ(tear_time(clamped, 0.2), 0.2);
  const double t_full = tear_time(full, 0.1), t_limited = tear_time(limited, 0.2);
  EXPECT_LT(t_full, 0.03);
  EXPECT_GT(t_limited, 0.03);
  EXPECT_LT(t_limited, 0.12);
  EXPECT_GT(t_limited, 2.0 * t_full);  // measured 3.5–4.8×
  // Once torn, the full tension shatters the sheet into short chains and drops (23–34 pieces at
  // 0.05 s, the largest 11–28% of the sheet, 7 seeds); τ = 0.15 has torn the sheet into a few
  // large pieces (at 0.1 s: 3–11 pieces, the largest 32–98%).
  full.run_to(0.05);
  const std::vector<size_t> shattered = piece_sizes(full.positions());
  EXPECT_GE(shattered.size(), 15u);
  EXPECT_LT(shattered.front(), 0.4 * kPerEdge * kPerEdge);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("sheet tear time: tau 1 %.4f s, tau 0.15 %.4f s; tau 1 at 0.05 s: %zu pieces, largest %zu of %llu\n", t_full,
                t_limited, shattered.size(), shattered.front(), static_cast<unsigned long long>(kPerEdge * kPerEdge));
}

// The tension floor's branch taken by most particles, and the tear, the same at any rank count.
TEST(BulkSheetTearing, TornSheetIsBitwiseIndependentOfTheRankCount) {
  SheetRun serial(MPI_COMM_SELF, sheet_params(false, 0.15)), parallel(MPI_COMM_WORLD, sheet_params(false, 0.15));
  serial.run_to(0.1);  // torn by then (above)
  parallel.run_to(0.1);
  EXPECT_EQ(serial.step, parallel.step);
  const std::vector<double> a = serial.positions(), b = parallel.positions();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
  EXPECT_GT(piece_sizes(a).size(), 1u);
}

}  // namespace
}  // namespace tfsph
