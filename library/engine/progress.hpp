#pragma once
// Progress of a long run on a terminal: percent, simulated time, ETA and particle-steps per second,
// redrawn at most twice a second. Silent when stderr is not a terminal (logs, CI).
#include <chrono>
#include <cstddef>

namespace dpm {

class Progress {
 public:
  Progress(bool enabled, double endTime) : enabled_(enabled), endTime_(endTime) {}
  void update(double time, long steps, std::size_t particles);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  double endTime_;
  Clock::time_point start_ = Clock::now(), lastDraw_ = start_;
  bool drawn_ = false;
};

}  // namespace dpm
