// Initial particles of the rim scenes (scenes/rim_scenes.hpp): rim flags, counts, lattice
// spacing, the two-half factors, the Perlin perturbation and the half bubble's closed volume.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "config/deck.hpp"
#include "core/error.hpp"
#include "geometry/vec3.hpp"
#include "scenes/film_scene.hpp"

namespace {

using namespace tfsph;
constexpr double kPi = std::numbers::pi;

FilmSceneParticles make(const std::string& scene, const std::vector<std::string>& overrides = {}) {
  const std::string text = "schema_version: 1\nrun: {end_time: 1.0}\nscene:\n" + scene +
                           "film: {rest_half_thickness: 2.0e-7, density: 1000.0}\n";
  return make_film_scene_particles(Deck::from_text(text, "test.yaml", overrides));
}

double nearest_distance(const FilmSceneParticles& s, size_t i) {
  double best = INFINITY;
  for (size_t j = 0; j < s.size(); ++j) {
    if (j == i) continue;
    double d[3];
    vec3::sub(&s.position[3 * i], &s.position[3 * j], d);
    best = std::min(best, vec3::norm(d));
  }
  return best;
}

TEST(RimScenes, RimDiskRingAndHexagonalLattice) {
  const auto s = make("  {type: rim_disk, radius: 0.2, spacing: 0.01, axis: [0, 1, 0]}\n");
  size_t rim = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double r = std::hypot(s.position[3 * i], s.position[3 * i + 2]);
    EXPECT_EQ(s.position[3 * i + 1], 0.0);  // in the plane ⟂ axis = y
    EXPECT_EQ(s.normal[3 * i + 1], 1.0);
    if (s.boundary[i] == 1.0) {
      ++rim;
      EXPECT_NEAR(r, 0.2, 1e-12);
    } else {
      EXPECT_EQ(s.boundary[i], 0.0);
      EXPECT_LE(r, 0.19 + 1e-12);
    }
    EXPECT_EQ(s.mass[i], 0.0);  // ρV set by the solver
    EXPECT_EQ(s.h_adv[i], 0.0);
  }
  EXPECT_EQ(rim, static_cast<size_t>(std::llround(2 * kPi * 0.2 / 0.01)));  // 2πR/Δx (reference-code §1.12)
  // Hexagonal lattice without jitter: every interior particle's nearest neighbour is Δx away,
  // and the volume is h0 × the hexagon cell √3/2 Δx².
  EXPECT_NEAR(nearest_distance(s, 0), 0.01, 1e-12);
  EXPECT_NEAR(s.half_volume[0], 2e-7 * std::sqrt(3.0) / 2 * 1e-4, 1e-24);
}

TEST(RimScenes, RimDiskTwoHalves) {
  const auto s = make("  {type: rim_disk, radius: 0.2, spacing: 0.02, axis: [0, 1, 0], up: [0, 0, 1],\n"
                      "   upper_density_factor: 4.0, lower_height_factor: 1.5}\n");
  const double V0 = 2e-7 * std::sqrt(3.0) / 2 * 4e-4;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.position[3 * i + 2] > 0) {
      EXPECT_DOUBLE_EQ(s.half_volume[i], V0);
      EXPECT_DOUBLE_EQ(s.mass[i], 4.0 * 1000.0 * V0);
    } else {
      EXPECT_DOUBLE_EQ(s.half_volume[i], 1.5 * V0);
      EXPECT_EQ(s.mass[i], 0.0);
    }
  }
}

// The seeded interface (scene.interface_amplitude): a single mode n = 3 of rms A = 0.02 m is the
// cosine √2 A cos(3πs/R + φ), so every heavy particle lies above −√2 A and every light one below
// +√2 A (exact bounds, |cos| <= 1); and since that cosine spans several wavelengths across the
// disk, both halves cross z = 0 somewhere (which fails if the amplitude were ignored).
// Deterministic: the same seed gives the same split, another seed another one.
TEST(RimScenes, RimDiskSeededInterface) {
  const std::string scene =
      "  {type: rim_disk, radius: 0.2, spacing: 0.01, axis: [0, 1, 0], up: [0, 0, 1],\n"
      "   upper_density_factor: 4.0, lower_height_factor: 1.5, interface_amplitude: 0.02,\n"
      "   interface_mode_min: 3, interface_mode_max: 3}\n";
  const auto s = make(scene);
  const double bound = std::sqrt(2.0) * 0.02 + 1e-12;
  size_t heavy_below = 0, light_above = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double z = s.position[3 * i + 2];
    const bool heavy = s.mass[i] > 0.0;  // the upper half carries an explicit mass
    if (heavy) EXPECT_GT(z, -bound);
    else EXPECT_LT(z, bound);
    heavy_below += heavy && z < -0.005;
    light_above += !heavy && z > 0.005;
  }
  EXPECT_GT(heavy_below, 5u);
  EXPECT_GT(light_above, 5u);
  const auto again = make(scene);
  EXPECT_EQ(again.mass, s.mass);
  const auto other = make(scene, {"run.seed=7"});
  EXPECT_NE(other.mass, s.mass);
  // Bad input names the key: modes out of order, an amplitude of half the radius.
  for (const std::string& bad : {std::string("scene.interface_mode_max=2"), std::string("scene.interface_amplitude=0.1")}) {
    try {
      make(scene, {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find('='))), std::string::npos) << e.what();
    }
  }
}

