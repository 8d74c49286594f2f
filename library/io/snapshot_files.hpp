#pragma once
// Numbered snapshot files ("particles_000012.vtu") in a run folder, and what a restart does with them.
#include <filesystem>
#include <string>
#include <vector>

#include "io/pvd_series.hpp"

namespace dpm {

// "<prefix>_<number, 6 digits or more>.<extension>"
std::string snapshotFileName(const std::string& prefix, std::size_t number, const std::string& extension);

// A restart continues numbering at `first`: files of this series numbered `first` or above were written
// after the checkpoint by the run that stopped, and temporaries of a killed write (of a snapshot or of the
// .pvd) are debris; all go, so the folder holds exactly what the series lists. Returns how many went.
std::size_t removeSnapshotsFrom(const std::filesystem::path& folder, const std::string& prefix,
                                const std::string& extension, std::size_t first);

// RunError naming the first file of the series that is not in its folder (a restart would otherwise
// list snapshots that are gone).
void requireSeriesFiles(const std::filesystem::path& series, const std::vector<PvdSeries::Entry>& entries);

}  // namespace dpm
