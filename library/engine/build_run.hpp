#pragma once
// From a validated case to something that runs: the simulation, its outputs and its stages.
#include <memory>
#include <string>
#include <vector>

#include "case/load_case.hpp"
#include "engine/build_context.hpp"
#include "engine/checkpoint.hpp"
#include "engine/resource_guard.hpp"
#include "engine/simulation.hpp"
#include "io/output.hpp"
#include "stages/stage.hpp"

namespace dpm {

struct RunPlan {
  std::string name;
  std::unique_ptr<Simulation> simulation;
  std::vector<std::unique_ptr<Output>> outputs;
  std::vector<std::string> outputTypes;  // the case's type name of each output, to match them on restart
  std::vector<std::unique_ptr<Stage>> stages;
  CheckpointPolicy checkpoints;
  std::vector<SceneSource> startedFrom;  // other runs' files the scene was read from (from_file on hdf5)
  std::vector<std::string> notes;  // what was chosen, for the log ("time step 1e-6 s = t_c/51")

  // The stages that sample the run as it goes (Stage::duringRun), with their index in 'stages'; set with the
  // stages (the run loop asks for them every step).
  std::vector<std::pair<std::size_t, Output*>> samplingStages;
};

// Throws CaseError (with file:line:col) for problems only visible once things are built: overlapping
// particles, a time step too large for the stiffness, a missing contact law, a domain too small, a wall
// across a periodic axis, more particles than memory holds (`limits`).
RunPlan buildRun(const LoadedCase& loaded, const BuildLimits& limits = {});

}  // namespace dpm
