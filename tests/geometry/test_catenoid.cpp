// The analytic catenoid between two rims (paper Fig. 17, Appendix B).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "geometry/catenoid.hpp"

namespace {

using namespace tfsph;

TEST(Catenoid, LaplaceLimit) {
  // d/D = t*/cosh t* with t* tanh t* = 1: 0.6627434193 (tabulated value of the Laplace limit).
  EXPECT_NEAR(catenoid_laplace_limit(), 0.6627434193, 1e-9);
  const double R = 0.22;
  EXPECT_TRUE(catenoid_neck_radius(R, 0.999 * catenoid_laplace_limit() * 2 * R).has_value());
  EXPECT_FALSE(catenoid_neck_radius(R, 1.001 * catenoid_laplace_limit() * 2 * R).has_value());
  EXPECT_THROW(catenoid_neck_radius(0.0, 0.1), Error);
}

TEST(Catenoid, PassesThroughTheRimsWithTheLargerNeck) {
  const double R = 0.22;
  for (double ratio : {0.05, 0.2, 0.4, 0.6, 0.66}) {
    const double d = ratio * 2 * R;
    const auto a = catenoid_neck_radius(R, d);
    ASSERT_TRUE(a.has_value());
    EXPECT_NEAR(catenoid_radius(*a, 0.5 * d), R, 1e-12 * R);   // through the rim
    EXPECT_NEAR(catenoid_radius(*a, -0.5 * d), R, 1e-12 * R);
    // The stable branch: t = d/(2a) below t* = 1.19968 (the other root lies above it).
    EXPECT_LT(d / (2 * *a), 1.19968);
    EXPECT_LT(*a, R);
  }
  // Known value: R = 1, d = 1 (d/D = 0.5) needs cosh(t)/t = 2R/d = 2, whose smaller root is
  // t = 0.5893878 (bisection offline), so a = d/(2t).
  const auto a = catenoid_neck_radius(1.0, 1.0);
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(std::cosh(0.5 / *a) * *a, 1.0, 1e-12);
  EXPECT_NEAR(0.5 / *a, 0.589388, 1e-5);
  // Short separations: the neck hardly narrows, a → R − d²/(8R) (the catenary's sag).
  const auto near = catenoid_neck_radius(1.0, 0.01);
  EXPECT_NEAR(*near, 1.0 - 0.01 * 0.01 / 8.0, 1e-8);
}

}  // namespace
