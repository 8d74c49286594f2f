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

void writeDueOutputs(RunPlan& plan) {
  const Simulation& sim = *plan.simulation;
  for (std::size_t k = 0; k < plan.outputs.size(); ++k)
    if (plan.outputs[k]->due(sim) && sim.outputEnabled(k)) plan.outputs[k]->write(sim);
  for (auto& [k, stage] : plan.samplingStages)
    if (stage->due(sim)) stage->write(sim);
}

std::vector<std::filesystem::path> closeOutputs(RunPlan& plan) {
  const Simulation& sim = *plan.simulation;
  std::vector<std::filesystem::path> files;
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    if (sim.outputEnabled(k)) plan.outputs[k]->write(sim);  // the final state (an output skips a step it wrote)
    for (auto& f : plan.outputs[k]->close(sim)) files.push_back(f);
  }
  for (auto& [k, stage] : plan.samplingStages) {
    stage->write(sim);
    for (auto& f : stage->close(sim)) files.push_back(f);
  }
  return files;
}

RunReport runToEnd(RunPlan& plan, const std::filesystem::path& folder, const RunOptions& options) {
  Simulation& sim = *plan.simulation;
  const double dt = sim.settings().timeStep;
  auto atEnd = [&](double time) { return time >= sim.settings().endTime - 0.5 * dt; };
  // --steps is a planned stop before the end: like a signal, it leaves the outputs open and a checkpoint.
  auto atStepLimit = [&] { return options.maxSteps >= 0 && sim.steps() >= options.maxSteps && !atEnd(sim.time()); };
  // Contacts are recorded only for the force computations whose results an output will write
  // (`last`: close() writes the final state, at the end only).
  auto recordIfNeeded = [&](double time, long steps) {
    bool needed = false;
    for (auto& out : plan.outputs) needed = needed || out->needsContacts(time, steps, dt, atEnd(time));
    for (auto& [k, stage] : plan.samplingStages) needed = needed || stage->needsContacts(time, steps, dt, atEnd(time));
    sim.recordContacts(needed);
  };
  auto writeDue = [&] { writeDueOutputs(plan); };

  RunHistory history = options.restart ? RunHistory::fromJson(options.restart->runRecord) : RunHistory{};
  if (options.restart) {
    restoreCheckpoint(plan, *options.restart, folder, plan.notes);
  } else {
    for (auto& out : plan.outputs) out->open(folder);
    for (auto& [k, stage] : plan.samplingStages) stage->open(folder);
    recordIfNeeded(sim.time(), sim.steps());
    sim.ensureForces();
  }
  // A checkpoint that exists only because the run stopped there (off the case's schedule) is one an
  // uninterrupted run would not have: it goes once this run has written a later one.
  std::filesystem::path superseded;
  if (options.restart && !history.segments().empty() && history.segments().back().offSchedule)
    superseded = checkpointFileFor(folder, sim.steps());
  history.beginSegment(sim.time(), sim.steps(), options.restart ? "restart" : "start", sim.particles().owned());

  CheckpointPolicy& policy = plan.checkpoints;
  if (policy.trigger) policy.trigger->due(sim.time(), sim.steps(), dt);  // events up to now are done
  const auto start = Clock::now();
  auto lastCheckpointAt = start;
  RunReport report;
  long lastCheckpointStep = options.restart ? sim.steps() : -1;
  bool stopCheckpointOffSchedule = false;  // for the summary's record of this segment
  auto checkpoint = [&](const char* why, bool offSchedule = false) {
    if (!policy.enabled || sim.steps() == lastCheckpointStep) return;
    stopCheckpointOffSchedule = offSchedule;
    history.endSegment(sim.time(), sim.steps(), secondsSince(start), why, offSchedule);
    report.lastCheckpoint = writeCheckpoint(plan, options.source, history.toJson(), folder, policy.keep, superseded);
    superseded.clear();
    history.reopenSegment();
    lastCheckpointStep = sim.steps();
    lastCheckpointAt = Clock::now();
  };
  // At a stop, before the trigger has seen this step: would an uninterrupted run checkpoint here too?
  // (Not at the step the segment began with: the trigger passes over the events up to it.)
  auto offSchedule = [&] {
    return sim.steps() == history.segmentStartStep() ||
           !(policy.trigger && policy.trigger->wouldBeDue(sim.time(), sim.steps(), dt));
  };

  if (!options.restart) writeDue();
  Progress progress(options.progress, sim.time(), sim.settings().endTime);
  report.stoppedAtStepLimit = atStepLimit();  // e.g. resume --steps at or below the checkpoint's step
  while (!report.stoppedAtStepLimit && !atEnd(sim.time())) {
    recordIfNeeded(sim.time() + dt, sim.steps() + 1);
    sim.step();
    writeDue();
    history.countStep(sim.particles().owned());
    progress.update(sim.time(), sim.steps(), history.segments().back().particleSteps);
    if (options.stopRequest && *options.stopRequest) {
      report.stoppedBySignal = *options.stopRequest;
      checkpoint("signal", offSchedule());
      break;
    }
    if (atStepLimit()) {
      report.stoppedAtStepLimit = true;
      break;
    }
    // The end checkpoint (after close()) stands for one the trigger would write here, so that the run
    // record says the run ended.
    if (atEnd(sim.time()) && policy.atEnd) break;
    const bool triggered = policy.trigger && policy.trigger->due(sim.time(), sim.steps(), dt);
    if (triggered || secondsSince(lastCheckpointAt) >= policy.wallSeconds) checkpoint("checkpoint");
  }
  progress.finish();
  // Written whatever at_end says: a stop is meant to be continued.
  if (report.stoppedAtStepLimit) checkpoint("steps", offSchedule());
  const bool complete = report.stoppedBySignal == 0 && !report.stoppedAtStepLimit;
  if (complete) {
    for (auto& f : closeOutputs(plan)) report.files.push_back(f);
    if (policy.atEnd) checkpoint("end");
  }
  report.wallSeconds = secondsSince(start);
  report.steps = sim.steps();
  report.particles = sim.particles().owned();
  const double particleStepsNow = history.segments().back().particleSteps;
  report.particleStepsPerSecond = report.wallSeconds > 0 ? particleStepsNow / report.wallSeconds : 0;
  if (complete)
    for (auto& stage : plan.stages)
      for (auto& f : stage->run(sim, folder)) report.files.push_back(f);
  const char* ended = complete ? "end" : report.stoppedAtStepLimit ? "steps" : "signal";
  history.endSegment(sim.time(), sim.steps(), report.wallSeconds, ended, stopCheckpointOffSchedule);
  const char* status = complete ? "complete" : report.stoppedAtStepLimit ? "stopped" : "interrupted";
  // Relative to the run folder, however it was named: the same list after a run and after a resume.
  const auto absoluteFolder = std::filesystem::absolute(folder).lexically_normal();
  std::vector<std::string> files;
  for (auto& f : report.files) {
    f = std::filesystem::absolute(f).lexically_normal().lexically_relative(absoluteFolder);
    files.push_back(f.string());
  }
  report.files.push_back(writeRunSummary(folder, plan, history, status, options.baselineMemoryBytes, files,
                                         options.source.overrides)
                             .filename());
  return report;
}

}  // namespace dpm
