#include "io/case_record.hpp"

#include <fstream>
#include <sstream>

#include "core/diagnostics.hpp"
#include "params/effective_case.hpp"

namespace dpm {
namespace {

std::string readWhole(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in.is_open()) throw RunError("cannot read '" + file.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::optional<CaseRecord> readCaseRecord(const std::filesystem::path& runFolder) {
  const auto effective = runFolder / "run.yaml";
  if (!std::filesystem::exists(effective)) return std::nullopt;
  // A fresh run folder holds one of the two. Both are there only after a restart from a case in the other
  // format (app/run_commands.cpp keeps each format's first case): then this takes the YAML one.
  for (const char* format : {"yaml", "xml"}) {
    const auto given = runFolder / (std::string("case.") + format);
    if (!std::filesystem::exists(given)) continue;
    CaseRecord record{readWhole(given), format, "", readWhole(effective)};
    record.path = caseFileNamedIn(record.effective);
    return record;
  }
  return std::nullopt;
}

}  // namespace dpm
