#pragma once
// Snapshots of an earlier run's 'hdf5' output (docs/output-layout.md) as coarse-graining reads them: the same
// arrays, in the same order, as the running simulation gives (cg_snapshot.hpp).
#include <filesystem>
#include <vector>

#include "cg/cg_snapshot.hpp"
#include "io/hdf5_file.hpp"

namespace dpm {

class CgSnapshotReader {
 public:
  explicit CgSnapshotReader(const std::filesystem::path& path);  // RunError unless a dpmapp snapshot file
  const std::filesystem::path& path() const { return file_.path(); }
  const std::vector<double>& times() const { return times_; }
  bool hasContacts(std::uint64_t k) const;
  CgSnapshot read(std::uint64_t k, bool withContacts) const;

 private:
  Hdf5File file_;
  std::vector<double> times_;
};

}  // namespace dpm
