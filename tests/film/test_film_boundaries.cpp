// Rims and walls on the film (paper §7.3, §7.4): the clone-stamp height compensation next to a
// straight edge and a circular rim, a film at rest in a rim, a disk under gravity in a rim with
// reseeding (no crossing, stable, the gap at the rim kept below the threshold), the reseeding
// ids and schedule, and a bitwise restart with reseeding on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>

#include "config/deck.hpp"
#include "core/error.hpp"
#include "film/boundary_compensation.hpp"
#include "film/curvature.hpp"
#include "film/height.hpp"
#include "film/reseeding.hpp"
#include "film/transport.hpp"
#include "particles/particle_ids.hpp"
#include "geometry/vec3.hpp"
#include "neighbors/cell_list.hpp"
#include "rim_layouts.hpp"

namespace tfsph {
namespace {

constexpr Species kFilm = Species::kFilm;
constexpr double kDx = 0.01, kH0 = 4e-7;

NeighborList lists_for(const std::vector<double>& x, const std::vector<std::uint64_t>& ids, double radius) {
  return build_neighbor_list(std::span<const double>(x), ids.size(), ids, radius);
}

// Heights of a particle set with and without compensation / rim neighbours.
// mode −1: eq. (11) as before; 0–3: compensated, bit 0 = mirror, bit 1 = rim neighbours; 4 =
// mirror with rim neighbours and β along the wall normal of `solid`.
std::vector<double> heights(const std::vector<double>& x, const std::vector<double>& V, const std::vector<double>& rim,
                            double H, int mode, const ImplicitSolid* solid = nullptr) {
  const size_t n = V.size();
  std::vector<std::uint64_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  const NeighborList nl = lists_for(x, ids, H);
  std::vector<double> normal(3 * n, 0.0), h(n);
  for (size_t i = 0; i < n; ++i) normal[3 * i + 2] = 1.0;
  const FilmNeighborRule rule{H, 0.2};
  if (mode < 0) {
    compute_numerical_height(n, x.data(), normal.data(), V.data(), nl, rule, h.data());
  } else {
    HeightCompensation c;
    c.mirror = mode & 1;
    c.rim_neighbours = mode & 2;
    std::vector<ImplicitSolid> solids;
    if (mode == 4) {
      c.mirror = c.rim_neighbours = true;
      solids = {*solid};
      c.solids = &solids;
      c.secant_offset = 0.5 * kDx;
    }
    compute_compensated_height(n, x.data(), normal.data(), V.data(), rim.data(), nl, rule, c, h.data());
  }
  return h;
}

const char* kModeNames[5] = {"plain, rim excluded", "mirror, rim excluded", "plain, rim included",
                             "mirror, rim included", "mirror, normal, +dx/2"};

// Hexagonal rows y = r·row (r = first_row..rows), x = (c + ½(r mod 2))·a; row 0 is the rim.
struct HexHalfPlane {
  std::vector<double> x, V, rim;
  std::vector<int> row;
};
HexHalfPlane hex_half_plane(int first_row, int rows, int columns, double dx) {
  HexHalfPlane p;
  const double a = dx * std::sqrt(2.0 / std::sqrt(3.0)), row = a * std::sqrt(3.0) / 2.0;
  for (int r = first_row; r <= rows; ++r)
    for (int c = -columns; c <= columns; ++c) {
      p.x.insert(p.x.end(), {(c + 0.5 * (r & 1)) * a, r * row, 0.0});
      p.V.push_back(kH0 * dx * dx);  // a·row = dx² per particle
      p.rim.push_back(r == 0 ? 1.0 : 0.0);
      p.row.push_back(r);
    }
  return p;
}

// Required: h next to a straight edge (rim row + plane wall through it) within 2% of the
// interior h, with the clone stamp and rim neighbours counted. The reference for each particle is
// its h in the same lattice continued past the edge (no truncation), so the error is purely the
// edge's. Measured for the four variants; the plain sum must miss by more, or the test shows nothing.
TEST(FilmBoundaries, StraightEdgeHeightWithinTwoPercent) {
  const double H = 4.0 * kDx;
  const int rows = 14, columns = 14;
  const HexHalfPlane cut = hex_half_plane(0, rows, columns, kDx);
  const HexHalfPlane full = hex_half_plane(-8, rows, columns, kDx);
  const std::vector<double> ref = heights(full.x, full.V, full.rim, H, -1);
  const double half_width = (columns - 6) * kDx;  // away from the lattice's side ends
  ImplicitSolid wall;
  wall.type = SolidType::kPlane;
  wall.axis = {0.0, 1.0, 0.0};
  double worst[5] = {0, 0, 0, 0, 0};
  for (int mode = 0; mode < 5; ++mode) {
    const std::vector<double> h = heights(cut.x, cut.V, cut.rim, H, mode, &wall);
    for (size_t i = 0; i < h.size(); ++i) {
      if (cut.rim[i] != 0.0 || std::fabs(cut.x[3 * i]) > half_width || cut.row[i] > 8) continue;
      const size_t k = i + static_cast<size_t>(8 * (2 * columns + 1));  // same particle in `full`
      ASSERT_EQ(cut.x[3 * i + 1], full.x[3 * k + 1]);
      worst[mode] = std::max(worst[mode], std::fabs(h[i] / ref[k] - 1.0));
    }
    std::printf("straight edge, %-22s max |h/h_interior - 1| = %.2e\n", kModeNames[mode], worst[mode]);
  }
  EXPECT_LT(worst[4], 0.02);
  EXPECT_GT(worst[2], 0.02);  // without the clone stamp the edge is clearly thin
}

// The same on a disk with a circular rim (ring layout): the mirror is not exact on a curved rim
// (§7.4); the error measured here is reported and bounded.
TEST(FilmBoundaries, CircularRimHeight) {
  const double H = 4.0 * kDx;
  const int rim_ring = 15;
  const testing::RingDisk cut = testing::ring_disk(rim_ring, rim_ring, kDx);
  const testing::RingDisk full = testing::ring_disk(rim_ring + 6, rim_ring + 6, kDx);
  auto volumes = [](const testing::RingDisk& d) {
    std::vector<double> V(d.area.size());
    for (size_t i = 0; i < V.size(); ++i) V[i] = kH0 * d.area[i];
    return V;
  };
  auto rims = [](const testing::RingDisk& d) {
    std::vector<double> r(d.layout.rim.begin(), d.layout.rim.end());
    return r;
  };
  const std::vector<double> ref = heights(full.layout.x, volumes(full), rims(full), H, -1);
  const ImplicitSolid rim = testing::ring_solid(rim_ring * kDx);
  double worst[5] = {0, 0, 0, 0, 0};
  for (int mode = 0; mode < 5; ++mode) {
    const std::vector<double> h = heights(cut.layout.x, volumes(cut), rims(cut), H, mode, &rim);
    for (size_t i = 0; i < h.size(); ++i) {
      if (cut.layout.rim[i] != 0 || cut.ring[i] < rim_ring - 6) continue;
      if (std::fabs(h[i] / ref[i] - 1.0) > worst[mode] && mode == 4 && std::getenv("TFSPH_DEBUG"))
        std::printf("  ring %d particle %zu: h/ref %.4f\n", cut.ring[i], i, h[i] / ref[i]);
      worst[mode] = std::max(worst[mode], std::fabs(h[i] / ref[i] - 1.0));  // same index: inner rings first
    }
    std::printf("circular rim R = %d dx, %-22s max |h/h_interior - 1| = %.2e\n", rim_ring, kModeNames[mode],
                worst[mode]);
  }
  // Required 3%. Measured with the solver's variant (mirror, normal, +Δx/2): 6.45e-3, a margin of
  // 4.6×; the plain sum with rim neighbours measures 4.76e-2 (so the second check has 3.7×).
  EXPECT_LT(worst[4], 0.03);
  EXPECT_LT(worst[4], 0.5 * worst[2]);
}

FilmParams soft_film() {
  FilmParams p;
  p.gamma0 = 1e-3;
  p.gamma_a = 0.0;
  p.rest_half_thickness = kH0;
  p.alpha_h = 1.0;
  p.cfl = 0.1;
  return p;
}

struct RimRun {
  double max_speed = 0.0, min_phi = std::numeric_limits<double>::infinity(), max_gap = 0.0, h_error0 = 0.0;
  size_t steps = 0, particles0 = 0, particles = 0;
  double reseeded = 0.0, volume_added = 0.0, volume0 = 0.0, volume = 0.0;
};

// Gap of each rim particle: φ of its nearest fluid film neighbour (as the reseeding rule).
double max_rim_gap(ParticleSet& ps, const FilmFields& f, const NeighborList& nl, const FilmSolver& solver, double t) {
  const double* x = ps.data(f.position);
  const double* b = ps.data(f.boundary);
  double worst = 0.0;
  for (size_t i = 0; i < ps.n_owned(); ++i) {
    if (b[i] == 0.0) continue;
    double best = std::numeric_limits<double>::infinity(), gap = 0.0;
    for (std::uint32_t j : nl.of(i)) {
      if (b[j] != 0.0) continue;
      double d[3];
      vec3::sub(&x[3 * j], &x[3 * i], d);
      const double d2 = vec3::dot(d, d);
      if (d2 < best && d2 < solver.support_radius() * solver.support_radius()) {
        best = d2;
        gap = solid_distance(solver.params().solids[0], &x[3 * j], t).phi;
      }
    }
    worst = std::max(worst, std::isinf(best) ? 1e300 : gap);
  }
  return worst;
}

RimRun run_disk_in_rim(FilmParams p, int rim_ring, size_t steps, double initial_velocity) {
  p.solids = {testing::ring_solid(rim_ring * kDx)};
  FilmSolver solver(p);
  const testing::RingDisk disk = testing::ring_disk(rim_ring, rim_ring, kDx);
  testing::SerialFilmContext context(testing::ring_disk_particles(solver, disk, kH0), solver.params().kernel_radius * kDx);
  const FilmFields& f = solver.fields();
  ParticleSet& ps = context.particles(kFilm);
  for (size_t i = 0; i < ps.n_owned(); ++i)
    if (ps.data(f.boundary)[i] == 0.0) ps.data(f.velocity)[3 * i + 1] = initial_velocity;
  solver.setup(context, {kDx, {}, {0, 0, 1}});
  RimRun r;
  r.particles0 = ps.n_owned();
  {
    // Largest deviation of h from its median over the fluid at the start (the rim's residual
    // error plus the ring layout's own unevenness).
    std::vector<double> hs;
    for (size_t i = 0; i < ps.n_owned(); ++i)
      if (ps.data(f.boundary)[i] == 0.0) hs.push_back(ps.data(f.h)[i]);
    std::vector<double> sorted = hs;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (double h : hs) r.h_error0 = std::max(r.h_error0, std::fabs(h / median - 1.0));
  }
  r.volume0 = solver.diagnostics(context).film_volume;
  double t = 0.0;
  for (size_t step = 0; step < steps; ++step) {
    const double dt = solver.stable_dt(context);
    solver.advance(context, dt, t, step);
    t += dt;
    const double* x = ps.data(f.position);
    const double* u = ps.data(f.velocity);
    const double* b = ps.data(f.boundary);
    for (size_t i = 0; i < ps.n_owned(); ++i) {
      if (b[i] != 0.0) continue;
      r.max_speed = std::max(r.max_speed, vec3::norm(&u[3 * i]));
      r.min_phi = std::min(r.min_phi, solid_distance(solver.params().solids[0], &x[3 * i], t).phi);
      EXPECT_TRUE(std::isfinite(x[3 * i]) && std::isfinite(u[3 * i])) << "step " << step;
    }
    r.max_gap = std::max(r.max_gap, max_rim_gap(ps, f, context.neighbors(kFilm), solver, t));
  }
  const FilmDiagnostics d = solver.diagnostics(context);
  r.steps = steps;
  r.particles = ps.n_owned();
  r.reseeded = d.reseeded_particles;
  r.volume_added = d.reseeded_volume;
  r.volume = d.film_volume;
  return r;
}

// A film at rest in a circular rim stays at rest. Unlike the free lattice (round-off only,
// test_film_validation), the rim row and the ring layout leave h uneven by ε = max|h/h̃ − 1|
// (measured at the start); the height pressure turns that into linear sound waves, whose
// velocity is at most c_s ε (a perturbation released from rest, d'Alembert) and twice that where
// a wave and its reflection from the wall overlap. So max|u| <= 2 c_s ε, c_s = √(2α_h γ0/(ρh0)).
TEST(FilmBoundaries, FilmAtRestInARimStaysAtRest) {
  FilmParams p = soft_film();
  const double c_s = std::sqrt(2.0 * p.alpha_h * p.gamma0 / (p.density * kH0));
  // Reseeding on (default threshold, every step), so "a film at rest reseeds nothing" is checked.
  FilmParams reseeding = p;
  reseeding.reseeding.enabled = true;
  reseeding.reseeding.interval = 0.0;
  const RimRun r = run_disk_in_rim(reseeding, 12, 150, 0.0);
  const double bound = 2.0 * c_s * r.h_error0;
  FilmParams symmetric = p;
  symmetric.boundary.near_wall_difference = false;
  const RimRun s = run_disk_in_rim(symmetric, 12, 150, 0.0);
  std::printf("film at rest in a rim, %zu steps: max|u| = %.3g m/s with the near-wall difference form, %.3g m/s "
              "symmetric everywhere; bound 2 c_s eps = %.3g m/s (eps = %.4f, c_s = %.3g m/s); min phi %.3g dx\n",
              r.steps, r.max_speed, s.max_speed, bound, r.h_error0, c_s, r.min_phi / kDx);
  EXPECT_LE(r.max_speed, bound);
  EXPECT_GE(r.min_phi, 0.0);
  EXPECT_EQ(r.reseeded, 0.0);
}

// Items 7 and 9: a disk in a circular rim (z-normal plane) with gravity in the plane and
// reseeding on, started with the fluid moving down at 0.3 m/s so the film pulls away from the
// top of the rim and piles against the bottom, 1000 steps: finite, no particle crosses the rim
// (φ >= 0), and reseeding keeps every rim particle's gap below its threshold at the end of every
// step (reseeding every step; between the pull-away and the next reseed the film moves < 0.1 Δx).
TEST(FilmBoundaries, DiskUnderGravityInARimWithReseeding) {
  FilmParams p = soft_film();
  p.gravity = {0.0, -2.0, 0.0};
  p.reseeding.enabled = true;
  p.reseeding.interval = 0.0;
  const RimRun r = run_disk_in_rim(p, 10, 1000, -0.3);
  std::printf("disk under gravity in a rim, %zu steps: %zu -> %zu particles, %.0f reseeded (+%.3g m³ of %.3g m³), "
              "max gap %.3f dx (threshold %.2f), min phi %.3f dx, max speed %.3g m/s\n",
              r.steps, r.particles0, r.particles, r.reseeded, r.volume_added, r.volume0, r.max_gap / kDx,
              p.reseeding.threshold, r.min_phi / kDx, r.max_speed);
  EXPECT_GE(r.min_phi, 0.0);
  EXPECT_GT(r.reseeded, 0.0);
  EXPECT_EQ(static_cast<double>(r.particles - r.particles0), r.reseeded);
  EXPECT_LE(r.max_gap, p.reseeding.threshold * kDx * (1.0 + 1e-12));
  // Reseeding adds the parents' volume: the film volume grows by exactly the counted amount
  // (the exact sums make this an equality up to one rounding of each total).
  EXPECT_NEAR(r.volume, r.volume0 + r.volume_added, 1e-12 * r.volume);
  // The control: without reseeding the same run opens the gap beyond the threshold.
  p.reseeding.enabled = false;
  const RimRun off = run_disk_in_rim(p, 10, 1000, -0.3);
  std::printf("  without reseeding: max gap %.3f dx\n", off.max_gap / kDx);
  EXPECT_GT(off.max_gap, p.reseeding.threshold * kDx);
}

TEST(FilmBoundaries, ReseedIdsAndSchedule) {
  EXPECT_EQ(reseed_id(5, 3), (std::uint64_t{1} << 63) | (std::uint64_t{3} << 28) | 5u);
  EXPECT_THROW(reseed_id(std::uint64_t{1} << 28, 0), Error);
  EXPECT_THROW(reseed_id(0, std::uint64_t{1} << 34), Error);  // bits 63..62 are the id kind
  EXPECT_NO_THROW(reseed_id((std::uint64_t{1} << 28) - 1, (std::uint64_t{1} << 34) - 1));
  // Kind tag 10 whatever the step and rim id: never a bulk id (01) nor a reserved one (11).
  EXPECT_EQ(particle_ids::kind_of(reseed_id(0, 0)), particle_ids::kReseededFilmKind);
  EXPECT_EQ(particle_ids::kind_of(reseed_id((std::uint64_t{1} << 28) - 1, (std::uint64_t{1} << 34) - 1)),
            particle_ids::kReseededFilmKind);
  EXPECT_EQ(particle_ids::kFirstBulkId, std::uint64_t{1} << 62);
  EXPECT_TRUE(is_reseeding_step(0.3, 0.1, 0.0));
  EXPECT_FALSE(is_reseeding_step(0.0, 0.4e-3, 1e-3));
  EXPECT_TRUE(is_reseeding_step(0.8e-3, 0.4e-3, 1e-3));
  EXPECT_TRUE(is_reseeding_step(0.6e-3, 0.4e-3, 1e-3));  // ends on the multiple
}

// find_reseed_children on one rim particle and one fluid particle 2Δx from a plane wall: a child
// per step with the scheme's id, at the midpoint plus an offset within ±σ along two tangents whose
// mean over many steps vanishes (unbiased, unlike the authors' positive-quadrant offset).
TEST(FilmBoundaries, ReseedChildrenAreUnbiasedAndKeyed) {
  ImplicitSolid wall;
  wall.type = SolidType::kPlane;
  wall.axis = {0.0, 1.0, 0.0};
  const std::vector<ImplicitSolid> solids = {wall};
  const std::vector<double> x = {0.0, 0.0, 0.0, 0.0, 2.0 * kDx, 0.0};
  const std::vector<double> normal = {0, 0, 1, 0, 0, 1}, boundary = {1.0, 0.0};
  const std::vector<std::uint64_t> ids = {7, 8};
  const NeighborList nl = lists_for(x, ids, 4 * kDx);
  ReseedInput in;
  in.n_owned = 2;
  in.x = x.data();
  in.normal = normal.data();
  in.boundary = boundary.data();
  in.ids = ids.data();
  in.neighbors = &nl;
  in.rule = {4 * kDx, 0.2};
  in.solids = &solids;
  in.spacing = kDx;
  in.wall_margin = 0.5 * kDx;
  const double sigma = in.settings.perturbation * kDx;
  double mean[2] = {0.0, 0.0};
  const int steps = 4000;
  for (int step = 0; step < steps; ++step) {
    in.step = static_cast<std::uint64_t>(step);
    const std::vector<ReseedChild> c = find_reseed_children(in);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].id, reseed_id(7, in.step));
    EXPECT_EQ(c[0].parent, 1u);
    const double dx = c[0].x[0], dy = c[0].x[1] - kDx;  // offset from the midpoint (0, Δx, 0)
    EXPECT_LE(std::fabs(dx), sigma * (1 + 1e-12));
    EXPECT_LE(std::fabs(dy), sigma * (1 + 1e-12));
    EXPECT_EQ(c[0].x[2], 0.0);
    mean[0] += dx / steps;
    mean[1] += dy / steps;
  }
  // Uniform on [−σ, σ): standard deviation σ/√3 per draw, so the mean of 4000 is within
  // 5 × σ/√(3·4000) of 0 unless biased (the authors' offset has mean σ/2 = 0.15 Δx).
  const double tolerance = 5.0 * sigma / std::sqrt(3.0 * steps);
  EXPECT_LT(std::fabs(mean[0]), tolerance);
  EXPECT_LT(std::fabs(mean[1]), tolerance);
  // Probability 0: never; a gap below the threshold: never; fluid within 0.05Δx of the wall
  // does not count as the nearest.
  in.settings.probability = 0.0;
  EXPECT_TRUE(find_reseed_children(in).empty());
  in.settings.probability = 1.0;
  in.settings.threshold = 2.5;
  EXPECT_TRUE(find_reseed_children(in).empty());
  in.settings.threshold = 1.5;
  std::vector<double> x3 = {0.0, 0.0, 0.0, 0.0, 2.0 * kDx, 0.0, 0.5 * kDx, 0.01 * kDx, 0.0};
  const std::vector<double> normal3 = {0, 0, 1, 0, 0, 1, 0, 0, 1}, boundary3 = {1.0, 0.0, 0.0};
  const std::vector<std::uint64_t> ids3 = {7, 8, 9};
  const NeighborList nl3 = lists_for(x3, ids3, 4 * kDx);
  in.n_owned = 3;
  in.x = x3.data();
  in.normal = normal3.data();
  in.boundary = boundary3.data();
  in.ids = ids3.data();
  in.neighbors = &nl3;
  const std::vector<ReseedChild> c = find_reseed_children(in);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].parent, 1u);
}

