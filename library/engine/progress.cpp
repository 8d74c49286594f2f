#include "engine/progress.hpp"

#include <cstdio>

#include <fmt/core.h>

namespace dpm {

void Progress::update(double time, long step, double particleSteps) {
  if (!options_.live && options_.logEverySeconds <= 0) return;
  const auto now = Clock::now();
  const bool draw = options_.live && now - lastDraw_ >= std::chrono::milliseconds(500);
  const bool log = options_.logEverySeconds > 0 &&
                   std::chrono::duration<double>(now - lastLog_).count() >= options_.logEverySeconds;
  if (!draw && !log) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // Of what this segment has to do: a restart at 90% is not 90% done in no time.
  const double span = endTime_ - startTime_;
  const double done = span > 0 ? (time - startTime_) / span : 1;
  const double percent = endTime_ > 0 ? 100 * time / endTime_ : 100;
  const double eta = done > 0 ? elapsed * (1 - done) / done : 0;
  const double rate = elapsed > 0 ? particleSteps / elapsed : 0;
  if (draw) {
    lastDraw_ = now;
    fmt::print(stderr, "\r  {:5.1f}%  t = {:.4g} s  ETA {:.0f} s  {:.3g} particle-steps/s   ", percent, time, eta, rate);
    drawn_ = true;
  }
  if (log) {
    lastLog_ = now;
    fmt::print(stdout, "progress: {:.1f}%  t = {:.6g} s  step {}  wall {:.1f} s  ETA {:.0f} s  {:.3g} particle-steps/s\n",
               percent, time, step, elapsed, eta, rate);
    std::fflush(stdout);
  }
}

void Progress::finish() {
  if (drawn_) fmt::print(stderr, "\r{:80}\r", "");
}

}  // namespace dpm
