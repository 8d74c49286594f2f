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

// What building the case reports: the errors' text, or "accepted" when it builds.
inline std::string buildProblem(const std::string& name, const std::string& yaml) {
  try {
    planFromYaml(name, yaml);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "accepted";
}

// Runs the simulation on to step `steps` (from wherever it is).
inline void stepTo(Simulation& sim, long steps) {
  sim.ensureForces();
  while (sim.steps() < steps) sim.step();
}

// The simulation's checkpoint state once it has run to `steps` (from wherever it is): restart tests compare
// these bytes between a straight run and one restored from an earlier state.
inline std::string stateAfter(Simulation& sim, long steps) {
  stepTo(sim, steps);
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

// The head of the protocol tests' small scenes, up to and including "particles:": one species g (2500 kg/m^3),
// a linear law (e = 0.5, t_c = 1 ms), a 2 m box about the origin under gravity -9.81 z. The caller appends the
// particle entries and the rest (walls, events, controllers...).
inline std::string boxSceneHead(const std::string& endTime, const std::string& timeStep) {
  return "simulation:\n  end_time: " + endTime + "\n  time_step: " + timeStep + R"(
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
  gravity: [0, 0, -9.81]
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3 s}
particles:
)";
}

}  // namespace dpm::test
