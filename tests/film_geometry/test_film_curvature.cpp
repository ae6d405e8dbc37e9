// Mean curvature, eq. (21), its schemes, and the reduced-size validation of Fig. 16.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/random.hpp"
#include "curvature_pipeline.hpp"
#include "film/curvature.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "film_test_support.hpp"
#include "kernels/kernels2d.hpp"

namespace {

using namespace tfsph;
using namespace tfsph::testing_support;

// Particle 0 at the origin with normal +z; n − 1 random neighbours in the disk of radius 0.9 H on
// the graph z = g·ξ + ½ ξᵀKξ; arbitrary positive V and h (the weights). Returns 2κ_c of particle 0.
double curvature_at_origin(CurvatureScheme scheme, const double g[2], const double K[3], size_t n,
                           std::uint64_t seed) {
  const double H = 1.0;
  const CounterRandom rng(seed);
  std::vector<double> x = {0, 0, 0};
  std::vector<double> V = {1.0}, h = {1.0};
  for (size_t k = 1; k < n; ++k) {
    const double r = 0.9 * H * std::sqrt(rng.uniform(k, 0, RandomStream::kTest, 0));
    const double phi = 2 * std::numbers::pi * rng.uniform(k, 0, RandomStream::kTest, 1);
    const double a = r * std::cos(phi), b = r * std::sin(phi);
    x.insert(x.end(), {a, b, g[0] * a + g[1] * b + 0.5 * (K[0] * a * a + 2 * K[1] * a * b + K[2] * b * b)});
    V.push_back(0.5 + rng.uniform(k, 0, RandomStream::kTest, 2));
    h.push_back(0.5 + rng.uniform(k, 0, RandomStream::kTest, 3));
  }
  std::vector<double> normals;
  for (size_t k = 0; k < n; ++k) normals.insert(normals.end(), {0.0, 0.0, 1.0});
  const NeighborList list = build_neighbor_list(x, 1, sequential_ids(n), 2 * H);
  double two_kappa = 0;
  compute_mean_curvature(1, x.data(), normals.data(), V.data(), h.data(), list, FilmNeighborRule{H, 0.2}, &two_kappa,
                         CurvatureOptions{scheme, false});
  return two_kappa;
}

TEST(FilmCurvature, FitIsExactForAnyQuadricUnderAnySampling) {
  // z = g·ξ + ½ ξᵀKξ with a tilt (a wrong normal), unequal principal curvatures and random weights:
  // the fit returns tr K up to round-off of the 5×5 solve (~1e-13 relative).
  const double g[2] = {0.05, -0.03}, K[3] = {0.7, 0.2, -0.3};
  for (std::uint64_t seed : {1, 2, 3})
    EXPECT_NEAR(curvature_at_origin(CurvatureScheme::kQuadraticFit, g, K, 60, seed), K[0] + K[2], 1e-11);
}

TEST(FilmCurvature, NormalisedIsExactForAParaboloidOnly) {
  // z = κ r²/2 (no tilt): the moment normalisation makes eq. (21) exact for any sampling and weights.
  const double g0[2] = {0, 0}, round[3] = {0.4, 0, 0.4};
  EXPECT_NEAR(curvature_at_origin(CurvatureScheme::kNormalisedLaplacian, g0, round, 60, 4), 0.8, 1e-12);
  // ... but a tilt or unequal curvatures leak through the irregular neighbourhood; the paper's form
  // is off even for the paraboloid, by the discrete moment's deviation from 1 (a few tens of %
  // with 60 random neighbours and random weights).
  const double tilt[2] = {0.05, -0.03}, saddle[3] = {0.7, 0.2, -0.3};
  EXPECT_GT(std::fabs(curvature_at_origin(CurvatureScheme::kNormalisedLaplacian, tilt, saddle, 60, 4) - 0.4), 1e-3);
  EXPECT_GT(std::fabs(curvature_at_origin(CurvatureScheme::kPaperLaplacian, g0, round, 60, 4) - 0.8), 1e-2);
}

TEST(FilmCurvature, FitReducesToARadialLaplacianOnAHexagonalLattice) {
  // A hexagonal lattice has isotropic 2nd and 4th moments and no odd ones, so for a radial height
  // z(r) the fit's normal equations decouple and tr K = 4 Σ w_j z_j r_j² / Σ w_j r_j⁴ exactly, with
  // the fit weights w_j = A_j |∇W_ij|: the fit is then a Laplacian of the eq. (21) kind.
  const double origin[3] = {0, 0, 0}, up[3] = {0, 0, 1};
  std::vector<double> x = plane_lattice(6, 0.1, true, origin, up);
  const size_t n = x.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    const double r2 = x[3 * i] * x[3 * i] + x[3 * i + 1] * x[3 * i + 1];
    x[3 * i + 2] = -0.3 * r2 + 0.8 * r2 * r2;  // not a quadric
  }
  std::vector<double> normals;
  for (size_t i = 0; i < n; ++i) normals.insert(normals.end(), up, up + 3);
  const double H = 0.45;
  const std::vector<double> V(n, 1e-9), h(n, 1e-7);
  const NeighborList list = build_neighbor_list(x, 1, sequential_ids(n), H);
  double fit = 0;
  compute_mean_curvature(1, x.data(), normals.data(), V.data(), h.data(), list, FilmNeighborRule{H, 0.2}, &fit);
  double zr2 = 0, r4 = 0;
  for (std::uint32_t j : list.of(0)) {
    const double r = std::hypot(x[3 * j], x[3 * j + 1]);
    const double w = std::fabs(kernels::spiky2d_derivative(r, H));
    zr2 += w * x[3 * j + 2] * r * r;
    r4 += w * r * r * r * r;
  }
  EXPECT_NEAR(fit, 4 * zr2 / r4, 1e-12 * std::fabs(fit));
  // Its continuum value for z = a r² + b r⁴: 4a + 4b H² B(8,3)/B(6,3) = 4a + (28/15) b H²; the
  // lattice sum is within 1% of it.
  EXPECT_NEAR(fit, 4 * -0.3 + 28.0 / 15.0 * 0.8 * H * H, 0.01);
}