TEST(RimScenes, SquareFrameOuterRow) {
  const auto s = make("  {type: square_frame, size: 1.0, spacing: 0.05, rim_rows: 2}\n");
  size_t rim = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double m = std::max(std::fabs(s.position[3 * i]), std::fabs(s.position[3 * i + 1]));
    if (s.boundary[i] == 1.0) {
      ++rim;
      EXPECT_TRUE(std::fabs(m - 0.5) < 1e-12 || std::fabs(m - 0.55) < 1e-12) << m;
    } else {
      EXPECT_LE(m, 0.45 + 1e-12);
    }
  }
  EXPECT_EQ(rim, 4u * 20u + 4u * 22u);  // 4 round(2a/Δx) per square, a = 0.5 and 0.55
}

TEST(RimScenes, CatenoidRimsAtBothEnds) {
  const auto s = make("  {type: catenoid, radius: 0.1, separation: 0.066, spacing: 0.005}\n");
  const auto around = static_cast<size_t>(std::llround(2 * kPi * 0.1 / 0.005));
  size_t rims[3] = {0, 0, 0};
  for (size_t i = 0; i < s.size(); ++i) {
    const double* x = &s.position[3 * i];
    EXPECT_NEAR(std::hypot(x[0], x[1]), 0.1, 1e-12);
    EXPECT_NEAR(s.normal[3 * i] * x[0] + s.normal[3 * i + 1] * x[1], 0.1, 1e-12);  // radial outward
    const int b = static_cast<int>(s.boundary[i]);
    ++rims[b];
    if (b == 1) {
      EXPECT_NEAR(x[2], -0.033, 1e-12);
    } else if (b == 2) {
      EXPECT_NEAR(x[2], 0.033, 1e-12);
    } else {
      EXPECT_LT(std::fabs(x[2]), 0.033 - 1e-3);
    }
  }
  EXPECT_EQ(rims[1], around);
  EXPECT_EQ(rims[2], around);
  EXPECT_EQ(s.size() % around, 0u);
}

// The gas volume the solver computes (film/bubble_gas.hpp): Σ ⅓ A n·(x − c) about the centroid c,
// with A = V/h0 here (h = h0 at rest).
double pyramid_volume(const FilmSceneParticles& s) {
  double c[3] = {0, 0, 0};
  for (size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) c[k] += s.position[3 * i + k] / static_cast<double>(s.size());
  double v = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    double d[3];
    vec3::sub(&s.position[3 * i], c, d);
    v += s.half_volume[i] / 2e-7 * vec3::dot(&s.normal[3 * i], d) / 3.0;
  }
  return v;
}

TEST(RimScenes, HalfBubbleClosedVolume) {
  const double R = 0.25;
  const auto closed = make("  {type: half_bubble, radius: 0.25, film_particles: 1500, mirror_closure: true}\n");
  size_t free = 0;
  for (size_t i = 0; i < closed.size(); ++i) {
    const double z = closed.position[3 * i + 2];
    if (closed.boundary[i] == 0.0) {
      ++free;
      EXPECT_GT(z, 0.0);
    }
  }
  // film_particles counts the hemisphere; the band 0 <= z < Δx/2 is fixed too, about
  // πR/(2Δx) ≈ 34 of them (Δx = 0.0114 m), so about 1466 are free.
  EXPECT_GT(free, 1430u);
  EXPECT_LT(free, 1500u);
  // Closed by the mirror: the pyramid sum is the sphere's volume, within the sampling error of
  // an even 3000-point sphere (area weights exact, positions on the sphere: < 0.1%).
  EXPECT_NEAR(pyramid_volume(closed), 4.0 / 3.0 * kPi * R * R * R, 1e-3 * 4.0 / 3.0 * kPi * R * R * R);
  // Open at the plane, the sum about the centroid misses the cone over the base disk:
  // 2πR³/3 − ⅓πR²·(R/2) = πR³/2, i.e. 75% of the hemisphere's volume for an exact hemisphere
  // (the centroid of a hemispherical shell is R/2 up); the rim band just below the plane adds a
  // few per cent. So between 70% and 85% of 2πR³/3, far from the closed value.
  const auto open = make("  {type: half_bubble, radius: 0.25, film_particles: 1500, mirror_closure: false}\n");
  const double hemisphere = 2.0 / 3.0 * kPi * R * R * R;
  EXPECT_GT(pyramid_volume(open), 0.70 * hemisphere);
  EXPECT_LT(pyramid_volume(open), 0.85 * hemisphere);
}

