// Surfactant and vorticity transport, the advected height, the bubble gas and the parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "config/deck.hpp"
#include "core/error.hpp"
#include "core/exact_sum.hpp"
#include "core/random.hpp"
#include "film/advected_height.hpp"
#include "film/bubble_gas.hpp"
#include "film/film_fields.hpp"
#include "film/film_forces.hpp"
#include "film/film_operators.hpp"
#include "film/film_params.hpp"
#include "film/transport.hpp"
#include "film_test_support.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct CurvedFilm {
  testing::Layout layout;
  std::vector<double> V, h, gamma_field;
  NeighborList list;
  FilmNeighborRule rule{};
  size_t n = 0;
};

// A jittered sphere with tilted normals and uneven h and V: nothing about it is symmetric.
CurvedFilm rough_sphere(size_t n) {
  CurvedFilm film;
  film.layout = testing::fibonacci_sphere(n, 1.0);
  film.n = n;
  const CounterRandom random(11);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      film.layout.x[3 * i + k] += 0.2 * film.layout.spacing * (random.uniform(i, 0, RandomStream::kTest, k) - 0.5);
      film.layout.normal[3 * i + k] += 0.1 * (random.uniform(i, 0, RandomStream::kTest, 3 + k) - 0.5);
    }
    vec3::normalize(&film.layout.normal[3 * i]);
    film.h.push_back(1e-7 * (1.0 + 0.5 * random.uniform(i, 0, RandomStream::kTest, 6)));
    film.V.push_back(film.h.back() * film.layout.area_per_particle * (1.0 + 0.3 * random.uniform(i, 0, RandomStream::kTest, 7)));
  }
  film.rule = {4.0 * film.layout.spacing, 0.2};
  std::vector<std::uint64_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  film.list = build_neighbor_list(film.layout.x, n, ids, film.rule.support);
  return film;
}

TEST(FilmTransport, SurfaceTensionIsLinearInSurfactant) {
  const double surfactant[3] = {0.0, 0.5, 1.0};
  double gamma[3];
  compute_surface_tension(3, surfactant, 0.072, 0.07, gamma);
  EXPECT_DOUBLE_EQ(gamma[0], 0.072);
  EXPECT_DOUBLE_EQ(gamma[1], 0.072 - 0.035);
  EXPECT_DOUBLE_EQ(gamma[2], 0.072 - 0.07);
}

TEST(FilmTransport, DiffusionConservesTotalSurfactantToRoundOff) {
  CurvedFilm film = rough_sphere(3000);
  const CounterRandom random(5);
  std::vector<double> surfactant(film.n), zeta(film.n), new_surfactant(film.n), new_zeta(film.n);
  for (size_t i = 0; i < film.n; ++i) {
    surfactant[i] = random.uniform(i, 1, RandomStream::kTest, 0);
    zeta[i] = random.uniform(i, 1, RandomStream::kTest, 1) - 0.5;
  }
  const double D = 2e-3, dt = 0.4;  // dt·D·max Σ A L ≈ 0.4: inside the stable range
  const DiffusedField fields[2] = {{surfactant.data(), D, new_surfactant.data()}, {zeta.data(), 0.5 * D, new_zeta.data()}};
  diffuse_fields(film.n, film.layout.x.data(), film.layout.normal.data(), film.V.data(), film.h.data(), film.list,
                 film.rule, dt, fields);
  ExactAccumulator before, after, vort_before, vort_after;
  double scale = 0.0, variance_before = 0.0, variance_after = 0.0;
  for (size_t i = 0; i < film.n; ++i) {
    const double area = film.V[i] / film.h[i];
    before.add(area * surfactant[i]);
    after.add(area * new_surfactant[i]);
    vort_before.add(area * zeta[i]);
    vort_after.add(area * new_zeta[i]);
    scale += area * (std::fabs(surfactant[i]) + std::fabs(new_surfactant[i] - surfactant[i]) * 100);
    variance_before += area * std::pow(surfactant[i] - 0.5, 2);
    variance_after += area * std::pow(new_surfactant[i] - 0.5, 2);
  }
  // Pair fluxes cancel exactly; what remains is the rounding of each update and of A_i Γ_i
  // (a few eps of A_i(|Γ_i| + Σ_j|flux_ij|), Σ_j|flux| <= ~100 |net flux| for random data).
  const double change = after.value() - before.value();
  std::printf("diffusion: total %.17g -> %.17g (change %.2e, round-off scale %.2e)\n", before.value(), after.value(),
              change, scale * kEps);
  EXPECT_LE(std::fabs(change), 8 * kEps * scale);
  EXPECT_LE(std::fabs(vort_after.value() - vort_before.value()), 8 * kEps * scale);
  const double stiffness = laplacian_stiffness(film.n, film.layout.x.data(), film.layout.normal.data(), film.V.data(),
                                               film.h.data(), film.list, film.rule);
  std::printf("variance %.6g -> %.6g, dt D s = %.3g\n", variance_before, variance_after, dt * D * stiffness);
  EXPECT_LT(variance_after, 0.9 * variance_before);  // and it does diffuse

  // Algorithm 3 line 4 verbatim (L_ij at i only) drifts on this curved, uneven film.
  ExactAccumulator verbatim;
  for (size_t i = 0; i < film.n; ++i) {
    double sum = 0.0;
    FilmPair pair;
    for (std::uint32_t j : film.list.of(i)) {
      if (!film_pair(film.rule, &film.layout.x[3 * i], &film.layout.normal[3 * i], &film.layout.x[3 * j],
                     &film.layout.normal[3 * j], pair))
        continue;
      sum += film.V[j] / film.h[j] * (surfactant[j] - surfactant[i]) * laplacian_weight(pair.rt_len, film.rule.support);
    }
    verbatim.add(film.V[i] / film.h[i] * (surfactant[i] + dt * D * sum));
  }
  EXPECT_GT(std::fabs(verbatim.value() - before.value()), 1e4 * 8 * kEps * scale);
}

