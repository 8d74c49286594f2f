#pragma once
// Checkpoints of a run: what to save (the simulation's state, every output's state, the case itself),
// where (<run folder>/checkpoints/checkpoint_<step>.dpmckpt, the newest `keep` kept), and how a restart
// takes them back. Layout and rules: docs/restart.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/trigger.hpp"
#include "io/checkpoint_file.hpp"

namespace dpm {

struct RunPlan;
struct LoadedCase;

// The case file a run started from, stored in every checkpoint.
struct CaseSource {
  std::string path;    // absolute
  std::string format;  // "yaml" or "xml"
  std::string text;
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied to the text's tree in order
  static CaseSource read(const std::string& path);  // throws RunError if the file cannot be read
};

struct CheckpointPolicy {
  bool enabled = true;
  std::optional<Trigger> trigger;  // in simulated time or steps; none = only wall clock, signals and end
  double wallSeconds = 1800;
  int keep = 2;
  bool atEnd = true;
};

std::filesystem::path checkpointFolder(const std::filesystem::path& runFolder);
std::filesystem::path checkpointFileFor(const std::filesystem::path& runFolder, long step);
// Checkpoint files of a run folder, newest (highest step) first.
std::vector<std::filesystem::path> listCheckpoints(const std::filesystem::path& runFolder);
// The run folder a checkpoint file belongs to (the folder above checkpoints/).
std::filesystem::path runFolderOf(const std::filesystem::path& checkpointFile);

CheckpointContents captureCheckpoint(const RunPlan& plan, const CaseSource& source, const std::string& runRecord);
// Writes a checkpoint of the plan's current state, then deletes `supersedes` (if given) and all but the
// newest `keep`. Returns its path.
std::filesystem::path writeCheckpoint(const RunPlan& plan, const CaseSource& source, const std::string& runRecord,
                                      const std::filesystem::path& runFolder, int keep,
                                      const std::filesystem::path& supersedes = {});

// Throws CaseError if `now` differs from the case stored in the checkpoint in anything but what a restart
// may change (simulation.end_time, outputs, stages, checkpoint); the error names every differing key.
void checkRestartCompatible(const LoadedCase& now, const CheckpointContents& checkpoint);

// Takes the checkpoint's state into a plan built from a compatible case; outputs of the same type at the
// same position resume their files in `runFolder`, others start new files. Throws FormatError or RunError.
void restoreCheckpoint(RunPlan& plan, const CheckpointContents& checkpoint, const std::filesystem::path& runFolder,
                       std::vector<std::string>& notes);

}  // namespace dpm
