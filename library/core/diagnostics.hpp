#pragma once
// Collected errors about a case file. Validation gathers all of them before anything runs,
// so that the user fixes a file in one pass instead of one error per attempt.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/location.hpp"

namespace dpm {

struct Diagnostic {
  SourceLocation where;
  std::string message;
  std::string str() const { return where.str() + ": " + message; }
};

class Diagnostics {
 public:
  void error(const SourceLocation& where, std::string message) {
    items_.push_back({where, std::move(message)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string str() const;  // one line per diagnostic

 private:
  std::vector<Diagnostic> items_;
};

// Thrown when a case cannot be used; carries every diagnostic found so far.
class CaseError : public std::runtime_error {
 public:
  explicit CaseError(Diagnostics diagnostics)
      : std::runtime_error(diagnostics.str()), diagnostics_(std::move(diagnostics)) {}
  CaseError(const SourceLocation& where, std::string message)
      : CaseError(single(where, std::move(message))) {}
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  static Diagnostics single(const SourceLocation& where, std::string message) {
    Diagnostics d;
    d.error(where, std::move(message));
    return d;
  }
  Diagnostics diagnostics_;
};

// Thrown when a valid case fails while running (NaN, lost particles, I/O failure).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dpm
