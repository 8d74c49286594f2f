#include "engine/run_loop.hpp"

#include <chrono>

#include "engine/progress.hpp"

namespace dpm {

RunReport runToEnd(RunPlan& plan, const std::filesystem::path& folder, const RunOptions& options) {
  Simulation& sim = *plan.simulation;
  for (auto& out : plan.outputs) out->open(folder);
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
  recordIfNeeded(sim.time(), sim.steps());
  sim.ensureForces();
  const auto start = std::chrono::steady_clock::now();
  Progress progress(options.progress, sim.settings().endTime);
  auto writeDue = [&] {
    for (auto& out : plan.outputs)
      if (out->due(sim)) out->write(sim);
  };
  writeDue();
  while (!finished(sim.steps(), sim.time())) {
    recordIfNeeded(sim.time() + dt, sim.steps() + 1);
    sim.step();
    writeDue();
    progress.update(sim.time(), sim.steps(), sim.particles().owned());
  }
  progress.finish();
  RunReport report;
  for (auto& out : plan.outputs)
    for (auto& f : out->close(sim)) report.files.push_back(f);
  report.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.steps = sim.steps();
  report.particles = sim.particles().owned();
  report.particleStepsPerSecond =
      report.wallSeconds > 0 ? static_cast<double>(report.steps) * static_cast<double>(report.particles) / report.wallSeconds : 0;
  for (auto& stage : plan.stages)
    for (auto& f : stage->run(sim, folder)) report.files.push_back(f);
  return report;
}

}  // namespace dpm
