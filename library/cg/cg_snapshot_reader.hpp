#pragma once
// Snapshots of an earlier run's 'hdf5' output (docs/output-layout.md) as coarse-graining reads them: the same
// arrays, in the same order, as the running simulation gives (cg_snapshot.hpp). The particles come through the
// reader that insertion from_file uses; masses, ids and contacts are read here.
#include <filesystem>
#include <string>
#include <vector>

#include "cg/cg_snapshot.hpp"
#include "insertion/snapshot_file.hpp"

namespace dpm {

class CgSnapshotReader {
 public:
  // RunError unless a dpmapp snapshot file of a case with these species (by index: the snapshots' species
  // indices are the case's).
  CgSnapshotReader(const std::filesystem::path& path, const std::vector<std::string>& caseSpecies);
  const std::vector<double>& times() const { return file_.times(); }
  bool hasContacts(std::uint64_t k) const;
  CgSnapshot read(std::uint64_t k, bool withContacts) const;

 private:
  RunSnapshotFile file_;
  std::filesystem::path path_;
};

}  // namespace dpm
