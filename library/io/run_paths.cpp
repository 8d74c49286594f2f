#include "io/run_paths.hpp"

#include <fnmatch.h>

namespace dpm {
namespace {

// Two names (either may hold '*') name a common file.
bool clash(const std::string& a, const std::string& b) {
  return a == b || ::fnmatch(a.c_str(), b.c_str(), 0) == 0 || ::fnmatch(b.c_str(), a.c_str(), 0) == 0;
}

}  // namespace

bool isPlainFileName(const std::string& name) {
  if (name.empty() || name.size() > 255 || name.front() == '.' || name.find("..") != std::string::npos) return false;
  for (const char c : name)
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

const std::vector<std::string>& reservedRunFolderNames() {
  static const std::vector<std::string> names = {"case.yaml", "case.xml", "run.yaml", "summary.json", "checkpoints",
                                                         "case_history"};
  return names;
}

void checkDistinctFiles(const std::vector<FilesOfComponent>& components, Diagnostics& errors) {
  for (std::size_t k = 0; k < components.size(); ++k) {
    bool reported = false;
    for (const auto& file : components[k].files) {
      for (const auto& reserved : reservedRunFolderNames())
        if (!reported && clash(file, reserved)) {
          errors.error(components[k].where, components[k].what + " would write '" + file +
                                                "', which the run folder keeps for itself; choose another file name");
          reported = true;
        }
      for (std::size_t j = 0; j < k && !reported; ++j)
        for (const auto& other : components[j].files)
          if (clash(file, other)) {
            errors.error(components[k].where, components[k].what + " would write '" + file + "', as " +
                                                  components[j].what + " at line " +
                                                  std::to_string(components[j].where.line) +
                                                  " does; " +
                                                  (components[k].named ? "give one of them another 'file'"
                                                                       : "merge them: one such output per case, its keys "
                                                                         "choose what it writes"));
            reported = true;
            break;
          }
    }
  }
}

}  // namespace dpm
