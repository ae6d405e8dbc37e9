#include "engine/time_driver.hpp"

#include <algorithm>
#include <cmath>

namespace tfsph {

double next_multiple_after(double time, double interval) {
  double k = std::floor(time / interval) + 1.0;
  // A time a few ulp below k·interval (the quotient rounded down, or a time accumulated over steps)
  // is on it; 1e-9 of the interval is far below any step and far above the round-off.
  if (k * interval - time <= 1e-9 * interval) k += 1.0;
  return k * interval;
}

double TimeDriver::frame_time(std::int64_t frame) const {
  return std::min(end_time_, static_cast<double>(frame) * frame_interval_);
}

double TimeDriver::step_size(double time, double stable_dt, std::int64_t next_frame) const {
  const double remaining = frame_time(next_frame) - time;
  if (stable_dt >= remaining) return remaining;
  if (2 * stable_dt >= remaining) return 0.5 * remaining;
  return stable_dt;
}

double TimeDriver::advance(double time, double dt, std::int64_t next_frame, bool& frame_reached) const {
  const double target = frame_time(next_frame);
  const double t = time + dt;
  frame_reached = t >= target || dt == target - time;
  return frame_reached ? target : t;
}

}  // namespace tfsph
