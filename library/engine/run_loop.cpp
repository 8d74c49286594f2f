#include "engine/run_loop.hpp"

#include <chrono>

#include <nlohmann/json.hpp>

#include "engine/progress.hpp"
#include "engine/run_summary.hpp"

namespace dpm {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

RunReport runToEnd(RunPlan& plan, const std::filesystem::path& folder, const RunOptions& options) {
  Simulation& sim = *plan.simulation;
  const double dt = sim.settings().timeStep;
  auto finished = [&](long steps, double time) {
    return time >= sim.settings().endTime - 0.5 * dt || (options.maxSteps >= 0 && steps >= options.maxSteps);
  };
  // Contacts are recorded only for the force computations whose results an output will write.
  auto recordIfNeeded = [&](double time, long steps) {
    bool needed = false;
    for (auto& out : plan.outputs) needed = needed || out->needsContacts(time, steps, dt, finished(steps, time));
    sim.recordContacts(needed);
  };
  auto writeDue = [&] {
    for (auto& out : plan.outputs)
      if (out->due(sim)) out->write(sim);
  };

  RunHistory history = options.restart ? RunHistory::fromJson(options.restart->runRecord) : RunHistory{};
  if (options.restart) {
    restoreCheckpoint(plan, *options.restart, folder, plan.notes);
  } else {
    for (auto& out : plan.outputs) out->open(folder);
    recordIfNeeded(sim.time(), sim.steps());
    sim.ensureForces();
  }
  history.beginSegment(sim.time(), sim.steps(), options.restart ? "restart" : "start");

  CheckpointPolicy& policy = plan.checkpoints;
  if (policy.trigger) policy.trigger->due(sim.time(), sim.steps(), dt);  // events up to now are done
  const auto start = Clock::now();
  auto lastCheckpointAt = start;
  RunReport report;
  long lastCheckpointStep = options.restart ? sim.steps() : -1;
  auto checkpoint = [&](const char* why) {
    if (!policy.enabled || sim.steps() == lastCheckpointStep) return;
    history.endSegment(sim.time(), sim.steps(), secondsSince(start), why);
    report.lastCheckpoint = writeCheckpoint(plan, options.source, history.toJson(), folder, policy.keep);
    history.reopenSegment();
    lastCheckpointStep = sim.steps();
    lastCheckpointAt = Clock::now();
  };

  if (!options.restart) writeDue();
  Progress progress(options.progress, sim.settings().endTime);
  while (!finished(sim.steps(), sim.time())) {
    recordIfNeeded(sim.time() + dt, sim.steps() + 1);
    sim.step();
    writeDue();
    progress.update(sim.time(), sim.steps(), sim.particles().owned());
    if (options.stopRequest && *options.stopRequest) {
      report.stoppedBySignal = *options.stopRequest;
      checkpoint("signal");
      break;
    }
    const bool triggered = policy.trigger && policy.trigger->due(sim.time(), sim.steps(), dt);
    if (triggered || secondsSince(lastCheckpointAt) >= policy.wallSeconds) checkpoint("checkpoint");
  }
  progress.finish();
  const bool complete = report.stoppedBySignal == 0;
  if (complete) {
    for (auto& out : plan.outputs)
      for (auto& f : out->close(sim)) report.files.push_back(f);
    if (policy.atEnd) checkpoint("end");
  }
  report.wallSeconds = secondsSince(start);
  report.steps = sim.steps();
  report.particles = sim.particles().owned();
  const long stepsNow = sim.steps() - history.segmentStartStep();
  report.particleStepsPerSecond =
      report.wallSeconds > 0 ? static_cast<double>(stepsNow) * static_cast<double>(report.particles) / report.wallSeconds : 0;
  if (complete)
    for (auto& stage : plan.stages)
      for (auto& f : stage->run(sim, folder)) report.files.push_back(f);
  history.endSegment(sim.time(), sim.steps(), report.wallSeconds, complete ? "end" : "signal");
  report.files.push_back(writeRunSummary(folder, plan, history, complete ? "complete" : "interrupted",
                                            options.baselineMemoryBytes));
  return report;
}

}  // namespace dpm