// Restart with reseeding on: save after 40 steps (particles, save_state), load into a new
// solver, continue 40 steps; state and counters bitwise equal to the uninterrupted run.
TEST(FilmBoundaries, RestartWithReseedingIsBitwise) {
  FilmParams p = soft_film();
  p.gravity = {0.0, -2.0, 0.0};
  p.reseeding.enabled = true;
  p.reseeding.interval = 0.0;
  p.reseeding.threshold = 1.2;
  p.reseeding.probability = 0.7;
  p.solids = {testing::ring_solid(8 * kDx)};
  p.solids[0].velocity = {0.0, 0.2, 0.0};  // a moving rim: film.time must come back with the restart
  const testing::RingDisk disk = testing::ring_disk(8, 8, kDx);
  auto start = [&](FilmSolver& solver) {
    auto c = std::make_unique<testing::SerialFilmContext>(testing::ring_disk_particles(solver, disk, kH0), 4 * kDx);
    ParticleSet& ps = c->particles(kFilm);
    for (size_t i = 0; i < ps.n_owned(); ++i)
      if (ps.data(solver.fields().boundary)[i] == 0.0) ps.data(solver.fields().velocity)[3 * i + 1] = -0.5;
    return c;
  };
  FilmSolver a(p);
  auto ca = start(a);
  a.setup(*ca, {kDx, {}, {0, 0, 1}});
  double t = 0.0;
  std::uint64_t step = 0;
  for (; step < 40; ++step) {
    const double dt = a.stable_dt(*ca);
    a.advance(*ca, dt, t, step);
    t += dt;
  }
  PhysicsState saved;
  a.save_state(saved);
  ASSERT_EQ(saved.scalars.count("film.time"), 1u);
  EXPECT_EQ(saved.scalars.at("film.time"), t);
  const double reseeded_at_restart = saved.scalars.at("film.reseeded_particles");
  FilmSolver b(p);
  FieldRegistry registry;
  b.declare_fields(registry);
  // The checkpoint holds the kCheckpointed fields only: copy those, leave the rest zero.
  const ParticleSet& pa = ca->particles(kFilm);
  ParticleSet restored(kFilm, registry);
  restored.resize_owned(pa.n_owned());
  for (size_t i = 0; i < pa.n_owned(); ++i) restored.ids()[i] = pa.ids()[i];
  for (FieldId fid = 0; fid < registry.size(); ++fid) {
    if (!registry.spec(fid).has(kCheckpointed)) continue;
    const size_t c = static_cast<size_t>(registry.spec(fid).components);
    std::memcpy(restored.data(fid), pa.data(fid), sizeof(double) * c * pa.n_owned());
  }
  testing::SerialFilmContext cb(std::move(restored), 4 * kDx);
  b.load_state(cb, saved);
  const double t_restart = t;
  for (std::uint64_t s = step; s < 80; ++s) {
    const double dt = a.stable_dt(*ca);
    a.advance(*ca, dt, t, s);
    t += dt;
  }
  double tb = t_restart;
  for (std::uint64_t s = step; s < 80; ++s) {
    const double dt = b.stable_dt(cb);
    b.advance(cb, dt, tb, s);
    tb += dt;
  }
  EXPECT_EQ(t, tb);
  const ParticleSet& x = ca->particles(kFilm);
  const ParticleSet& y = cb.particles(kFilm);
  ASSERT_EQ(x.n_owned(), y.n_owned());
  const FilmFields& f = a.fields();
  size_t mismatches = 0;
  for (FieldId fid : {f.position, f.velocity, f.normal, f.h, f.h_adv, f.mass, f.half_volume}) {
    const size_t c = static_cast<size_t>(registry.spec(fid).components);
    for (size_t i = 0; i < x.n_owned(); ++i) {
      EXPECT_EQ(x.ids()[i], y.ids()[i]);
      if (std::memcmp(&x.data(fid)[c * i], &y.data(fid)[c * i], sizeof(double) * c) != 0) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  const FilmDiagnostics da = a.diagnostics(*ca), db = b.diagnostics(cb);
  EXPECT_GT(reseeded_at_restart, 0.0);
  EXPECT_GT(da.reseeded_particles, reseeded_at_restart);  // the restarted half reseeds too
  EXPECT_EQ(da.reseeded_particles, db.reseeded_particles);
  EXPECT_EQ(da.reseeded_volume, db.reseeded_volume);
  std::printf("restart with reseeding (rim moving at 0.2 m/s): %.0f particles reseeded by step 40, %.0f by step 80, "
              "%zu particles\n", reseeded_at_restart, da.reseeded_particles, x.n_owned());

  // Without film.time the restart is refused (a moving solid would be put back at t = 0).
  PhysicsState no_time = saved;
  no_time.scalars.erase("film.time");
  FilmSolver c(p);
  FieldRegistry registry_c;
  c.declare_fields(registry_c);
  testing::SerialFilmContext cc(testing::ring_disk_particles(c, disk, kH0), 4 * kDx);
  EXPECT_THROW(c.load_state(cc, no_time), Error);
  // A rim marker naming no solid is refused on restart as on setup.
  FilmSolver d(p);
  FieldRegistry registry_d;
  d.declare_fields(registry_d);
  ParticleSet bad = testing::ring_disk_particles(d, disk, kH0);
  for (size_t i = 0; i < bad.n_owned(); ++i)
    if (bad.data(d.fields().boundary)[i] != 0.0) {
      bad.data(d.fields().boundary)[i] = 2.0;  // solid 1 of a list of one
      break;
    }
  testing::SerialFilmContext cd(std::move(bad), 4 * kDx);
  try {
    d.load_state(cd, saved);
    ADD_FAILURE() << "restart accepted a rim marker naming no solid";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("boundary 2"), std::string::npos) << e.what();
  }
}

// Items 1, 2 and 7 of the review: bad reseeding input stops at setup, naming the deck key.
TEST(FilmBoundaries, ReseedingInputIsChecked) {
  const std::string head = "schema_version: 1\nrun: {end_time: 1}\nscene: {type: disk_film}\n";
  const std::string rim = "boundaries:\n  - {type: circular_rim, radius: 0.5, wire_radius: 0.01}\n";
  auto error_of = [](const std::string& text) -> std::string {
    try {
      film_params_from_deck(Deck::from_text(text, "deck.yaml"));
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  // Reseeding without solids (line 4 holds the key).
  std::string m = error_of(head + "film:\n  reseeding: {enabled: true}\n");
  EXPECT_NE(m.find("deck.yaml:5"), std::string::npos) << m;
  EXPECT_NE(m.find("film.reseeding.enabled"), std::string::npos) << m;
  // A threshold not above wall_margin + 0.5 = 1 spacing.
  m = error_of(head + rim + "film:\n  reseeding: {enabled: true, threshold: 1.0}\n");
  EXPECT_NE(m.find("deck.yaml:7"), std::string::npos) << m;
  EXPECT_NE(m.find("film.reseeding.threshold"), std::string::npos) << m;
  EXPECT_EQ(error_of(head + rim + "film:\n  reseeding: {enabled: true, threshold: 1.01}\n"), "");
  EXPECT_EQ(error_of(head + "film:\n  reseeding: {enabled: false, threshold: 0.5}\n"), "");  // off: harmless

  // A rim id beyond the 28 bits of the reseeded ids is refused at setup, not at the first reseed.
  FilmParams p = soft_film();
  p.solids = {testing::ring_solid(8 * kDx)};
  p.reseeding.enabled = true;
  FilmSolver solver(p);
  ParticleSet ps = testing::ring_disk_particles(solver, testing::ring_disk(8, 8, kDx), kH0);
  for (size_t i = 0; i < ps.n_owned(); ++i)
    if (ps.data(solver.fields().boundary)[i] != 0.0) ps.ids()[i] += std::uint64_t{1} << 28;
  testing::SerialFilmContext context(std::move(ps), 4 * kDx);
  try {
    solver.setup(context, {kDx, {}, {0, 0, 1}});
    ADD_FAILURE() << "setup accepted a rim id >= 2^28 with reseeding on";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rim ids must be <"), std::string::npos) << e.what();
  }
}

// Item 4 of the review: κ_c and the diffusion next to a rim particle whose own h is that of a
// half neighbourhood (V/h doubled). A flat hexagonal half plane bent into z = κ x²/2, rim row 0.
TEST(FilmBoundaries, CurvatureAndDiffusionTreatRimNeighbours) {
  const double H = 4.0 * kDx;
  HexHalfPlane lattice = hex_half_plane(0, 10, 10, kDx);
  const size_t n = lattice.V.size();
  const double kappa = 2.0;  // 1/m
  for (size_t i = 0; i < n; ++i) lattice.x[3 * i + 2] = 0.5 * kappa * lattice.x[3 * i] * lattice.x[3 * i];
  std::vector<std::uint64_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  const NeighborList nl = lists_for(lattice.x, ids, H);
  std::vector<double> normal(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const double slope = kappa * lattice.x[3 * i], len = std::sqrt(1.0 + slope * slope);
    normal[3 * i] = -slope / len;
    normal[3 * i + 1] = 0.0;
    normal[3 * i + 2] = 1.0 / len;
  }
  const FilmNeighborRule rule{H, 0.2};
  std::vector<double> h(n, kH0), h_rim_halved(n, kH0);
  for (size_t i = 0; i < n; ++i)
    if (lattice.rim[i] != 0.0) h_rim_halved[i] = 0.5 * kH0;
  // Eq. (21) as written (the fit is exact under any weights, so it cannot show the area).
  const CurvatureOptions paper{CurvatureScheme::kPaperLaplacian, false};
  std::vector<double> uniform(n), with_rims(n), ignored(n);
  compute_mean_curvature(n, lattice.x.data(), normal.data(), lattice.V.data(), h.data(), nl, rule, uniform.data(), paper);
  compute_mean_curvature(n, lattice.x.data(), normal.data(), lattice.V.data(), h_rim_halved.data(), nl, rule,
                         with_rims.data(), paper, lattice.rim.data());
  compute_mean_curvature(n, lattice.x.data(), normal.data(), lattice.V.data(), h_rim_halved.data(), nl, rule,
                         ignored.data(), paper);
  size_t differ = 0, checked = 0;
  for (size_t i = 0; i < n; ++i) {
    if (lattice.rim[i] != 0.0 || lattice.row[i] > 3) continue;
    ++checked;
    // A_j := A_i = V/h0 exactly: the same sum as with every h = h0, bit for bit.
    EXPECT_EQ(with_rims[i], uniform[i]) << i;
    if (ignored[i] != uniform[i]) ++differ;
  }
  EXPECT_GT(checked, 0u);
  EXPECT_EQ(differ, checked);  // without `boundary` the doubled rim area does show

  // Diffusion: uniform c = 1 on the fluid, 5 on the rim. With `boundary` nothing flows from the
  // rim (the fluid stays at 1 exactly) and the rim keeps its value; without, the fluid next to it
  // rises. Σ A_i c_i over the fluid is conserved for any c (round-off, relative 1e-14: a few
  // hundred terms of O(1) with ulp 2e-16).
  std::vector<double> c(n), updated(n), plain(n);
  for (size_t i = 0; i < n; ++i) c[i] = lattice.rim[i] != 0.0 ? 5.0 : 1.0;
  const double dt = 1e-3, D = 0.01;  // dt·D·Σ A L̄ ≈ 0.3 (stable)
  const DiffusedField field{c.data(), D, updated.data()};
  const DiffusedField field_plain{c.data(), D, plain.data()};
  diffuse_fields(n, lattice.x.data(), normal.data(), lattice.V.data(), h_rim_halved.data(), nl, rule, dt,
                 std::span<const DiffusedField>(&field, 1), lattice.rim.data());
  diffuse_fields(n, lattice.x.data(), normal.data(), lattice.V.data(), h_rim_halved.data(), nl, rule, dt,
                 std::span<const DiffusedField>(&field_plain, 1));
  size_t rose = 0;
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(updated[i], c[i]) << i;
    if (lattice.rim[i] == 0.0 && plain[i] > 1.0) ++rose;
  }
  EXPECT_GT(rose, 0u);
  double before = 0.0, after = 0.0, scale = 0.0;
  for (size_t i = 0; i < n; ++i) c[i] = lattice.rim[i] != 0.0 ? 5.0 : 1.0 + std::sin(37.0 * lattice.x[3 * i]);
  diffuse_fields(n, lattice.x.data(), normal.data(), lattice.V.data(), h_rim_halved.data(), nl, rule, dt,
                 std::span<const DiffusedField>(&field, 1), lattice.rim.data());
  for (size_t i = 0; i < n; ++i) {
    if (lattice.rim[i] != 0.0) continue;
    const double A = lattice.V[i] / h_rim_halved[i];
    before += A * c[i];
    after += A * updated[i];
    scale += A * std::fabs(c[i]);
  }
  EXPECT_NEAR(after, before, 1e-14 * scale);
}

}  // namespace
}  // namespace tfsph
