// The blend of the advected height ĥ towards h (the authors' blend_h, reference-code.md §1.10),
// followed by the volume renormalisation of decisions.md item 6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/exact_sum.hpp"
#include "film/advected_height.hpp"
#include "film/film_params.hpp"

namespace tfsph {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// A noisy film: V, h around the deck's scales, ĥ = h × a speckle factor in [0.3, 2].
struct NoisyFilm {
  std::vector<double> V, h, h_adv;
  explicit NoisyFilm(size_t n) : V(n), h(n), h_adv(n) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (size_t i = 0; i < n; ++i) {
      h[i] = 250e-9 * (0.4 + 1.6 * u(rng));
      V[i] = 1e-4 * h[i] * (0.8 + 0.4 * u(rng));  // V = area × h, areas ±20%
      h_adv[i] = h[i] * (0.3 + 1.7 * u(rng));
    }
  }
};

TEST(FilmAdvectedBlend, ZeroLeavesTheAdvectedHeightBitwiseUnchanged) {
  NoisyFilm film(1000);
  const std::vector<double> before = film.h_adv;
  EXPECT_EQ(advected_height_blend_factor(0.0, 3e-3), 0.0);
  blend_advected_height(film.h.size(), film.h.data(), advected_height_blend_factor(0.0, 3e-3), film.h_adv.data());
  EXPECT_EQ(std::memcmp(before.data(), film.h_adv.data(), before.size() * sizeof(double)), 0);
}

TEST(FilmAdvectedBlend, OneGivesTheNumericalHeight) {
  NoisyFilm film(1000);
  blend_advected_height(film.h.size(), film.h.data(), 1.0, film.h_adv.data());
  for (size_t i = 0; i < film.h.size(); ++i) ASSERT_EQ(film.h_adv[i], film.h[i]) << i;
}

TEST(FilmAdvectedBlend, BlendThenRenormaliseConservesTheVolume) {
  NoisyFilm film(1000);
  const size_t n = film.h.size();
  ExactAccumulator volume, advected;
  add_advected_volume(n, film.V.data(), film.h.data(), film.h_adv.data(), volume, advected);
  renormalise_advected_height(n, volume.value(), advected.value(), film.h_adv.data());
  for (double alpha : {1e-4, 0.01, 0.3, 1.0}) {
    blend_advected_height(n, film.h.data(), alpha, film.h_adv.data());
    ExactAccumulator v, a;
    add_advected_volume(n, film.V.data(), film.h.data(), film.h_adv.data(), v, a);
    renormalise_advected_height(n, v.value(), a.value(), film.h_adv.data());
    ExactAccumulator v2, a2;
    add_advected_volume(n, film.V.data(), film.h.data(), film.h_adv.data(), v2, a2);
    // Exact sums: each term V/h·ĥ carries the rounding of V/h, of the blend, of the scale factor
    // and of ĥ·factor (≤ 1 ulp each, all terms positive), so the total is within ~5ε of Σ V.
    EXPECT_NEAR(a2.value(), v2.value(), 6 * kEps * v2.value()) << "alpha " << alpha;
  }
}

TEST(FilmAdvectedBlend, RateDoesNotDependOnTheTimeStep) {
  // With h fixed, dĥ/dt = r (h − ĥ) has the exact solution h + (ĥ0 − h) e^{−rt}; the rate form
  // reaches it after one step of 0.1 s or 100 steps of 1 ms (to round-off, ~100 ulps), whereas a
  // fixed per-step α (the authors') relaxes 100× more in the second case.
  const double r = 2.0, t = 0.1, h[1] = {2e-7};
  double one[1] = {5e-7}, many[1] = {5e-7}, fixed_alpha[1] = {5e-7};
  blend_advected_height(1, h, advected_height_blend_factor(r, t), one);
  const double alpha_fine = advected_height_blend_factor(r, t / 100);
  for (int k = 0; k < 100; ++k) blend_advected_height(1, h, alpha_fine, many);
  const double exact = h[0] + (5e-7 - h[0]) * std::exp(-r * t);
  EXPECT_NEAR(one[0], exact, 4 * kEps * exact);
  EXPECT_NEAR(many[0], exact, 200 * kEps * exact);
  const double alpha_coarse = advected_height_blend_factor(r, t);
  for (int k = 0; k < 100; ++k) blend_advected_height(1, h, alpha_coarse, fixed_alpha);
  EXPECT_GT(std::abs(fixed_alpha[0] - exact), 0.1 * std::abs(5e-7 - exact));
  // α stays in [0, 1) and is r·dt − (r·dt)²/2 + O((r·dt)³) for small steps (x = 5e-4: x³/6 = 2e-11).
  EXPECT_NEAR(advected_height_blend_factor(0.5, 1e-3), 0.5e-3 - 0.5 * 0.25e-6, 1e-10);
  EXPECT_LT(advected_height_blend_factor(1e3, 10.0), 1.0 + kEps);
  EXPECT_GE(advected_height_blend_factor(1e3, 10.0), 0.0);
}

TEST(FilmAdvectedBlend, NegativeRateIsRejected) {
  FilmParams p;
  p.advected_height_blend_rate = -1.0;
  EXPECT_THROW(validate_film_params(p), Error);
}

}  // namespace
}  // namespace tfsph
