#pragma once
// Time stepping with frame times hit exactly: frame k is at k * frame_interval (computed by
// multiplication, never accumulated), the last one at end_time.
#include <cstdint>

namespace tfsph {

// The first multiple k·interval (k an integer, by multiplication) later than `time`, where a time
// within 1e-9 interval below a multiple counts as on it (round-off): a run restarted at t = 1.2 with an interval of
// 0.2 (1.2/0.2 = 5.999…) gets 1.4, not 1.2000000000000002, which the next step would reach.
double next_multiple_after(double time, double interval);

class TimeDriver {
 public:
  TimeDriver(double frame_interval, double end_time) : frame_interval_(frame_interval), end_time_(end_time) {}

  // Time of the next frame after `frame` frames have been written.
  double frame_time(std::int64_t frame) const;
  // The step to take from `time` towards the next frame: the physics' stable dt, cut so the
  // frame is hit exactly; when one more full step would leave a sliver shorter than dt, the
  // remainder is split in two equal steps instead.
  double step_size(double time, double stable_dt, std::int64_t next_frame) const;
  // After a step of `dt` from `time`: the new time, snapped onto the frame time if reached.
  double advance(double time, double dt, std::int64_t next_frame, bool& frame_reached) const;
  bool finished(double time) const { return time >= end_time_; }
  double end_time() const { return end_time_; }

 private:
  double frame_interval_, end_time_;
};

}  // namespace tfsph