TEST(RimScenes, PerlinPerturbationDeterministicAndBounded) {
  const std::string scene =
      "  {type: square_frame, size: 1.0, spacing: 0.05, perlin: {volume_amplitude: 0.2, density_amplitude: 0.3, "
      "frequency: 3.0}}\n";
  const auto a = make(scene), b = make(scene);
  const auto c = make(scene, {"run.seed=2"});
  const double V0 = 2e-7 * std::sqrt(3.0) / 2 * 0.05 * 0.05;
  double spread = 0;
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.half_volume[i], b.half_volume[i]);
    EXPECT_EQ(a.mass[i], b.mass[i]);
    differ += a.half_volume[i] != c.half_volume[i];
    const double rv = a.half_volume[i] / V0 - 1, rm = a.mass[i] / (1000.0 * a.half_volume[i]) - 1;
    // |noise| < 1.1 (tests/geometry/test_perlin_noise.cpp), so |ΔV/V| < 0.2 × 1.1.
    EXPECT_LT(std::fabs(rv), 0.22);
    EXPECT_LT(std::fabs(rm), 0.33);
    spread = std::max(spread, std::fabs(rv));
  }
  EXPECT_GT(spread, 0.05);  // it does perturb
  EXPECT_GT(differ, a.size() / 2);  // another seed, another pattern
}

}  // namespace

namespace {

TEST(RimScenes, BoundariesMustMatchTheScene) {
  const std::string scene = "  {type: catenoid, radius: 0.1, separation: 0.066, spacing: 0.005}\n";
  const std::string rims =
      "boundaries:\n"
      "  - {type: circular_rim, center: [0, 0, -0.033], axis: [0, 0, 1], radius: 0.1}\n"
      "  - {type: circular_rim, center: [0, 0, 0.033], axis: [0, 0, -1], radius: 0.1}\n";
  auto deck = [&](const std::string& extra) {
    return Deck::from_text("schema_version: 1\nrun: {end_time: 1.0}\nscene:\n" + scene + extra, "test.yaml");
  };
  EXPECT_NO_THROW(make_film_scene_particles(deck(rims)));  // either axis sign
  EXPECT_NO_THROW(make_film_scene_particles(deck("")));    // no walls: fixed rims only
  std::string moved = rims;
  moved.replace(moved.find("0.033]"), 5, "0.035");
  EXPECT_THROW(make_film_scene_particles(deck(moved)), Error);
  EXPECT_THROW(make_film_scene_particles(deck(rims.substr(0, rims.rfind("  -")))), Error);  // one rim missing
}

// The compensation and the reseeding assume one rim row (film/film_solver.hpp): a band of rows
// with walls is refused unless both are off, and the message names scene.rim_rows.
TEST(RimScenes, SeveralRimRowsWithWallsNeedCompensationAndReseedingOff) {
  const std::string rims =
      "scene: {type: catenoid, radius: 0.1, separation: 0.066, spacing: 0.005, rim_rows: 2}\n"
      "boundaries:\n"
      "  - {type: circular_rim, center: [0, 0, -0.033], axis: [0, 0, 1], radius: 0.1}\n"
      "  - {type: circular_rim, center: [0, 0, 0.033], axis: [0, 0, 1], radius: 0.1}\n";
  auto deck = [&](const std::vector<std::string>& overrides) {
    return Deck::from_text("schema_version: 1\nrun: {end_time: 1.0}\n" + rims, "test.yaml", overrides);
  };
  try {
    make_film_scene_particles(deck({}));
    ADD_FAILURE() << "two rim rows with compensation on were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scene.rim_rows"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("film.boundary.compensation"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_film_scene_particles(deck({"film.boundary.compensation=false", "film.reseeding.enabled=true"})), Error);
  EXPECT_NO_THROW(make_film_scene_particles(deck({"film.boundary.compensation=false"})));
}

}  // namespace