TEST(FilmTransport, DiffusionMatchesAlgorithm3OnAFlatFilm) {
  testing::Layout layout = testing::square_patch(15, 0.01);
  const size_t n = layout.size();
  std::vector<double> V(n, 4e-11), h(n, 4e-7), c(n), updated(n);
  for (size_t i = 0; i < n; ++i) c[i] = std::sin(30.0 * layout.x[3 * i]) + layout.x[3 * i + 1];
  std::vector<std::uint64_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  const FilmNeighborRule rule{0.04, 0.2};
  const NeighborList list = build_neighbor_list(layout.x, n, ids, rule.support);
  const DiffusedField field{c.data(), 1e-3, updated.data()};
  diffuse_fields(n, layout.x.data(), layout.normal.data(), V.data(), h.data(), list, rule, 0.05,
                 std::span<const DiffusedField>(&field, 1));
  std::vector<double> laplacian(n);
  surface_laplacian(n, layout.x.data(), layout.normal.data(), V.data(), h.data(), c.data(), list, rule, laplacian.data());
  // On a flat film L̄_ij = L_ij, so the step is c + dt D ∇²c of eq. (13) up to round-off.
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(updated[i], c[i] + 0.05 * 1e-3 * laplacian[i], 1e-13);
}

TEST(FilmTransport, VortexProfileIsCompact) {
  EXPECT_DOUBLE_EQ(vortex_profile(0.0, 2.0), 1.0);
  EXPECT_NEAR(vortex_profile(1.0, 2.0), 0.5, 1e-15);
  EXPECT_EQ(vortex_profile(2.0, 2.0), 0.0);
  EXPECT_EQ(vortex_profile(5.0, 2.0), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Advected height

TEST(FilmAdvectedHeight, AdvectionDilatationAndRenormalisation) {
  // An expanding sphere u = εx with outward normals and 2κ_c = −2/R: ∇_s·u_s = 0 but the area
  // grows at 2ε, so ĥ must thin at that rate.
  const double R = 2.0, eps = 0.1;
  const double n[3] = {0, 0, 1}, u[3] = {0, 0, eps * R}, div_s[1] = {0.0}, two_kappa[1] = {-2.0 / R};
  double dilatation[1];
  surface_dilatation(1, div_s, two_kappa, u, n, dilatation);
  EXPECT_DOUBLE_EQ(dilatation[0], 2.0 * eps);
  double h_adv[2] = {1e-7, 2e-7};
  const double div[2] = {0.5, -1.0};
  advect_height(2, div, 0.1, h_adv);
  EXPECT_DOUBLE_EQ(h_adv[0], 1e-7 * (1.0 - 0.05));
  EXPECT_DOUBLE_EQ(h_adv[1], 2e-7 * (1.0 + 0.1));
  const double V[2] = {1e-9, 3e-9}, h[2] = {1e-7, 1.5e-7};
  ExactAccumulator volume, advected;
  add_advected_volume(2, V, h, h_adv, volume, advected);
  renormalise_advected_height(2, volume.value(), advected.value(), h_adv);
  const double total = V[0] / h[0] * h_adv[0] + V[1] / h[1] * h_adv[1];
  EXPECT_NEAR(total, V[0] + V[1], 4 * kEps * (V[0] + V[1]));
}

// ---------------------------------------------------------------------------------------------
// Bubble gas

TEST(FilmBubbleGas, GasForceBalancesCapillarityAtTheYoungLaplaceJump) {
  const double R = 0.8, gamma = 1.1e-5, V = 3e-10, h = 4e-7, m = 1000 * V;
  const double n[3] = {0.6, 0.0, 0.8}, two_kappa = -2.0 / R, bubble = 0.0;
  BubbleGas gas;
  gas.ambient_pressure = 1.0;
  gas.pressure = 1.0 + 4.0 * gamma / R;  // p_b − p_a = 4γ/R
  double a[3] = {0, 0, 0};
  add_capillary_force(1, n, &V, &m, &h, &gamma, &two_kappa, a);
  const double capillary = vec3::norm(a);
  EXPECT_NEAR(capillary, 2.0 * gamma / (1000 * h * R), 1e-12 * capillary);
  add_gas_pressure_force(1, n, &V, &m, &h, &bubble, std::span<const BubbleGas>(&gas, 1), a);
  // The jump 4γ/R is itself rounded next to p_a = 1 Pa: relative error eps × p_a R/(4γ).
  EXPECT_LE(vec3::norm(a), 8 * kEps * capillary * (1.0 + gas.ambient_pressure * R / (4 * gamma)));
}

TEST(FilmBubbleGas, PyramidVolumeAboutTheCentroid) {
  for (double shift : {0.0, 5.0}) {
    const double R = 0.8;
    testing::Layout layout = testing::fibonacci_sphere(2000, R, {shift, -0.6 * shift, 0.2 * shift});
    const size_t n = layout.size();
    // h = V/A exactly, so A_i is the true area share 4πR²/N.
    std::vector<double> V(n, 1e-7 * layout.area_per_particle), h(n, 1e-7), gamma(n, 0.03), bubble(n, 0.0);
    std::vector<BubbleGas> bubbles(1);
    std::vector<ExactAccumulator> csums(kCentroidSums), vsums(kVolumeSums);
    add_bubble_centroid_sums(n, layout.x.data(), bubble.data(), 1, csums);
    set_bubble_centroids(csums, bubbles);
    add_bubble_volume_sums(n, layout.x.data(), layout.normal.data(), V.data(), h.data(), gamma.data(), bubble.data(),
                           bubbles, vsums);
    set_bubble_volumes(vsums, bubbles);
    EXPECT_EQ(bubbles[0].particles, 2000.0);
    // n·(x − c) = R − n·c and Σ A n ≈ 0, so the sum is ⅓ R × 4πR² up to c·Σ A n (|c| ~ 1e-4 R
    // for the Fibonacci points): 1e-6 relative.
    EXPECT_NEAR(bubbles[0].volume, 4.0 / 3.0 * std::numbers::pi * R * R * R, 1e-6 * R * R * R);
    EXPECT_NEAR(bubbles[0].equivalent_radius(), R, 1e-6);
    EXPECT_NEAR(bubbles[0].area, 4.0 * std::numbers::pi * R * R, 1e-9);
    EXPECT_NEAR(bubbles[0].mean_gamma, 0.03, 1e-15);
    EXPECT_NEAR(bubbles[0].mean_half_thickness(), 1e-7, 1e-20);

    initialise_bubble_gas(0.0, bubbles);
    const double jump = 4.0 * 0.03 / bubbles[0].equivalent_radius();
    EXPECT_NEAR(bubbles[0].ambient_pressure, 10.0 * jump, 1e-12);
    EXPECT_NEAR(bubbles[0].pressure_jump(), jump, 1e-12);
    EXPECT_NEAR(bubbles[0].gas_constant, 11.0 * jump * bubbles[0].volume, 1e-12);
    // ω² = 3 p_b/(ρ 2h R).
    EXPECT_NEAR(breathing_frequency(bubbles[0], 1000.0), std::sqrt(3 * 11 * jump / (1000 * 2e-7 * R)), 1e-6);
    initialise_bubble_gas(101325.0, bubbles);
    EXPECT_EQ(bubbles[0].ambient_pressure, 101325.0);

    // Inward normals enclose a negative volume: a clear error.
    for (double& v : layout.normal) v = -v;
    std::vector<ExactAccumulator> again(kVolumeSums);
    add_bubble_volume_sums(n, layout.x.data(), layout.normal.data(), V.data(), h.data(), gamma.data(), bubble.data(),
                           bubbles, again);
    set_bubble_volumes(again, bubbles);
    EXPECT_THROW(initialise_bubble_gas(0.0, bubbles), Error);
  }
}

// ---------------------------------------------------------------------------------------------
// Fields and parameters

TEST(FilmFieldsAndParams, FieldsHaveTheContractFlags) {
  FieldRegistry registry;
  const FilmFields f = declare_film_fields(registry);
  EXPECT_EQ(registry.spec(f.position).components, 3);
  EXPECT_TRUE(registry.spec(f.normal).has(kStateField));
  EXPECT_TRUE(registry.spec(f.h_adv).has(kCheckpointed));
  EXPECT_TRUE(registry.spec(f.pressure).has(kGhosted | kOutput));
  EXPECT_FALSE(registry.spec(f.pressure).has(kCheckpointed));
  EXPECT_EQ(registry.spec(f.acceleration).flags, 0u);
  // Output-only fields are computed when a frame is written: no stored array.
  EXPECT_EQ(registry.computed(f.thickness_nm).spec.flags, static_cast<unsigned>(kOutput));
  EXPECT_EQ(registry.find("colour"), -1);
  EXPECT_EQ(registry.computed(f.colour).spec.components, 3);
  const FilmFields again = declare_film_fields(registry);
  EXPECT_EQ(again.colour, f.colour);
  EXPECT_EQ(find_film_fields(registry).pressure, f.pressure);
  EXPECT_THROW(find_film_fields(FieldRegistry{}), Error);
}

TEST(FilmFieldsAndParams, ParamsFromTheDeck) {
  const Deck deck = Deck::from_text(deck_minimal_example(), "deck.yaml",
                                    {"film.alpha_h=0.25", "film.closed_bubble=true", "film.gravity=[0,-9.8,0]",
                                     "run.cfl=0.3"});
  const FilmParams p = film_params_from_deck(deck);
  EXPECT_EQ(p.gamma0, 0.03);
  EXPECT_EQ(p.alpha_h, 0.25);
  EXPECT_TRUE(p.closed_bubble);
  EXPECT_EQ(p.gravity[1], -9.8);
  EXPECT_EQ(p.cfl, 0.3);
  EXPECT_EQ(p.vortex_count, 100);
  ASSERT_EQ(p.impulses.size(), 1u);
  EXPECT_EQ(p.impulses[0].center[2], 0.05);
  EXPECT_EQ(p.impulses[0].end, 0.1);
  EXPECT_EQ(p.impulses[0].direction[0], 0.0);
}

TEST(FilmFieldsAndParams, ValidationNamesTheParameter) {
  FilmParams p;
  validate_film_params(p);
  auto message = [](FilmParams q) {
    try {
      validate_film_params(q);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  p.density = -1;
  EXPECT_NE(message(p).find("film.density"), std::string::npos);
  p = FilmParams{};
  p.initial_surfactant = 2.0;  // γ0 − γa Γ < 0
  EXPECT_NE(message(p).find("surface tension"), std::string::npos);
  p = FilmParams{};
  p.impulses.push_back(FilmImpulse{});
  EXPECT_NE(message(p).find("film.impulses[0].radius"), std::string::npos);
  p = FilmParams{};
  p.vortex_count = 3;
  p.vortex_strength = 1.0;
  EXPECT_NE(message(p).find("film.vortices.radius"), std::string::npos);
}

}  // namespace
}  // namespace tfsph
