#pragma once
// What a component's factory may read while the simulation is being built.
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "boundaries/boundary.hpp"
#include "core/box.hpp"
#include "core/diagnostics.hpp"
#include "params/params.hpp"
#include "particles/species.hpp"

namespace dpm {

class Parameters;
class Wall;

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
  // The same for a boundary (key 'boundary', in 'boundaries') and an insertion (key 'insertion', in 'particles')
  // that an event switches: their index among the ones that act during the run. Throws CaseError naming the
  // component when there is none, or when it does not act during the run (a periodic boundary, a lattice).
  std::size_t runBoundaryIndex(const Params& p) const;
  std::size_t runInserterIndex(const Params& p) const;
  std::size_t outputIndex(const Params& p) const;  // key 'output', in 'outputs'

  const SpeciesTable& species;
  const Box domain;
  const double endTime;
  std::mt19937_64& rng;
  const std::filesystem::path caseFolder;  // files named in the case (meshes) are relative to it
  Topology topology;  // set by the boundaries before anything is inserted
  std::size_t wallCount = 0;  // set once the walls are built (for components that name a wall by index)
  // The walls as built, with their case types (for the region inside_wall); set once the walls are built.
  const std::vector<std::unique_ptr<Wall>>* walls = nullptr;
  std::vector<std::string> wallTypes;
  // Per item of 'boundaries' and 'particles': its index among those that act during the run, or -1; their types.
  std::vector<long> runBoundaryOf, runInserterOf;
  std::vector<std::string> boundaryTypes, insertionTypes;
  std::size_t outputCount = 0;  // items in 'outputs'
  // The case's named parameters (expr/parameters.hpp); never null once the case is loaded.
  std::shared_ptr<Parameters> parameters;
  // The case's measurements (name, SI unit), set once they are built, for the measurement_series output.
  std::vector<std::pair<std::string, std::string>> measurementColumns;
  // The files of other runs the insertions started from, filled in as they are built.
  std::vector<SceneSource> sources;
  // What measurements ask of the engine: the contacts' energy audit (elastic_energy), the contacts recorded in
  // every force computation (stress).
  bool energyAudit = false;
  bool recordContacts = false;
  // The memory a component may allocate for itself (--max-memory, or the machine's; 0 if unknown).
  double memoryBudgetBytes = 0;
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

namespace detail {
inline std::size_t runIndex(const Params& p, const std::string& key, const char* list, const std::vector<long>& of,
                            const std::vector<std::string>& types, const char* why) {
  const auto k = static_cast<std::size_t>(p.integer(key));
  if (k >= of.size())
    throw CaseError(p.whereOf(key), "there is no " + key + " " + std::to_string(k) + ": the case has " +
                                        std::to_string(of.size()) + " in '" + list + "' (indices from 0)");
  if (of[k] < 0)
    throw CaseError(p.whereOf(key), std::string(list) + "[" + std::to_string(k) + "] ('" + types[k] + "') " + why);
  return static_cast<std::size_t>(of[k]);
}
}  // namespace detail

inline std::size_t BuildContext::runBoundaryIndex(const Params& p) const {
  return detail::runIndex(p, "boundary", "boundaries", runBoundaryOf, boundaryTypes,
                          "cannot be switched: a periodic axis stays periodic for the whole run (its particles near "
                          "a face touch the images of those near the opposite face, and a face that closed at once "
                          "would cut those contacts and leave particles outside the domain)");
}

inline std::size_t BuildContext::runInserterIndex(const Params& p) const {
  return detail::runIndex(p, "insertion", "particles", runInserterOf, insertionTypes,
                          "inserts before the first step only: there is nothing to switch during the run (a rate "
                          "insertion, rate_box, can be)");
}

inline std::size_t BuildContext::outputIndex(const Params& p) const {
  const auto k = static_cast<std::size_t>(p.integer("output"));
  if (k >= outputCount)
    throw CaseError(p.whereOf("output"), "there is no output " + std::to_string(k) + ": the case has " +
                                             std::to_string(outputCount) + " in 'outputs' (indices from 0)");
  return k;
}

}  // namespace dpm
