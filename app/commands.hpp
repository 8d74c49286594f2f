#pragma once
// The dpmapp subcommands. Each returns the process exit code.
#include <string>
#include <vector>

namespace dpm::app {

// Exit codes, documented in the README.
inline constexpr int kOk = 0;
inline constexpr int kRunFailed = 1;
inline constexpr int kInvalidCase = 2;
inline constexpr int kUsage = 64;

struct RunArguments {
  std::string casePath;
  std::string outputFolder;  // empty: ./<name>_output
  bool overwrite = false;
  long maxSteps = -1;
  bool forceProgress = false;
};

int runCommand(const RunArguments& args);
int checkCommand(const std::vector<std::string>& cases);
int schemaCommand();
int listCommand();
int docCommand(const std::string& kind, const std::string& type, bool markdown);
int convertCommand(const std::string& casePath);

}  // namespace dpm::app
