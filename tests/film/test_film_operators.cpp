// Operators of eq. (13)–(17) on a flat square lattice (where the expected values follow exactly
// from the lattice's kernel moment) and on a sphere (against analytic surface calculus).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "film/film_operators.hpp"
#include "film_test_support.hpp"
#include "kernels/kernels2d.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

using testing::Layout;

struct FlatFilm {
  Layout layout;
  std::vector<double> V, h;
  NeighborList list;
  FilmNeighborRule rule{};
  size_t n = 0;
  double area = 0.0;
};

// 25×25 lattice, spacing 1 cm, H = 4Δx; h = h0 and V = h0 Δx² exactly, so A_j = Δx².
FlatFilm flat_film() {
  FlatFilm film;
  film.layout = testing::square_patch(25, 0.01);
  film.n = film.layout.size();
  const double h0 = 4e-7;
  film.area = 0.01 * 0.01;
  film.V.assign(film.n, h0 * film.area);
  film.h.assign(film.n, h0);
  film.rule = {0.04, 0.2};
  std::vector<std::uint64_t> ids(film.n);
  for (size_t i = 0; i < film.n; ++i) ids[i] = i;
  film.list = build_neighbor_list(film.layout.x, film.n, ids, film.rule.support);
  return film;
}

// Interior particles: a full support radius from the edge.
bool interior(const FlatFilm& film, size_t i) {
  const double* x = &film.layout.x[3 * i];
  return std::max(std::fabs(x[0]), std::fabs(x[1])) < 0.12 - film.rule.support - 1e-9;
}

// ½ Σ_j A_j |W'(r_ij)| r_ij, the lattice's first kernel moment (1 in the continuum): on a
// lattice with 4-fold symmetry the gradient of a linear field is exactly this times the slope,
// and the Laplacian of |x|² exactly 4 times it.
double moment(const FlatFilm& film, size_t i) {
  double m = 0.0;
  for (std::uint32_t j : film.list.of(i)) {
    double r[3];
    vec3::sub(&film.layout.x[3 * i], &film.layout.x[3 * j], r);
    const double d = vec3::norm(r);
    m += film.area * -kernels::spiky2d_derivative(d, film.rule.support) * d;
  }
  return 0.5 * m;
}

TEST(FilmOperators, LatticeMomentIsCloseToOne) {
  FlatFilm film = flat_film();
  const size_t centre = 12 * 25 + 12;
  // Quadrature of ∫|W'| r dA by the lattice at H = 4Δx: a few percent (the Spiky slope is
  // largest at r → 0, where the lattice samples it coarsely).
  std::printf("lattice kernel moment at H = 4Δx: %.6f\n", moment(film, centre));
  EXPECT_NEAR(moment(film, centre), 1.0, 0.05);
}

