#pragma once
// An event's condition: a muParser expression over t (s), step, particles (free particles now) and every named
// measurement, e.g. "kinetic_energy < 1e-6 && t > 0.2", and the case's named parameters (read where they live, so
// that set_parameter changes the condition too). Nonzero is true.
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dpm {

class Parameters;

class Condition {
 public:
  // Compiles `text` with these variable names; nullopt and a message (naming the unknown variable and the
  // known ones) when it does not parse.
  static std::shared_ptr<Condition> compile(const std::string& text, const std::vector<std::string>& names,
                                            const std::shared_ptr<Parameters>& parameters, std::string& error);
  // `values` in the order of the names given to compile().
  bool holds(const std::vector<double>& values) const;
  const std::string& text() const { return text_; }
  ~Condition();

 private:
  Condition();
  struct Parser;
  std::unique_ptr<Parser> parser_;
  std::string text_;
};

}  // namespace dpm
