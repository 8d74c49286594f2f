#include "engine/progress.hpp"

#include <fmt/core.h>

namespace dpm {

void Progress::update(double time, long steps, std::size_t particles) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (now - lastDraw_ < std::chrono::milliseconds(500)) return;
  lastDraw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = endTime_ > 0 ? time / endTime_ : 1;
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  fmt::print(stderr, "\r  {:5.1f}%  t = {:.4g} s  ETA {:.0f} s  {:.3g} particle-steps/s   ", 100 * fraction, time,
             eta, elapsed > 0 ? static_cast<double>(steps) * static_cast<double>(particles) / elapsed : 0.0);
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_) fmt::print(stderr, "\r{:80}\r", "");
}

}  // namespace dpm
