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

// A file of another run that this one starts from (insertion from_file on an hdf5 output), recorded in the run
// folder (run.yaml's header, summary.json 'started_from') so that a chain of runs can be traced back.
struct SceneSource {
  std::filesystem::path file;  // absolute
  std::uint64_t snapshot = 0;  // the snapshot taken (0-based) and how many the file has
  std::uint64_t snapshots = 0;
  double snapshotTime = 0;     // s, of the snapshot taken
  double finalTime = 0;        // s, of the file's last snapshot: where the source run ended (or stopped)
  std::string checksum;        // io/file_checksum.hpp
  std::size_t particles = 0;   // taken from it
};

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
  // The files of other runs the insertions started from, filled in as they are built.
  std::vector<SceneSource> sources;
};

inline std::size_t BuildContext::wallIndex(const Params& p, const std::string& key) const {
  const auto wall = static_cast<std::size_t>(p.integer(key));
  if (wall >= wallCount)
    throw CaseError(p.whereOf(key), "there is no wall " + std::to_string(wall) + ": the case has " +
                                        std::to_string(wallCount) + " walls (indices from 0)");
  return wall;
}

}  // namespace dpm
