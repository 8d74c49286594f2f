#pragma once
// Reading and validating a case file: the first two steps of every command.
#include <memory>
#include <string>
#include <vector>

#include "params/node.hpp"
#include "params/params.hpp"

namespace dpm {

class Parameters;

struct LoadedCase {
  std::string path;
  Node tree;
  Params params;
  // The case's named parameters, which its expressions read where this table keeps them: a case built twice
  // from one LoadedCase would share them (load it again for a second, independent run).
  std::shared_ptr<Parameters> parameters;
};

// Throws CaseError with every problem found (syntax, unknown keys, types, ranges, units, references...).
// `overrides` (--set KEY=VALUE, case/case_overrides.hpp) change the tree before it is validated.
LoadedCase loadCase(const std::string& path, const std::vector<std::string>& overrides = {});

// The same for a case already in memory (the fuzzer's entry point); `displayName` is the file name that
// messages show and that LoadedCase::path holds. loadCase reads the file and does exactly this.
LoadedCase loadCaseText(const std::string& text, const std::string& displayName, CaseFormat format,
                        const std::vector<std::string>& overrides = {});

}  // namespace dpm
