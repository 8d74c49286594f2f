#pragma once
// The case's named parameters (`parameters: [{name: v0, value: 0.1}]`): numbers every expression of the case may
// use by name (wall motions, rates, controller targets, event conditions). Each lives at one address for the whole
// run and the parsers read it there (muParser DefineVar), so that an event's set_parameter changes what every
// expression evaluates from then on. One table per loaded case; the simulation keeps it and checkpoints the values.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dpm {

class Node;
}  // namespace dpm
namespace mu {
class Parser;
}  // namespace mu
namespace dpm {

class Parameters {
 public:
  // Appends one; the caller has checked the name (expressionNameProblem) and that it is not taken.
  void add(const std::string& name, double value);
  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  std::optional<std::size_t> index(const std::string& name) const;
  double value(std::size_t k) const { return values_.at(k); }
  void set(std::size_t k, double value) { values_.at(k) = value; }
  double* address(std::size_t k) { return &values_.at(k); }  // stable: a deque never moves what it holds
  void defineIn(mu::Parser& parser);  // every parameter a variable of the parser, read where it lives

 private:
  std::vector<std::string> names_;
  std::deque<double> values_;
};

// Whether `name` may be a variable of the case's expressions (a parameter, a measurement): empty when it is an
// identifier that no expression has yet (t, step, particles, pi, e, muParser's functions), else why not, for
// `what` ("a parameter", "a measurement").
std::string expressionNameProblem(const std::string& name, const std::string& what);

// The parameters a case tree declares, read before the tree is validated (so that its expressions can be parsed
// with them); the items that are not a valid name and a number are left out here and reported by the validation
// and the build (checkParameters).
std::shared_ptr<Parameters> readParameters(const Node& root);

}  // namespace dpm
