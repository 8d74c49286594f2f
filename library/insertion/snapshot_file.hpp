#pragma once
// Reading a snapshot back from a dpmapp 'hdf5' output (layout: docs/output-layout.md), for the from_file
// insertion: the particles' state exactly as written (the datasets are doubles, read without conversion), so
// that a run started from it continues from the same numbers. Every failure is a RunError naming the file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "io/hdf5_file.hpp"

namespace dpm {

struct SnapshotParticles {
  std::vector<Vec3> position, velocity, angularVelocity;
  std::vector<double> radius;
  std::vector<std::int32_t> species;  // index into RunSnapshotFile::speciesNames()
  std::vector<char> held;             // held by a motion in the source run (its 'motion' column is >= 0)
};

class RunSnapshotFile {
 public:
  // Throws RunError when the file cannot be opened or is not a dpmapp snapshot file.
  explicit RunSnapshotFile(const std::filesystem::path& path);
  const std::vector<double>& times() const { return times_; }  // of the complete snapshots, in order
  const std::vector<std::string>& speciesNames() const { return species_; }  // the source case's, by index
  SnapshotParticles read(std::uint64_t snapshot) const;
  // For readers of the other datasets of a snapshot (coarse-graining: masses, ids, contacts).
  const Hdf5File& file() const { return file_; }
  H5Handle snapshotGroup(std::uint64_t snapshot) const;

 private:
  Hdf5File file_;
  std::vector<double> times_;
  std::vector<std::string> species_;
};

}  // namespace dpm
