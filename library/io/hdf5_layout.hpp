#pragma once
// The names of dpmapp's HDF5 snapshot layout that its writer (hdf5_output.cpp) and its reader (insertion
// from_file, insertion/snapshot_file.cpp) share; docs/output-layout.md describes the whole layout.
#include <cstdint>
#include <cstdio>
#include <string>

namespace dpm {

// The root attribute 'format' of a dpmapp snapshot file.
inline constexpr const char* kSnapshotFormatName = "dpmapp-snapshots";

// Snapshot and species groups are named by their number, six digits: 000000, 000001, ...
inline std::string snapshotGroupName(std::uint64_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(k));
  return name;
}

}  // namespace dpm
