#pragma once
// Runs a plan to its end time: steps, outputs on their triggers, checkpoints, a stop on request (signal,
// --steps), then the stages and summary.json.
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/build_run.hpp"
#include "engine/progress.hpp"

namespace dpm {

struct RunReport {
  long steps = 0;
  std::size_t particles = 0;
  double wallSeconds = 0;        // stepping and output, this session
  double particleStepsPerSecond = 0;
  int stoppedBySignal = 0;       // the signal that stopped the run early, or 0
  bool stoppedAtStepLimit = false;  // RunOptions::maxSteps reached before end_time
  std::filesystem::path lastCheckpoint;
  std::vector<std::filesystem::path> files;  // what the user should open, relative to the run folder
};

struct RunOptions {
  ProgressOptions progress;
  // Stop when the run's step count (from its start, not the restart's) reaches this, -1 = run to end_time.
  // A planned stop: a checkpoint, the outputs left open (no final snapshot), no stages, status "stopped".
  long maxSteps = -1;
  // Set (by a signal handler) to the signal's number to stop after the current step with a checkpoint.
  const volatile std::sig_atomic_t* stopRequest = nullptr;
  const CheckpointContents* restart = nullptr;  // continue from this checkpoint instead of starting
  CaseSource source;  // stored in every checkpoint
  // Resident memory before the case was read (the executable and its libraries), so that summary.json
  // can report the memory of the run itself per particle.
  double baselineMemoryBytes = 0;
};

// The outputs whose trigger falls on the present step write it. One an event disabled does not, but its
// schedule moves on (due() is asked): enabled again, it writes at its next scheduled time, and nothing in between.
void writeDueOutputs(RunPlan& plan);
// After the last step: the enabled outputs write the final state (unless it was just written), every output
// closes; returns the files a user should open.
std::vector<std::filesystem::path> closeOutputs(RunPlan& plan);

// Throws RunError when the run fails (non-finite state, I/O). `folder` is the run folder.
RunReport runToEnd(RunPlan& plan, const std::filesystem::path& folder, const RunOptions& options);

}  // namespace dpm
