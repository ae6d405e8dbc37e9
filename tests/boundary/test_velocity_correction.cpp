// The §7.4 velocity correction against implicit walls: hand cases, a moving wall, and many
// particles driven at a plane and at a rim for 1000 steps without one crossing.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary/velocity_correction.hpp"

namespace tfsph {
namespace {

ImplicitSolid floor_plane() {
  ImplicitSolid s;
  s.type = SolidType::kPlane;
  s.axis = {0.0, 0.0, 1.0};
  return s;
}

constexpr double kDt = 1e-3, kMargin = 0.5e-3;

TEST(VelocityCorrection, FarFromTheWallNothingChanges) {
  const double x[3] = {0.0, 0.0, 1.0};
  double u[3] = {1.0, 2.0, -3.0};
  EXPECT_FALSE(correct_wall_velocity({floor_plane()}, x, kDt, kDt, kMargin, u));
  EXPECT_EQ(u[2], -3.0);
  EXPECT_FALSE(correct_wall_velocity({}, x, kDt, kDt, kMargin, u));
}

TEST(VelocityCorrection, NearTheWallTheInwardComponentGoes) {
  const double x[3] = {0.0, 0.0, 0.3e-3};  // φ < margin
  double u[3] = {1.0, 2.0, -0.1};
  EXPECT_TRUE(correct_wall_velocity({floor_plane()}, x, kDt, kDt, kMargin, u));
  EXPECT_EQ(u[0], 1.0);
  EXPECT_EQ(u[1], 2.0);
  EXPECT_EQ(u[2], 0.0);
  // Moving away is left alone.
  double away[3] = {0.0, 0.0, 0.1};
  EXPECT_FALSE(correct_wall_velocity({floor_plane()}, x, kDt, kDt, kMargin, away));
}

TEST(VelocityCorrection, AFastParticleStopsAtTheMargin) {
  const double x[3] = {0.0, 0.0, 2e-3};
  double u[3] = {0.0, 0.0, -5.0};  // would end 3 mm inside
  EXPECT_TRUE(correct_wall_velocity({floor_plane()}, x, kDt, kDt, kMargin, u));
  // Exact up to the round-off of (margin − φ)/dt·dt + x on millimetre values (ulp ≈ 2e-19 m).
  EXPECT_NEAR(x[2] + u[2] * kDt, kMargin, 1e-15);
}

TEST(VelocityCorrection, ANonFinitePositionIsLeftAlone) {
  const double x[3] = {0.0, 0.0, std::nan("")};
  double u[3] = {0.0, 0.0, -5.0};
  EXPECT_FALSE(correct_wall_velocity({floor_plane()}, x, kDt, kDt, kMargin, u));
  EXPECT_EQ(u[2], -5.0);
  const double inf[3] = {0.0, 0.0, -INFINITY};
  EXPECT_FALSE(correct_wall_velocity({floor_plane()}, inf, kDt, kDt, kMargin, u));
  EXPECT_EQ(u[2], -5.0);
}

TEST(VelocityCorrection, AParticleInsideIsPushedOut) {
  const double x[3] = {0.0, 0.0, -1e-3};
  double u[3] = {0.0, 0.0, 0.0};
  EXPECT_TRUE(correct_wall_velocity({floor_plane()}, x, kDt, kDt, kMargin, u));
  EXPECT_NEAR(x[2] + u[2] * kDt, kMargin, 1e-15);  // round-off only, as above
}

TEST(VelocityCorrection, RelativeToAMovingWall) {
  ImplicitSolid wall = floor_plane();
  wall.velocity = {0.0, 0.0, 1.0};  // rising at 1 m/s
  // At the new time the wall is at z = 1e-3; the particle at 1.2e-3 is within the margin and
  // rises at 0.5 m/s, slower than the wall: its relative velocity −0.5 m/s is removed.
  const double x[3] = {0.0, 0.0, 1.2e-3};
  double u[3] = {0.3, 0.0, 0.5};
  EXPECT_TRUE(correct_wall_velocity({wall}, x, kDt, kDt, kMargin, u));
  EXPECT_DOUBLE_EQ(u[2], 1.0);
  EXPECT_EQ(u[0], 0.3);
}

// N particles pushed at a wall by a constant acceleration for 1000 steps (with random-looking
// tangential velocities): none may end with φ < 0. The margin correction is exact for a plane
// and first order in Δx/R for the torus, so φ >= 0 must hold everywhere.
double drive_at(const ImplicitSolid& solid, const double* start, const double* push, size_t n, double* min_phi_end) {
  std::vector<double> x(start, start + 3 * n), u(3 * n, 0.0);
  double worst = 1e300;
  for (int step = 0; step < 1000; ++step) {
    const double t = step * kDt;
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) u[3 * i + k] += push[k] * kDt + 0.1 * std::sin(1.0 + i + 7.0 * k + step) * kDt;
    correct_wall_velocities({solid}, n, x.data(), nullptr, t + kDt, kDt, kMargin, u.data());
    for (size_t i = 0; i < 3 * n; ++i) x[i] += u[i] * kDt;
    for (size_t i = 0; i < n; ++i) worst = std::min(worst, solid_distance(solid, &x[3 * i], t + kDt).phi);
  }
  *min_phi_end = worst;
  return worst;
}

TEST(VelocityCorrection, NoCrossingOfAPlaneIn1000Steps) {
  std::vector<double> x;
  for (int i = 0; i < 50; ++i) x.insert(x.end(), {0.01 * i, 0.0, 0.002 + 0.001 * (i % 7)});
  const double push[3] = {0.0, 0.0, -20.0};
  double worst = 0.0;
  drive_at(floor_plane(), x.data(), push, 50, &worst);
  EXPECT_GE(worst, 0.0);
  std::printf("plane: min φ over 1000 steps = %.3g m (margin %.3g m)\n", worst, kMargin);
}

TEST(VelocityCorrection, NoCrossingOfAMovingRimIn1000Steps) {
  ImplicitSolid rim;
  rim.type = SolidType::kCircularRim;
  rim.radius = 0.1;
  rim.wire_radius = 0.002;
  rim.velocity = {0.0, 0.0, 0.002};
  std::vector<double> x;
  for (int i = 0; i < 60; ++i) {
    const double a = 0.1047 * i, r = 0.07 + 0.0005 * (i % 11);
    x.insert(x.end(), {r * std::cos(a), r * std::sin(a), 0.0});
  }
  // Outward, in-plane push (per particle direction ≈ radial; a fixed push along x plus a
  // particle-dependent part through drive_at's sine term).
  const double push[3] = {15.0, 5.0, 0.0};
  double worst = 0.0;
  drive_at(rim, x.data(), push, 60, &worst);
  EXPECT_GE(worst, 0.0);
  std::printf("moving rim: min φ over 1000 steps = %.3g m\n", worst);
}

}  // namespace
}  // namespace tfsph
