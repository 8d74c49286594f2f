#pragma once
// Progress of a long run: percent, simulated time, ETA and particle-steps per second, for this segment of the
// run (after a restart: since the restart). Two forms, either or both:
// - on a terminal (stderr, or forced by --progress): one line redrawn at most twice a second;
// - in a log (stdout not a terminal: a batch job's output file): a plain line every `logEverySeconds`, so that
//   a long run shows it is alive (0 turns it off).
#include <chrono>
#include <cstddef>

namespace dpm {

struct ProgressOptions {
  bool live = false;           // the redrawn line on stderr
  double logEverySeconds = 0;  // a line on stdout this often; 0 = none
};

class Progress {
 public:
  Progress(const ProgressOptions& options, double startTime, double endTime)
      : options_(options), startTime_(startTime), endTime_(endTime) {}
  // `particleSteps`: the particle count summed over this segment's steps.
  void update(double time, long step, double particleSteps);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  ProgressOptions options_;
  double startTime_, endTime_;
  Clock::time_point start_ = Clock::now(), lastDraw_ = start_, lastLog_ = start_;
  bool drawn_ = false;
};

}  // namespace dpm
