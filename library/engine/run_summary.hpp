#pragma once
// The record of a run across restarts (segments: start or restart -> checkpoint, signal, steps or end), kept in
// every checkpoint, and summary.json: counts, times, the energy balance and the cost of the run.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace dpm {

struct RunPlan;

class RunHistory {
 public:
  struct Segment {
    std::string began;  // "start" or "restart"
    double startTime = 0, endTime = 0;
    long startStep = 0, endStep = 0;
    double wallSeconds = 0;
    std::string ended;  // "checkpoint", "signal", "steps" (--steps), "end", or "" while it runs
    // The checkpoint at its end exists only because the run stopped there, off the case's schedule.
    bool offSchedule = false;
    // The work done: the particle count summed over the segment's steps (a draining hopper's cost is not
    // its final count times the steps), and the most particles it held (what its memory was for).
    double particleSteps = 0;
    std::size_t peakParticles = 0;
    bool particleStepsKnown = true;  // false in records written before they were counted
  };
  static RunHistory fromJson(const std::string& text);  // throws FormatError
  std::string toJson() const;

  void beginSegment(double time, long step, const std::string& how, std::size_t particles);
  // After each step of the current segment, with the particles it ended with.
  void countStep(std::size_t particles) {
    auto& s = segments_.back();
    s.particleSteps += static_cast<double>(particles);
    if (particles > s.peakParticles) s.peakParticles = particles;
  }
  // Closes the current segment here; reopenSegment() continues it (a checkpoint records it as closed).
  void endSegment(double time, long step, double wallSeconds, const std::string& why, bool offSchedule = false);
  void reopenSegment();
  long segmentStartStep() const { return segments_.empty() ? 0 : segments_.back().startStep; }
  const std::vector<Segment>& segments() const { return segments_; }
  double totalWallSeconds() const;
  // Summed over the segments; a segment recorded without its count is taken at `particlesNow` per step.
  double totalParticleSteps(std::size_t particlesNow) const;

 private:
  std::vector<Segment> segments_;
};

// Writes <folder>/summary.json (atomically) and returns its path. `status`: "complete", "stopped" (--steps)
// or "interrupted" (signal).
// `files`: what the outputs and stages wrote, relative to `folder` (summary.json itself is added to them);
// `overrides`: the --set KEY=VALUE the case was run with.
std::filesystem::path writeRunSummary(const std::filesystem::path& folder, const RunPlan& plan,
                                      const RunHistory& history, const std::string& status, double baselineMemoryBytes,
                                      const std::vector<std::string>& files, const std::vector<std::string>& overrides);

// The resident memory of this process now, in bytes (Linux /proc/self/statm), or 0 if unknown.
double residentMemoryBytes();

}  // namespace dpm
