#pragma once
// The dpmapp subcommands. Each returns the process exit code.
#include <string>
#include <vector>

#include "engine/resource_guard.hpp"

namespace dpm {
class CaseError;
}

namespace dpm::app {

struct CgArguments {
  std::string casePath;
  std::string fromFolder;    // the run whose snapshots are coarse-grained
  std::string snapshots;     // its hdf5 file (default: the case's first hdf5 output in fromFolder)
  std::string outputFolder;  // default: <fromFolder>/cg_from_snapshots
  bool overwrite = false;
};

// Exit codes, documented in the README.
inline constexpr int kOk = 0;
inline constexpr int kRunFailed = 1;
inline constexpr int kInvalidCase = 2;
inline constexpr int kUsage = 64;

// What `run` and `resume` share: how long this session goes on, what it reports, what it may use.
struct SessionOptions {
  long maxSteps = -1;               // --steps
  bool forceProgress = false;       // --progress: the live line even when stderr is not a terminal
  double progressLogSeconds = 60;   // --progress-every: a progress line on stdout when it is not a terminal
  BuildLimits limits;               // --max-memory
};

struct RunArguments {
  std::string casePath;
  std::string outputFolder;  // empty: ./<name>_output
  bool overwrite = false;
  std::string restartFrom;   // a checkpoint file: continue from it (the case may change only safe keys)
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied to the case in order
  SessionOptions session;
};

// Prints every diagnostic as file:line:col: error: ...; returns kInvalidCase.
int reportCaseError(const CaseError& e);

int runCommand(const RunArguments& args);
// Runs the case's cg stages on an earlier run's hdf5 snapshots.
int cgCommand(const CgArguments& args);
// Continues the run in `folder` from its newest readable checkpoint, with the case stored in it.
int resumeCommand(const std::string& folder, const SessionOptions& session);
// Prints what a checkpoint holds (JSON), including a digest of the simulation state.
int inspectCommand(const std::string& checkpoint);
int checkCommand(const std::vector<std::string>& cases, const std::vector<std::string>& overrides,
                 const BuildLimits& limits);
int schemaCommand();
int listCommand();
int docCommand(const std::string& kind, const std::string& type, bool markdown);
int convertCommand(const std::string& casePath);

}  // namespace dpm::app