TEST(FilmCurvature, SignConvention) {
  // Outward normals on a sphere: 2κ_c = −2/R (decisions.md item 3); inward normals flip it.
  const double centre[3] = {0, 0, 0};
  const SurfacePoints s = sample_sphere_even(3000, 0.5, centre);
  const double H = 4 * s.mean_spacing();
  const NeighborList list = all_owned_list(s.position, H);
  const std::vector<double> V(s.size(), 1e-6 * s.area / s.size());
  std::vector<double> h(s.size()), two_kappa(s.size());
  compute_numerical_height(s.size(), s.position.data(), s.normal.data(), V.data(), list, FilmNeighborRule{H, 0.2},
                           h.data());
  for (CurvatureScheme scheme :
       {CurvatureScheme::kQuadraticFit, CurvatureScheme::kNormalisedLaplacian, CurvatureScheme::kPaperLaplacian}) {
    compute_mean_curvature(s.size(), s.position.data(), s.normal.data(), V.data(), h.data(), list,
                           FilmNeighborRule{H, 0.2}, two_kappa.data(), CurvatureOptions{scheme, false});
    // Even sampling and exact normals: every scheme lands within 2% of −2/R = −4 (measured: fit
    // 0.3%, normalised 0.4%, paper 1.5% at the worst particle, the poles).
    for (double value : two_kappa) EXPECT_NEAR(value, -4.0, 0.08) << curvature_scheme_name(scheme);
  }
  std::vector<double> inward = s.normal;
  for (double& c : inward) c = -c;
  compute_mean_curvature(s.size(), s.position.data(), inward.data(), V.data(), h.data(), list,
                         FilmNeighborRule{H, 0.2}, two_kappa.data());
  for (double value : two_kappa) EXPECT_NEAR(value, 4.0, 0.08);
}

TEST(FilmCurvature, SparseNeighbourhoodsStayFinite) {
  // An isolated particle gets 0; one with 3 neighbours (too few for the fit) falls back to the
  // normalised Laplacian.
  std::vector<double> x = {5, 5, 5, 0, 0, 0, 0.1, 0, 0.01, 0, 0.1, 0.01, -0.1, -0.05, 0.01};
  const std::vector<double> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::vector<double> V(5, 1.0), h(5, 1.0);
  const NeighborList list = build_neighbor_list(x, 2, sequential_ids(5), 0.5);
  double two_kappa[2] = {7, 7}, expected = 0;
  compute_mean_curvature(2, x.data(), normals.data(), V.data(), h.data(), list, FilmNeighborRule{0.5, 0.2}, two_kappa);
  compute_mean_curvature(2, x.data(), normals.data(), V.data(), h.data(), list, FilmNeighborRule{0.5, 0.2}, &expected,
                         CurvatureOptions{CurvatureScheme::kNormalisedLaplacian, false});
  EXPECT_EQ(two_kappa[0], 0.0);
  EXPECT_TRUE(std::isfinite(two_kappa[1]));
  EXPECT_GT(two_kappa[1], 0.0);  // neighbours above the tangent plane
}

