#pragma once
// Reading and validating a case file: the first two steps of every command.
#include <string>

#include "params/node.hpp"
#include "params/params.hpp"

namespace dpm {

struct LoadedCase {
  std::string path;
  Node tree;
  Params params;
};

// Throws CaseError with every problem found (syntax, unknown keys, types, ranges, units, references...).
LoadedCase loadCase(const std::string& path);

// The same for a case already in memory (the fuzzer's entry point); `displayName` is the file name that
// messages show and that LoadedCase::path holds. loadCase reads the file and does exactly this.
LoadedCase loadCaseText(const std::string& text, const std::string& displayName, CaseFormat format);

}  // namespace dpm
