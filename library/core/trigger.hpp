#pragma once
// "Every 0.01 s" or "every 1000 steps": when an output is due. The first event is at the start.
#include <cmath>

namespace dpm {

class Trigger {
 public:
  static Trigger everyTime(double interval) { return Trigger(interval, 0); }
  static Trigger everySteps(long steps) { return Trigger(0, steps); }

  // True when an event falls on this step; moves on to the next event.
  bool due(double t, long step, double dt) {
    if (!wouldBeDue(t, step, dt)) return false;
    if (steps_ == 0)
      while (next_ <= t + 0.5 * dt) next_ += interval_;
    return true;
  }
  // The same question without moving on (to prepare a step whose output needs extra data).
  bool wouldBeDue(double t, long step, double dt) const {
    if (steps_ > 0) return step % steps_ == 0;
    // Half a step of slack, so that round-off in t never skips or doubles an event.
    return t >= next_ - 0.5 * dt;
  }

  // The time of the next event (time triggers): all the state a checkpoint needs.
  double nextTime() const { return next_; }
  void setNextTime(double t) { next_ = t; }

 private:
  Trigger(double interval, long steps) : interval_(interval), steps_(steps) {}
  double interval_;
  long steps_;
  double next_ = 0;
};

}  // namespace dpm