TEST(FilmCurvature, SchemeNames) {
  for (const char* name : {"fit", "normalised", "paper"})
    EXPECT_STREQ(curvature_scheme_name(parse_curvature_scheme(name)), name);
  EXPECT_THROW(parse_curvature_scheme("mls"), Error);
}

// Fig. 16 at reduced size: 2500 uniformly random points, kernel radius 4, the pipeline of a first
// simulation step (PCA normals included). Full size (10,000 points, tools/validate_curvature.py,
// docs/validation/curvature.md) gives RMS/max|κ| = 0.24% (sphere), 1.3% (torus), 0.8% (trig). At a
// quarter of the points H doubles, so the systematic O(H²) part grows 4× (sphere 0.98%, torus
// 5.9%, trig 2.8% measured here); sampling noise moves these by < 0.15% between seeds (measured
// over 4). The asserted bounds are the targets (3%, 10%, 10%) and, tighter, the measured value
// + 40%, so a regression shows long before a target is missed.
struct Fig16Case {
  AnalyticSurface surface;
  double target, measured;
};

class Fig16Reduced : public ::testing::TestWithParam<Fig16Case> {};

TEST_P(Fig16Reduced, MeetsTarget) {
  const Fig16Case c = GetParam();
  validation::CurvatureCase setup;
  setup.surface = c.surface;
  setup.n = 2500;
  setup.kernel_radius = 4;
  setup.seed = 1;
  const validation::CurvatureResult r = validation::run_curvature_case(setup);
  EXPECT_GT(r.n_interior, c.surface == AnalyticSurface::kTrigonometric ? 1500u : 2500u - 1);
  EXPECT_LT(r.rms_relative, c.target);
  EXPECT_LT(r.rms_relative, 1.4 * c.measured);
  EXPECT_LT(std::fabs(r.mean_error), r.rms_error + 1e-12);
  // Particles 1% of a spacing off the surface: the noise adds sqrt(rms_jitter² − rms²) to the
  // error, measured 2.9% (sphere), 1.5% (torus), 1.2% (trig) of max|κ| for the fit against 11%,
  // 6.2%, 5.0% for eq. (21) as written: assert at least 2× less.
  auto noise_part = [&](CurvatureScheme scheme) {
    validation::CurvatureCase noisy = setup;
    noisy.options = CurvatureOptions{scheme, false};
    const double clean = validation::run_curvature_case(noisy).rms_relative;
    noisy.normal_jitter = 0.01;
    const double jittered = validation::run_curvature_case(noisy).rms_relative;
    return std::sqrt(std::max(0.0, jittered * jittered - clean * clean));
  };
  EXPECT_LT(noise_part(CurvatureScheme::kQuadraticFit), 0.5 * noise_part(CurvatureScheme::kPaperLaplacian));
  // The metric of eq. (14) changes nothing that matters: g_i = I + ∇z∇zᵀ with ∇z at i the small
  // residual tilt of the PCA plane, so g⁻¹ rescales |∇W| by 1 − O(|∇z|²).
  setup.options = CurvatureOptions{CurvatureScheme::kNormalisedLaplacian, false};
  const validation::CurvatureResult plain = validation::run_curvature_case(setup);
  setup.options.metric = true;
  const validation::CurvatureResult metric = validation::run_curvature_case(setup);
  double change2 = 0, largest = 0;
  for (size_t i = 0; i < plain.kappa.size(); ++i) {
    change2 += std::pow(metric.kappa[i] - plain.kappa[i], 2) / static_cast<double>(plain.kappa.size());
    largest = std::max(largest, std::fabs(metric.kappa[i] - plain.kappa[i]));
  }
  // Measured RMS change / max|κ|: 1.6e-5 (sphere), 6e-4 (torus, trig), against errors of 4–8% of
  // this scheme at this size; the worst single particle moves by 1.2% (trig).
  EXPECT_LT(std::sqrt(change2), 1e-3 * r.max_abs_kappa);
  EXPECT_LT(largest, 0.02 * r.max_abs_kappa);
}

INSTANTIATE_TEST_SUITE_P(Surfaces, Fig16Reduced,
                         ::testing::Values(Fig16Case{AnalyticSurface::kSphere, 0.03, 0.0098},
                                           Fig16Case{AnalyticSurface::kTorus, 0.10, 0.059},
                                           Fig16Case{AnalyticSurface::kTrigonometric, 0.10, 0.028}),
                         [](const auto& info) { return std::string(analytic_surface_name(info.param.surface)); });

}  // namespace
