#pragma once
// What a component's factory may read while the simulation is being built.
#include <filesystem>
#include <random>

#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "params/params.hpp"
#include "particles/species.hpp"

namespace dpm {

class BuildContext {
 public:
  BuildContext(const SpeciesTable& species, const Box& domain, double endTime, std::mt19937_64& rng,
               std::filesystem::path caseFolder)
      : species(species), domain(domain), endTime(endTime), rng(rng), caseFolder(std::move(caseFolder)) {}

  int speciesIndex(const Params& p, const std::string& key) const { return species.index(p.string(key)); }

  const SpeciesTable& species;
  const Box domain;
  const double endTime;
  std::mt19937_64& rng;
  const std::filesystem::path caseFolder;  // files named in the case (meshes) are relative to it
  Topology topology;  // set by the boundaries before anything is inserted
  std::size_t wallCount = 0;  // set once the walls are built (for components that name a wall by index)
  // The case's measurements (name, SI unit), set once they are built, for the measurement_series output.
  std::vector<std::pair<std::string, std::string>> measurementColumns;
};

}  // namespace dpm
