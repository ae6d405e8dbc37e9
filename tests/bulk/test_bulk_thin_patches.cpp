// One-particle-thick patches of the bubble-rupture deck's bulk under its own surface tension
// (docs/validation/rupture.md, "The bulk's viscosity"). Film particles that leave the film become
// bulk side by side, a layer one particle thick; a liquid patch that thin must round up.
//
// The deck's bulk is a stand-in liquid: a bulk particle carries a film particle's mass in one
// lattice cell, ρ0 = 0.0767 kg/m³ instead of ρ = 1000, so its drops and threads are
// λ = (ρ/ρ0)^⅓ = 23.5 times the size of the real ones of the same mass. With the film's γ their
// capillary time √(ρ0 L³/γ) is the real one (it depends on the mass and γ only); their Ohnesorge
// number μ/√(ρ0 γ L) is the film liquid's (ρ = 1000, μ = 1e-3 Pa·s, γ = 1e-5 N/m) only if the
// viscosity is scaled by 1/λ: μ_b = μ (ρ0/ρ)^⅓ = 4.25e-5 Pa·s. At 1e-3 the bulk is 23.5× too
// viscous (Oh ≈ 7 for a drop of 3 cm radius, a visco-capillary time μR/γ ≈ 3 s), and a patch
// stays flat for seconds.
//
// Two bulks, each at the scaled viscosity and at 1e-3:
//   surface tension alone (clamped, p >= 0): the only cohesion is Akinci's, the one the
//     cube-relaxation test calibrates against the Laplace pressure. A disc of 61 particles at the
//     film spacing, 14 cm across, contracts in its plane and rounds up into one drop; a ribbon of
//     4 × 40 draws into a thread within 0.5 s that pinches into drops by 1.5 s (the order of
//     Rayleigh–Plateau's time).
//   the deck's bulk (tension floor −τρ0c² = −0.0115 Pa, c = 3 m/s): the patches tear, and their
//     pieces round up into drops.
// At μ = 1e-3 the patches stay flat. The deck's bulk is bitwise the same at 1, 2 and 3 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "bulk_pieces.hpp"
#include "bulk_run.hpp"
#include "bulk_shape.hpp"
#include "core/random.hpp"

