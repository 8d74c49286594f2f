#pragma once
// "Every 0.01 s" or "every 1000 steps": when an output is due. The first event is at the start.
#include <cmath>

namespace dpm {

class Trigger {
 public:
  static Trigger everyTime(double interval) { return Trigger(interval, 0); }
  static Trigger everySteps(long steps) { return Trigger(0, steps); }

  bool due(double t, long step, double dt) {
    if (steps_ > 0) return step % steps_ == 0;
    // Half a step of slack, so that round-off in t never skips or doubles an event.
    if (t < next_ - 0.5 * dt) return false;
    while (next_ <= t + 0.5 * dt) next_ += interval_;
    return true;
  }

 private:
  Trigger(double interval, long steps) : interval_(interval), steps_(steps) {}
  double interval_;
  long steps_;
  double next_ = 0;
};

}  // namespace dpm
