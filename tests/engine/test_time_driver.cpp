#include <gtest/gtest.h>

#include <cmath>

#include "engine/time_driver.hpp"

namespace tfsph {
namespace {

TEST(TimeDriver, NextMultipleAfterATimeOnAMultipleIsTheOneAfterIt) {
  // 1.2/0.2 = 5.999999999999999 in doubles: the floor alone gives 6 × 0.2 = 1.2000000000000002,
  // a checkpoint time one step after a restart at 1.2 (found resuming a run checkpointed every 0.2 s).
  EXPECT_NEAR(next_multiple_after(1.2, 0.2), 1.4, 1e-15);
  // Every multiple k·Δ of the usual intervals, as a run reaches it (computed by multiplication,
  // as the time driver's frame times are) or by accumulation: the next is (k + 1)·Δ.
  for (double interval : {0.05, 0.1, 0.2, 0.3, 0.5, 1.0, 0.02}) {
    double accumulated = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      for (double t : {k * interval, accumulated}) {
        const double next = next_multiple_after(t, interval);
        ASSERT_NEAR(next, (k + 1) * interval, 1e-9 * (k + 1) * interval) << "t = " << t << ", interval " << interval;
        ASSERT_GT(next, t);
      }
      accumulated += interval;
    }
  }
  // Between multiples: the next one; from zero: the first.
  EXPECT_DOUBLE_EQ(next_multiple_after(0.6004, 0.2), 4 * 0.2);
  EXPECT_DOUBLE_EQ(next_multiple_after(0.0, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(next_multiple_after(0.1999, 0.2), 0.2);
}

TEST(TimeDriver, StepsHitTheFrameTimesExactly) {
  const TimeDriver driver(0.05, 0.12);
  double time = 0.0;
  std::int64_t frame = 1;
  int frames = 0;
  while (!driver.finished(time)) {
    const double dt = driver.step_size(time, 0.007, frame);
    EXPECT_LE(dt, 0.007);
    bool reached = false;
    time = driver.advance(time, dt, frame, reached);
    if (reached) {
      EXPECT_EQ(time, driver.frame_time(frame));  // snapped, not accumulated
      ++frame;
      ++frames;
    }
  }
  EXPECT_EQ(frames, 3);            // 0.05, 0.10 and the end, 0.12
  EXPECT_EQ(time, 0.12);
}

}  // namespace
}  // namespace tfsph
