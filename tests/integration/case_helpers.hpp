#pragma once
// Builds runs from case text in tests, through the same loading path as `dpmapp run`.
#include <filesystem>
#include <fstream>
#include <string>

#include "../scratch_folder.hpp"
#include "case/load_case.hpp"
#include "engine/build_run.hpp"
#include "io/binary_stream.hpp"

namespace dpm::test {

inline std::filesystem::path sourceDir() { return DPM_SOURCE_DIR; }

// The case file lives in a scratch folder only while it is built: buildRun reads everything the case names
// (meshes, relative to the case's folder) and nothing built keeps reading from it.
inline RunPlan planFromYaml(const std::string& name, const std::string& yaml, const BuildLimits& limits = {}) {
  const ScratchFolder folder(name);
  const auto file = folder.path() / (name + ".yaml");
  std::ofstream(file) << yaml;
  return buildRun(loadCase(file.string()), limits);
}

// The simulation's checkpoint state once it has run to `steps` (from wherever it is): restart tests compare
// these bytes between a straight run and one restored from an earlier state.
inline std::string stateAfter(Simulation& sim, long steps) {
  sim.ensureForces();
  while (sim.steps() < steps) sim.step();
  BinaryWriter out;
  sim.saveState(out);
  return out.bytes();
}

// The contacts a wall reports for a sphere centre x within `range` (world frame).
inline std::vector<WallContact> contactsOf(const Wall& wall, const Vec3& x, double range) {
  std::vector<WallContact> out;
  wall.contacts(x, range, out);
  return out;
}

}  // namespace dpm::test
