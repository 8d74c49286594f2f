#pragma once
// Where a value came from in a case file, so that every message can point at it.
#include <string>

namespace dpm {

struct SourceLocation {
  std::string file;  // path as the user gave it
  int line = 0;      // 1-based; 0 means "unknown"
  int column = 0;    // 1-based

  std::string str() const;  // "file:line:col" (or just "file" when line is unknown)
};

}  // namespace dpm
