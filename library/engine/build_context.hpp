#pragma once
// What a component's factory may read while the simulation is being built.
#include <filesystem>
#include <random>

#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "params/params.hpp"
#include "particles/species.hpp"

namespace dpm {

class BuildContext {
 public:
  BuildContext(const SpeciesTable& species, const Box& domain, double endTime, std::mt19937_64& rng,
               std::filesystem::path caseFolder)
      : species(species), domain(domain), endTime(endTime), rng(rng), caseFolder(std::move(caseFolder)) {}

  int speciesIndex(const Params& p, const std::string& key) const { return species.index(p.string(key)); }
  // The wall a component names by its index in 'walls' (key `key`, declared by declareWallIndex); throws
  // CaseError when the case has no such wall. Valid once the walls are built (wallCount).
  std::size_t wallIndex(const Params& p, const std::string& key = "wall") const;

  const SpeciesTable& species;
  const Box domain;
  const double endTime;
  std::mt19937_64& rng;
  const std::filesystem::path caseFolder;  // files named in the case (meshes) are relative to it
  Topology topology;  // set by the boundaries before anything is inserted
  std::size_t wallCount = 0;  // set once the walls are built (for components that name a wall by index)
  // The case's measurements (name, SI unit), set once they are built, for the measurement_series output.
  std::vector<std::pair<std::string, std::string>> measurementColumns;
  // What measurements ask of the engine: the contacts' energy audit (elastic_energy), the contacts recorded in
  // every force computation (stress).
  bool energyAudit = false;
  bool recordContacts = false;
  // The types of the case's 'motions', in order, for the components that name a motion by index (an actuator).
  std::vector<std::string> motionTypes;
};

inline std::size_t BuildContext::wallIndex(const Params& p, const std::string& key) const {
  const auto wall = static_cast<std::size_t>(p.integer(key));
  if (wall >= wallCount)
    throw CaseError(p.whereOf(key), "there is no wall " + std::to_string(wall) + ": the case has " +
                                        std::to_string(wallCount) + " walls (indices from 0)");
  return wall;
}

}  // namespace dpm