namespace tfsph {
namespace {

// input/bubble_rupture.yaml: bulk spacing Δx_b, film spacing √(4πR²/N) at R = 0.5 m, N = 10,000.
constexpr double kBulkSpacing = 0.0127;   // m
constexpr double kFilmSpacing = 0.01772;  // m
constexpr double kLinking = 1.5 * kBulkSpacing;  // tools/rupture_structures.py
constexpr double kUnscaledViscosity = 1e-3;  // Pa·s, the film's liquid
constexpr double kScaledViscosity = 4.25e-5;  // Pa·s, 1e-3 × (0.0767/1000)^⅓

enum class Bulk { kSurfaceTensionAlone, kDeck };

BulkParams patch_params(Bulk bulk, double viscosity) {
  BulkParams p;
  p.density = 0.0767;
  p.viscosity = viscosity;
  p.surface_tension = 1e-5;
  p.kernel_radius = 2.3;
  p.cfl = 0.1;
  if (bulk == Bulk::kSurfaceTensionAlone) {
    p.sound_speed = 1.0;
    p.clamp_negative_pressure = true;
  } else {  // input/bubble_rupture.yaml
    p.sound_speed = 3.0;
    p.clamp_negative_pressure = false;
    p.tensile_pressure_limit = 0.0167;
  }
  return p;
}

// A film's particles are not on a lattice: ±1.5% jitter in the plane and ±0.1 Δx_b across it
// (keyed by the index), so the layer is not exactly flat.
std::array<double, 3> jittered(std::uint64_t k, double x, double y) {
  static const CounterRandom random(7);
  return {x + 0.03 * kFilmSpacing * (random.uniform(k, 0, RandomStream::kTest, 0) - 0.5),
          y + 0.03 * kFilmSpacing * (random.uniform(k, 0, RandomStream::kTest, 1) - 0.5),
          0.2 * kBulkSpacing * (random.uniform(k, 0, RandomStream::kTest, 2) - 0.5)};
}

// The hexagonal lattice of the film spacing within `radius` spacings of the origin.
std::vector<std::array<double, 2>> disc_sites(double radius) {
  std::vector<std::array<double, 2>> sites;
  for (int a = -20; a <= 20; ++a)
    for (int b = -20; b <= 20; ++b) {
      const double x = (a + 0.5 * b) * kFilmSpacing, y = b * std::sqrt(3.0) / 2 * kFilmSpacing;
      if (std::hypot(x, y) <= radius * kFilmSpacing) sites.push_back({x, y});
    }
  return sites;
}

// `rows` rows of `length` particles, hexagonally staggered.
std::vector<std::array<double, 2>> ribbon_sites(int rows, int length) {
  std::vector<std::array<double, 2>> sites;
  for (int a = 0; a < length; ++a)
    for (int b = 0; b < rows; ++b)
      sites.push_back({(a - 0.5 * length + 0.5 * (b % 2)) * kFilmSpacing, b * std::sqrt(3.0) / 2 * kFilmSpacing});
  return sites;
}

struct PatchRun : testing::BulkRun {
  PatchRun(MPI_Comm comm, Bulk bulk, double viscosity, const std::vector<std::array<double, 2>>& sites)
      : BulkRun(comm, patch_params(bulk, viscosity), kBulkSpacing, sites.size(),
                [sites](std::uint64_t k) { return jittered(k, sites[k][0], sites[k][1]); }) {}
  std::vector<double> positions() { return gather(fields.position, 3); }
};

// The pieces: friends-of-friends clusters at the linking length, each as its members' positions.
std::vector<std::vector<double>> pieces(const std::vector<double>& x) {
  std::vector<std::vector<double>> out;
  const std::vector<size_t> label = testing::piece_labels(x, kLinking);
  for (size_t i = 0; i < label.size(); ++i) {
    if (label[i] >= out.size()) out.resize(label[i] + 1);
    out[label[i]].insert(out[label[i]].end(), x.begin() + 3 * i, x.begin() + 3 * i + 3);
  }
  return out;
}
size_t piece_count(const std::vector<double>& x) { return pieces(x).size(); }
size_t pieces_of_at_least(const std::vector<double>& x, size_t particles) {
  size_t count = 0;
  for (const std::vector<double>& piece : pieces(x)) count += piece.size() / 3 >= particles;
  return count;
}

// Measured at 1.5 s (out-of-plane jitter ±0.03, ±0.1 (this test's) and ±0.3 Δx_b): at the scaled
// viscosity the disc's spreads are 1.06–1.14 : 1.16–1.20 : 1.33–1.47 cm (smallest over largest
// 0.72–0.86; a ball is 1); at 1e-3 it has only contracted in its plane, 0.09 : 2.10 : 2.10 cm
// (0.04). The bounds, 0.6 and 0.15, sit between with margins of 1.2× and 3.5×.
TEST(BulkThinPatches, SurfaceTensionAloneRoundsADiscIntoOneDrop) {
  const std::vector<std::array<double, 2>> sites = disc_sites(4.2);
  ASSERT_EQ(sites.size(), 61u);
  PatchRun scaled(MPI_COMM_WORLD, Bulk::kSurfaceTensionAlone, kScaledViscosity, sites),
      unscaled(MPI_COMM_WORLD, Bulk::kSurfaceTensionAlone, kUnscaledViscosity, sites);
  const Eigen::Vector3d start = testing::principal_spreads(scaled.positions());
  EXPECT_LT(start[0] / start[2], 0.03);  // flat: ±0.1 Δx_b across 14 cm
  scaled.run_to(1.5);
  unscaled.run_to(1.5);
  const std::vector<double> drop = scaled.positions();
  const Eigen::Vector3d rounded = testing::principal_spreads(drop);
  const Eigen::Vector3d flat = testing::principal_spreads(unscaled.positions());
  EXPECT_EQ(piece_count(drop), 1u);
  EXPECT_GT(rounded[0] / rounded[2], 0.6) << "spreads " << rounded.transpose() << " m";
  EXPECT_LT(flat[0] / flat[2], 0.15) << "spreads " << flat.transpose() << " m";
  // A ball of 61 particles at ρ0 has R = (3·61Δx_b³/4π)^⅓ = 3.1 cm, spreads R/√5 = 1.39 cm; measured
  // 1.06–1.47 cm (Akinci's cohesion packs the 61 particles somewhat above ρ0); margins 1.2× and 1.5×.
  EXPECT_GT(rounded[2], 0.9e-2);
  EXPECT_LT(rounded[2], 1.8e-2);
}

// Measured (jitter ±0.1 and ±0.3 Δx_b): at the scaled viscosity the ribbon's second spread is
// 0.35–0.38 cm at 0.5 s (1.72 cm at the start) while its spread along it stays 19.7 cm (it is 71 cm
// long): a thread; it pinches into 2 pieces of 68 and 92 particles at 1.0–1.25 s, 2–3 by 1.5 s. The
// order of Rayleigh–Plateau for a thread of radius a ≈ 0.75 cm at its density ≈ 2.6 ρ0: capillary
// time √(ρ a³/γ) ≈ 0.09 s, e-folding 0.27 s inviscid and ≈ 0.45 s at its Oh ≈ 0.35, pinching after
// 3–5 e-foldings, 0.8–2.3 s. At 1e-3 the ribbon only narrows, its second spread 1.32 cm at 0.5 s,
// and is one piece at 1.5 s (the viscous rate γ/(6μa) ≈ 0.2/s). Margins: 1.6× (0.6 cm), 1.3×
// (15 cm), 1.3× (1.0 cm).
TEST(BulkThinPatches, SurfaceTensionAloneDrawsARibbonIntoAThreadThatPinches) {
  const std::vector<std::array<double, 2>> sites = ribbon_sites(4, 40);
  PatchRun scaled(MPI_COMM_WORLD, Bulk::kSurfaceTensionAlone, kScaledViscosity, sites),
      unscaled(MPI_COMM_WORLD, Bulk::kSurfaceTensionAlone, kUnscaledViscosity, sites);
  scaled.run_to(0.5);
  unscaled.run_to(0.5);
  const Eigen::Vector3d thread = testing::principal_spreads(scaled.positions());
  const Eigen::Vector3d ribbon = testing::principal_spreads(unscaled.positions());
  EXPECT_LT(thread[1], 0.6e-2) << "spreads " << thread.transpose() << " m";
  EXPECT_GT(thread[2], 15e-2);
  EXPECT_GT(ribbon[1], 1.0e-2) << "spreads " << ribbon.transpose() << " m";
  scaled.run_to(1.5);
  unscaled.run_to(1.5);
  EXPECT_GE(pieces_of_at_least(scaled.positions(), 10), 2u);  // drops, not a shed particle
  EXPECT_EQ(piece_count(unscaled.positions()), 1u);
}

// The median over pieces of at least 10 particles of smallest over largest principal spread: a
// flat piece ~0, a round drop 1 (0 when there is no such piece).
double median_roundness(const std::vector<double>& x) {
  std::vector<double> roundness;
  for (const std::vector<double>& piece : pieces(x))
    if (piece.size() / 3 >= 10) {
      const Eigen::Vector3d s = testing::principal_spreads(piece);
      roundness.push_back(s[0] / s[2]);
    }
  if (roundness.empty()) return 0.0;
  std::sort(roundness.begin(), roundness.end());
  return roundness[roundness.size() / 2];
}

// Measured (jitter ±0.03, ±0.1 (this test's) and ±0.3 Δx_b): at the scaled viscosity the deck's
// bulk tears the disc into up to 6 pieces and the ribbon into 3–5, and the pieces of 10 or more
// particles are round, median roundness at 1.5 s 0.76–0.96 (disc; with ±0.3 Δx_b it stays one
// drop) and 0.66–0.85 (ribbon); at 1e-3 each patch is one flat piece, 0.10–0.19 (disc, contracted
// in its plane) and 0.02–0.04 (ribbon, narrowed). The bounds 0.5 and 0.3 sit between with margins
// of 1.3× and 1.6×.
TEST(BulkThinPatches, TheDecksBulkRoundsTornPiecesUpAtTheScaledViscosity) {
  for (const auto& sites : {disc_sites(4.2), ribbon_sites(4, 40)}) {
    PatchRun scaled(MPI_COMM_WORLD, Bulk::kDeck, kScaledViscosity, sites),
        unscaled(MPI_COMM_WORLD, Bulk::kDeck, kUnscaledViscosity, sites);
    scaled.run_to(1.5);
    unscaled.run_to(1.5);
    const std::vector<double> torn = scaled.positions(), flat = unscaled.positions();
    EXPECT_GT(median_roundness(torn), 0.5) << sites.size() << " particles, " << piece_count(torn) << " pieces";
    EXPECT_LT(median_roundness(flat), 0.3) << sites.size() << " particles";
    EXPECT_EQ(piece_count(flat), 1u);
  }
}

// The deck's bulk, torn and rounded, the same at any rank count.
TEST(BulkThinPatches, TornRibbonIsBitwiseIndependentOfTheRankCount) {
  const std::vector<std::array<double, 2>> sites = ribbon_sites(4, 40);
  PatchRun serial(MPI_COMM_SELF, Bulk::kDeck, kScaledViscosity, sites), parallel(MPI_COMM_WORLD, Bulk::kDeck, kScaledViscosity, sites);
  serial.run_to(1.0);
  parallel.run_to(1.0);
  EXPECT_EQ(serial.step, parallel.step);
  const std::vector<double> a = serial.positions(), b = parallel.positions();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
  EXPECT_GE(pieces_of_at_least(a, 10), 2u);  // torn by then (4 such pieces at 1.0 s)
}

}  // namespace
}  // namespace tfsph
