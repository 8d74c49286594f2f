#pragma once
// One rule for every name a case gives to something dpmapp writes: the run's name (its folder is
// <name>_output in the working folder), the files of outputs and stages. Each is a plain file name, so that
// nothing is written outside the run folder, and no two components write the same file.
#include <string>
#include <vector>

#include "core/diagnostics.hpp"

namespace dpm {

// A single path component: not empty, no '/' or '\', no "..", not hidden (temporaries start with '.'), no
// control characters, at most 255 bytes.
bool isPlainFileName(const std::string& name);

// The files of one output or stage, as names in the run folder; '*' stands for a snapshot number.
struct FilesOfComponent {
  SourceLocation where;
  std::string what;  // "outputs[1] ('vtk')": 0-based, as the case path
  std::vector<std::string> files;
  bool named = true;  // whether its files are named by a 'file' key (else they are fixed, like the vtk series)
};

// Names every run folder holds besides the outputs' own (the case, the effective case, the summary, checkpoints).
const std::vector<std::string>& reservedRunFolderNames();

// An error at the later of two components writing the same file, or at one using a reserved name.
void checkDistinctFiles(const std::vector<FilesOfComponent>& components, Diagnostics& errors);

}  // namespace dpm
