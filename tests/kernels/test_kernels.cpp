// SPH kernels: normalisation, compact support, derivatives, monotonicity, smoothness.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "core/error.hpp"
#include "kernels/kernel_kind.hpp"
#include "kernels/kernels2d.hpp"
#include "kernels/kernels3d.hpp"

namespace {

using namespace tfsph::kernels;
using Kernel = std::function<double(double, double)>;

// 8-point Gauss–Legendre on [a, b]: exact for polynomials of degree <= 15.
double gauss_legendre(const std::function<double(double)>& f, double a, double b) {
  static constexpr std::array<double, 4> x = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                              0.9602898564975363};
  static constexpr std::array<double, 4> w = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                              0.1012285362903763};
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += w[k] * (f(mid - half * x[k]) + f(mid + half * x[k]));
  return half * sum;
}

// ∫ W dA (2D) or ∫ W dV (3D) of a radial kernel. Every kernel is a polynomial of degree <= 6 in r
// on each of [0, H/3], [H/3, 2H/3], [2H/3, H] (the quintic's breakpoints), so with the r or r²
// Jacobian the integrand has degree <= 8 there and Gauss–Legendre is exact: the only error left is
// round-off, ~1e-15 relative.
double integral(const Kernel& W, double H, int dimension) {
  auto f = [&](double r) {
    return dimension == 2 ? 2.0 * std::numbers::pi * r * W(r, H) : 4.0 * std::numbers::pi * r * r * W(r, H);
  };
  return gauss_legendre(f, 0.0, H / 3) + gauss_legendre(f, H / 3, 2 * H / 3) + gauss_legendre(f, 2 * H / 3, H);
}

struct NamedKernel {
  const char* name;
  Kernel value;
  Kernel derivative;
  int dimension;
};

const std::array<NamedKernel, 6> kAll = {{
    {"quintic2d", quintic2d, quintic2d_derivative, 2},
    {"spiky2d", spiky2d, spiky2d_derivative, 2},
    {"poly6_2d", poly6_2d, poly6_2d_derivative, 2},
    {"quintic3d", quintic3d, quintic3d_derivative, 3},
    {"spiky3d", spiky3d, spiky3d_derivative, 3},
    {"poly6_3d", poly6_3d, poly6_3d_derivative, 3},
}};

constexpr std::array<double, 3> kSupports = {1e-3, 0.37, 5.0};

TEST(Kernels, NormalisedToOne) {
  for (const auto& k : kAll)
    for (double H : kSupports) EXPECT_NEAR(integral(k.value, H, k.dimension), 1.0, 1e-13) << k.name << " H=" << H;
}

TEST(Kernels, CompactSupport) {
  for (const auto& k : kAll)
    for (double H : kSupports) {
      for (double q : {1.0, 1.0 + 1e-12, 1.5, 10.0}) {
        EXPECT_EQ(k.value(q * H, H), 0.0) << k.name;
        EXPECT_EQ(k.derivative(q * H, H), 0.0) << k.name;
      }
      // Continuous at the edge: W(H − ε) → 0 (at least like ε³ for all of these).
      const double W0 = k.value(0.0, H);
      EXPECT_LT(k.value(H * (1 - 1e-4), H), 1e-11 * W0) << k.name;
      EXPECT_GT(W0, 0.0) << k.name;
    }
}

TEST(Kernels, DerivativeMatchesFiniteDifference) {
  // Central difference with step δ = 1e-5 H: truncation δ² |W'''|/6 ~ 1e-10 |W'|max and round-off
  // ~ 1e-16 W/δ ~ 1e-11 |W'|max, so 1e-8 of the largest slope is a safe bound.
  for (const auto& k : kAll)
    for (double H : kSupports) {
      const double delta = 1e-5 * H;
      double max_slope = 0.0;
      for (int s = 0; s <= 200; ++s) max_slope = std::max(max_slope, std::fabs(k.derivative(s * H / 200, H)));
      for (int s = 1; s < 200; ++s) {
        const double r = (s + 0.37) * H / 200;  // off the breakpoints H/3, 2H/3
        if (r + delta >= H) continue;
        const double fd = (k.value(r + delta, H) - k.value(r - delta, H)) / (2 * delta);
        EXPECT_NEAR(k.derivative(r, H), fd, 1e-8 * max_slope) << k.name << " r/H=" << r / H;
      }
    }
}

TEST(Kernels, PositiveAndMonotone) {
  for (const auto& k : kAll) {
    const double H = 0.37;
    double previous = k.value(0.0, H);
    for (int s = 1; s <= 1000; ++s) {
      const double r = s * H / 1000;
      const double w = k.value(r, H);
      EXPECT_GE(w, 0.0) << k.name;
      EXPECT_LE(w, previous) << k.name << " r/H=" << r / H;
      EXPECT_LE(k.derivative(r, H), 0.0) << k.name;
      previous = w;
    }
  }
}

TEST(Kernels, QuinticSmoothAtBreakpoints) {
  // The spline's value and slope are continuous at H/3 and 2H/3 (it is C⁴ there).
  const double H = 1.0;
  for (double b : {H / 3, 2 * H / 3}) {
    for (const auto& [value, derivative] : {std::pair<Kernel, Kernel>{quintic2d, quintic2d_derivative},
                                            std::pair<Kernel, Kernel>{quintic3d, quintic3d_derivative}}) {
      EXPECT_NEAR(value(b * (1 - 1e-9), H), value(b * (1 + 1e-9), H), 1e-7);
      EXPECT_NEAR(derivative(b * (1 - 1e-9), H), derivative(b * (1 + 1e-9), H), 1e-7);
    }
  }
  // Flat at the centre (so the height of eq. 11 does not depend on a neighbour's exact spot there).
  EXPECT_EQ(quintic2d_derivative(0.0, H), 0.0);
}

TEST(Kernels, SpikySlopeAtCentre) {
  // The Spiky gradient does not vanish at r = 0 (no clustering): −30/(π H³) in 2D, −45/(π H⁴) in 3D.
  const double H = 0.37;
  EXPECT_DOUBLE_EQ(spiky2d_derivative(0.0, H), -30.0 / (std::numbers::pi * H * H * H));
  EXPECT_DOUBLE_EQ(spiky3d_derivative(0.0, H), -45.0 / (std::numbers::pi * H * H * H * H));
}

TEST(Kernels, ByName) {
  using tfsph::kernels::KernelKind;
  for (const char* name : {"quintic", "spiky", "poly6"}) EXPECT_EQ(kernel_name(parse_kernel_kind(name)), name);
  EXPECT_EQ(value2d(KernelKind::kQuintic, 0.1, 0.5), quintic2d(0.1, 0.5));
  EXPECT_EQ(derivative2d(KernelKind::kSpiky, 0.1, 0.5), spiky2d_derivative(0.1, 0.5));
  EXPECT_EQ(value3d(KernelKind::kPoly6, 0.1, 0.5), poly6_3d(0.1, 0.5));
  EXPECT_EQ(derivative3d(KernelKind::kQuintic, 0.1, 0.5), quintic3d_derivative(0.1, 0.5));
  try {
    parse_kernel_kind("gaussian");
    FAIL() << "expected an error";
  } catch (const tfsph::Error& e) {
    EXPECT_NE(std::string(e.what()).find("gaussian"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("quintic"), std::string::npos);
  }
}

}  // namespace
