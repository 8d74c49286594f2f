#pragma once
// Runs a plan to its end time: steps, outputs on their triggers, a NaN watch, then the stages.
#include <filesystem>
#include <vector>

#include "engine/build_run.hpp"

namespace dpm {

struct RunReport {
  long steps = 0;
  std::size_t particles = 0;
  double wallSeconds = 0;        // stepping and output
  double particleStepsPerSecond = 0;
  std::vector<std::filesystem::path> files;  // what the user should open
};

struct RunOptions {
  bool progress = false;
  long maxSteps = -1;  // stop early after this many steps (tests), -1 = run to end_time
};

// Throws RunError when the run fails (non-finite state, I/O).
RunReport runToEnd(RunPlan& plan, const std::filesystem::path& folder, const RunOptions& options);

}  // namespace dpm
