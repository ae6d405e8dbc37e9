// Air drag on the normal motion (film/normal_damping.hpp), used by the catenoid deck: it removes
// only the normal velocity component, leaves rim particles alone, and damps a normal oscillation
// at the rate c/2 of a damped oscillator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "film/normal_damping.hpp"

namespace {

using namespace tfsph;

TEST(NormalDamping, RemovesOnlyTheNormalComponent) {
  const double s = 1.0 / std::sqrt(2.0);
  const double normal[6] = {0, 0, 1, s, s, 0};
  const double velocity[6] = {1, 2, 3, 1, -1, 2};  // particle 1: tangential only
  double a[6] = {0, 0, 0, 0, 0, 0};
  add_normal_damping(2, 2.0, normal, velocity, nullptr, a);
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_DOUBLE_EQ(a[2], -6.0);  // −c (u·n) n with u·n = 3
  for (int k = 3; k < 6; ++k) EXPECT_DOUBLE_EQ(a[k], 0.0);
}

TEST(NormalDamping, SkipsRimParticlesAndZeroRate) {
  const double normal[6] = {0, 0, 1, 0, 0, 1};
  const double velocity[6] = {0, 0, 1, 0, 0, 1};
  const double boundary[2] = {1.0, 0.0};
  double a[6] = {0, 0, 0, 0, 0, 0};
  add_normal_damping(2, 0.0, normal, velocity, boundary, a);
  for (double v : a) EXPECT_EQ(v, 0.0);
  add_normal_damping(2, 3.0, normal, velocity, boundary, a);
  EXPECT_EQ(a[2], 0.0);         // the rim particle follows its solid
  EXPECT_DOUBLE_EQ(a[5], -3.0);
}

// z'' = −ω² z − c z' by symplectic Euler with the drag from add_normal_damping: after 5 periods the
// amplitude is e^(−c t/2) = 0.3256 of the start. ω = 14/s, c = 1/s (the catenoid's start-up mode
// and the deck's drag), dt = 1e-4 s. The integrator and the amplitude estimate (from z and z'/ω)
// miss it by 2.4e-4; a drag rate off by 1% misses by 3.5e-3, so the bound is 1e-3.
TEST(NormalDamping, DampsANormalOscillationAtHalfTheRate) {
  const double omega = 14.0, c = 1.0, dt = 1e-4;
  const double normal[3] = {0, 0, 1};
  double x[3] = {0, 0, 1e-3}, u[3] = {0, 0, 0};
  const double period = 2 * std::numbers::pi / omega;
  const auto steps = static_cast<long long>(std::llround(5 * period / dt));
  for (long long n = 0; n < steps; ++n) {
    double a[3] = {0, 0, -omega * omega * x[2]};
    add_normal_damping(1, c, normal, u, nullptr, a);
    for (int k = 0; k < 3; ++k) u[k] += a[k] * dt;
    for (int k = 0; k < 3; ++k) x[k] += u[k] * dt;
  }
  // Amplitude from the energy of the undamped oscillator, phase independent.
  const double t = static_cast<double>(steps) * dt;
  const double amplitude = std::sqrt(x[2] * x[2] + u[2] * u[2] / (omega * omega));
  EXPECT_NEAR(amplitude / 1e-3, std::exp(-c * t / 2), 1e-3);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[1], 0.0);
}

}  // namespace
