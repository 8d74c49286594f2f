#pragma once
// What a run folder records of its case before the first step (app/run_commands.cpp): the case as given,
// case.yaml or case.xml, and the effective case with every default, run.yaml. Outputs that carry the case
// into their own files (the 'hdf5' output) read it from there, so that they copy exactly what the folder holds.
#include <filesystem>
#include <optional>
#include <string>

namespace dpm {

struct CaseRecord {
  std::string text;       // the case file as given, byte for byte
  std::string format;     // "yaml" or "xml"
  std::string path;       // the case file it was read from, as run.yaml names it ("" if it does not)
  std::string effective;  // run.yaml
};

// The record of `runFolder`, or nothing when the folder has no run.yaml or no case.yaml/case.xml (a run
// driven through the library, not the dpmapp executable). Throws RunError if a file exists but cannot be read.
std::optional<CaseRecord> readCaseRecord(const std::filesystem::path& runFolder);

}  // namespace dpm
