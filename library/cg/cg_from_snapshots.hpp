#pragma once
// `dpmapp cg case --from RUN`: the case's coarse-graining stages run on the snapshots of an earlier run's
// hdf5 output instead of during a run. Every snapshot within a stage's [start, end] is one sample (the stage's
// interval is the simulation's sampling, not the file's); the frames are the same as in-line on the same samples.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/build_run.hpp"

namespace dpm {

struct CgFromSnapshotsReport {
  // Per stage: what it took and where the time went (the sums, reading the snapshots, writing the frames).
  struct Stage {
    std::string file;
    std::uint64_t samples = 0, frames = 0;
    double sumSeconds = 0, readSeconds = 0, writeSeconds = 0;
  };
  std::vector<std::filesystem::path> files;
  std::size_t stages = 0, snapshots = 0;
  std::vector<Stage> perStage;
};

// Throws RunError (a snapshot without contacts for a field that needs them, a file that is not a snapshot file)
// and CaseError (no cg stage in the case).
CgFromSnapshotsReport runCgOnSnapshots(RunPlan& plan, const std::filesystem::path& snapshotFile,
                                       const std::filesystem::path& folder);

}  // namespace dpm
