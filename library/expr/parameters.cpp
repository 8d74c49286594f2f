#include "expr/parameters.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include <muParser.h>

#include "core/units.hpp"
#include "params/node.hpp"

namespace dpm {

void Parameters::add(const std::string& name, double value) {
  names_.push_back(name);
  values_.push_back(value);
}

std::optional<std::size_t> Parameters::index(const std::string& name) const {
  const auto found = std::find(names_.begin(), names_.end(), name);
  if (found == names_.end()) return std::nullopt;
  return static_cast<std::size_t>(found - names_.begin());
}

std::string parameterNameProblem(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0])))
    return "a parameter's name is letters, digits and '_', starting with a letter, got '" + name + "'";
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      return "a parameter's name is letters, digits and '_', starting with a letter, got '" + name + "'";
  // The variables and constants of time functions and conditions, and muParser's built-in functions.
  static const std::array<const char*, 30> kTaken = {
      "t",    "step", "particles", "pi",   "e",    "sin",  "cos",   "tan",   "asin", "acos",
      "atan", "sinh", "cosh",      "tanh", "asinh", "acosh", "atanh", "log2", "log10", "log",
      "ln",   "exp",  "sqrt",      "sign", "rint", "abs",  "min",   "max",   "sum",  "avg"};
  // muParser's own list too, so that a function of another muParser version (atan2 in 2.3.3) is not missed.
  static const mu::Parser probe;
  const bool isFunction = probe.GetFunDef().count(name) > 0;
  const bool isVariable = std::find(kTaken.begin(), kTaken.end(), name) != kTaken.end();
  if (isFunction || isVariable)
    return "the name '" + name + "' is taken by expressions (t, step, particles, the constants pi and e, and "
             "muParser's functions)";
  return "";
}

std::shared_ptr<Parameters> readParameters(const Node& root) {
  auto parameters = std::make_shared<Parameters>();
  const Node* list = nullptr;
  for (const auto& entry : root.entries)
    if (entry.key == "parameters") list = &entry.value;
  if (!list || !list->isSequence()) return parameters;
  for (const auto& item : list->items) {
    if (!item.isMap()) continue;
    const Node *name = nullptr, *value = nullptr;
    for (const auto& entry : item.entries) {
      if (entry.key == "name" && entry.value.isScalar()) name = &entry.value;
      if (entry.key == "value" && entry.value.isScalar()) value = &entry.value;
    }
    if (!name || !value || !parameterNameProblem(name->scalar).empty() || parameters->index(name->scalar)) continue;
    const auto number = parseNumberWithUnit(value->scalar);
    if (!number || number->dimension) continue;  // parameters carry no unit: the expressions using them are in SI
    parameters->add(name->scalar, number->value);
  }
  return parameters;
}

}  // namespace dpm