TEST(FilmOperators, GradientsOfALinearFieldOnALattice) {
  FlatFilm film = flat_film();
  const double g[2] = {3.0, -2.0}, f0 = 5.0;
  std::vector<double> f(film.n);
  for (size_t i = 0; i < film.n; ++i) f[i] = f0 + g[0] * film.layout.x[3 * i] + g[1] * film.layout.x[3 * i + 1];
  std::vector<double> diff(3 * film.n), sym(3 * film.n);
  difference_gradient(film.n, film.layout.x.data(), film.layout.normal.data(), film.V.data(), film.h.data(), f.data(),
                      film.list, film.rule, diff.data());
  symmetric_gradient(film.n, film.layout.x.data(), film.layout.normal.data(), film.V.data(), film.h.data(), f.data(),
                     film.list, film.rule, sym.data());
  size_t checked = 0;
  for (size_t i = 0; i < film.n; ++i) {
    if (!interior(film, i)) continue;
    const double m = moment(film, i);
    for (int k = 0; k < 2; ++k) {
      // Exact up to round-off of ~50 terms of size A|W'|r|g| ≈ |g|/50.
      EXPECT_NEAR(diff[3 * i + k], m * g[k], 1e-12) << "particle " << i;
      // The symmetric form also carries 2 f_i Σ A_j ∇W, zero on the lattice up to round-off of
      // terms of size f0 A|W'| ≈ f0/(π H): 1e-10 covers it.
      EXPECT_NEAR(sym[3 * i + k], m * g[k], 1e-10) << "particle " << i;
    }
    EXPECT_EQ(diff[3 * i + 2], 0.0);
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

TEST(FilmOperators, DivergenceAndLaplacianOnALattice) {
  FlatFilm film = flat_film();
  const double alpha = 0.7, omega = 1.3;
  std::vector<double> expansion(3 * film.n), rotation(3 * film.n), r2(film.n);
  for (size_t i = 0; i < film.n; ++i) {
    const double x = film.layout.x[3 * i], y = film.layout.x[3 * i + 1];
    expansion[3 * i] = alpha * x;
    expansion[3 * i + 1] = alpha * y;
    rotation[3 * i] = -omega * y;
    rotation[3 * i + 1] = omega * x;
    r2[i] = x * x + y * y;
  }
  std::vector<double> div_e(film.n), div_r(film.n), lap(film.n);
  const double* x = film.layout.x.data();
  const double* n = film.layout.normal.data();
  surface_divergence(film.n, x, n, film.V.data(), film.h.data(), expansion.data(), film.list, film.rule, div_e.data());
  surface_divergence(film.n, x, n, film.V.data(), film.h.data(), rotation.data(), film.list, film.rule, div_r.data());
  surface_laplacian(film.n, x, n, film.V.data(), film.h.data(), r2.data(), film.list, film.rule, lap.data());
  for (size_t i = 0; i < film.n; ++i) {
    if (!interior(film, i)) continue;
    const double m = moment(film, i);
    EXPECT_NEAR(div_e[i], 2.0 * alpha * m, 1e-12);  // ∇·(αx) = 2α
    EXPECT_NEAR(div_r[i], 0.0, 1e-12);              // a rotation does not dilate
    EXPECT_NEAR(lap[i], 4.0 * m, 1e-10);            // ∇²|x|² = 4 (terms of size 4/πH·r ≈ 1)
  }
}

TEST(FilmOperators, LaplacianWeightIsFlooredAtSmallDistance) {
  const double H = 1.0;
  // Only the 1/|r~| is floored; the slope is taken at the true distance.
  EXPECT_DOUBLE_EQ(laplacian_weight(0.0, H), -2.0 * kernels::spiky2d_derivative(0.0, H) / (kLaplacianFloor * H));
  EXPECT_GT(laplacian_weight(0.0, H), 0.0);
  EXPECT_EQ(laplacian_weight(H, H), 0.0);
  FilmPair pair{{0, 0, 1}, {0, 0, 0}, 0.0};
  double g[3];
  spiky_gradient(pair, H, g);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[2], 0.0);
}

// ---------------------------------------------------------------------------------------------
// Nominal velocity difference, eqs. (15)–(17)

TEST(FilmOperators, NominalVelocityOnAPlaneIsTheTangentialDifference) {
  const double n[3] = {0, 0, 1}, xi[3] = {0, 0, 0}, xj[3] = {0.3, -0.2, 0};
  const double ui[3] = {1.0, 2.0, 0.5}, uj[3] = {-0.5, 0.25, 3.0};
  double du[3];
  nominal_velocity_difference(xi, n, ui, xj, n, uj, du);
  EXPECT_NEAR(du[0], uj[0] - ui[0], 1e-15);
  EXPECT_NEAR(du[1], uj[1] - ui[1], 1e-15);
  EXPECT_NEAR(du[2], 0.0, 1e-15);
}

TEST(FilmOperators, NominalVelocityCancelsGreatCircleTransport) {
  // i and j on the unit sphere; a velocity field that is the same in each particle's
  // (great-circle tangent, binormal) frame, e.g. a rigid rotation, has ũ_ij = 0, while the plain
  // projection of u_j − u_i does not vanish.
  const double theta = 0.3;
  const double xi[3] = {0, 0, 1}, xj[3] = {std::sin(theta), 0, std::cos(theta)};
  const double ni[3] = {0, 0, 1}, nj[3] = {std::sin(theta), 0, std::cos(theta)};
  // Along the great circle (tangent t = dx/dθ) with speed 2, plus 0.5 along the binormal y.
  const double ui[3] = {2.0, 0.5, 0.0}, uj[3] = {2.0 * std::cos(theta), 0.5, -2.0 * std::sin(theta)};
  double du[3];
  nominal_velocity_difference(xi, ni, ui, xj, nj, uj, du);
  EXPECT_NEAR(vec3::norm(du), 0.0, 1e-15);
  double plain[3];
  vec3::sub(uj, ui, plain);
  tangential_part(plain, ni, plain);
  EXPECT_GT(vec3::norm(plain), 0.08);  // 2(1 − cos θ) = 0.089
}

struct SphereFilm {
  Layout layout;
  std::vector<double> V, h;
  NeighborList list;
  FilmNeighborRule rule{};
  size_t n = 0;
};

// Fibonacci sphere R = 1, exact normals, h = V/A uniform.
SphereFilm sphere_film(size_t n) {
  SphereFilm film;
  film.layout = testing::fibonacci_sphere(n, 1.0);
  film.n = n;
  film.V.assign(n, 1e-7 * film.layout.area_per_particle);
  film.h.assign(n, 1e-7);
  film.rule = {4.0 * film.layout.spacing, 0.2};
  std::vector<std::uint64_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = i;
  film.list = build_neighbor_list(film.layout.x, n, ids, film.rule.support);
  return film;
}

TEST(FilmOperators, DivergenceOnASphere) {
  SphereFilm film = sphere_film(6000);
  const double* x = film.layout.x.data();
  const double* n = film.layout.normal.data();
  // u = ∇_s z = ẑ − (ẑ·n)n has ∇_s·u = ∇²_s z = −2z/R²; a rigid rotation has zero divergence.
  std::vector<double> gradient_z(3 * film.n), rotation(3 * film.n);
  for (size_t i = 0; i < film.n; ++i) {
    const double* ni = &n[3 * i];
    for (int k = 0; k < 3; ++k) gradient_z[3 * i + k] = (k == 2 ? 1.0 : 0.0) - ni[2] * ni[k];
    const double omega[3] = {0.2, -0.4, 1.0};
    vec3::cross(omega, &x[3 * i], &rotation[3 * i]);
  }
  std::vector<double> div_g(film.n), div_r(film.n);
  surface_divergence(film.n, x, n, film.V.data(), film.h.data(), gradient_z.data(), film.list, film.rule, div_g.data());
  surface_divergence(film.n, x, n, film.V.data(), film.h.data(), rotation.data(), film.list, film.rule, div_r.data());
  // The same divergence with the plain projection of u_j − u_i instead of ũ_ij.
  std::vector<double> div_plain(film.n, 0.0);
  for (size_t i = 0; i < film.n; ++i) {
    FilmPair pair;
    for (std::uint32_t j : film.list.of(i)) {
      if (!film_pair(film.rule, &x[3 * i], &n[3 * i], &x[3 * j], &n[3 * j], pair)) continue;
      double grad[3], du[3];
      spiky_gradient(pair, film.rule.support, grad);
      vec3::sub(&rotation[3 * j], &rotation[3 * i], du);
      tangential_part(du, &n[3 * i], du);
      div_plain[i] += film.V[j] / film.h[j] * vec3::dot(du, grad);
    }
  }
  // surface_divergence keeps only the ẽ1 coordinate of ũ_ij; it must equal eq. (13) with the full
  // ũ_ij of eqs. (15)–(17) (round-off of terms of size |u| A|W'| ≈ 1/(πH) ≈ 10).
  for (size_t i = 0; i < film.n; i += 7) {
    double full = 0.0;
    FilmPair pair;
    for (std::uint32_t j : film.list.of(i)) {
      if (!film_pair(film.rule, &x[3 * i], &n[3 * i], &x[3 * j], &n[3 * j], pair)) continue;
      double grad[3], du[3];
      spiky_gradient(pair, film.rule.support, grad);
      nominal_velocity_difference(&x[3 * i], &n[3 * i], &gradient_z[3 * i], &x[3 * j], &n[3 * j], &gradient_z[3 * j], du);
      full += film.V[j] / film.h[j] * vec3::dot(du, grad);
    }
    EXPECT_NEAR(div_g[i], full, 1e-12) << "particle " << i;
  }
  double err2 = 0.0, rot2 = 0.0, plain2 = 0.0;
  for (size_t i = 0; i < film.n; ++i) {
    err2 += std::pow(div_g[i] - (-2.0 * x[3 * i + 2]), 2);
    rot2 += div_r[i] * div_r[i];
    plain2 += div_plain[i] * div_plain[i];
  }
  const double rms = std::sqrt(err2 / film.n), rms_rotation = std::sqrt(rot2 / film.n);
  const double rms_plain = std::sqrt(plain2 / film.n);
  std::printf("divergence on a sphere (N = %zu, H = 4Δx): RMS error of ∇_s·∇_s z %.4f (peak 2); rigid rotation "
              "%.2e with ũ_ij, %.2e with the plain projection\n", film.n, rms, rms_rotation, rms_plain);
  // The error is the sampling error of the kernel moment (1.5% on the lattice, above; similar on
  // the Fibonacci sphere) times the peak value 2: allow 2% of the peak.
  EXPECT_LT(rms, 0.04) << "RMS error of the divergence of ∇_s z";
  // A rigid rotation is the same in every particle's great-circle frame, so ũ_ij = 0 for every
  // pair and only round-off remains (terms of size |Ω| A|W'| ≈ 1/(πH) ≈ 10).
  EXPECT_LT(rms_rotation, 1e-12) << "RMS divergence of a rigid rotation";
  EXPECT_GT(rms_plain, 1e3 * rms_rotation);
}

}  // namespace
}  // namespace tfsph
