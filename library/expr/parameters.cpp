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

void Parameters::defineIn(mu::Parser& parser) {
  for (std::size_t k = 0; k < size(); ++k) parser.DefineVar(names_[k], address(k));
}

std::string expressionNameProblem(const std::string& name, const std::string& what) {
  auto letterDigitOrUnderscore = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0])) ||
      !std::all_of(name.begin(), name.end(), letterDigitOrUnderscore))
    return what + std::string("'s name is letters, digits and '_', starting with a letter (expressions use it as ") +
           "a variable), got '" + name + "'";
  // The variables and constants of time functions and conditions, and muParser's own functions (asked of
  // muParser, so that those of the installed version, atan2 in 2.3.3, are all there).
  static const std::array<const char*, 5> kVariables = {"t", "step", "particles", "pi", "e"};
  static const mu::Parser probe;
  if (probe.GetFunDef().count(name) > 0 || std::find(kVariables.begin(), kVariables.end(), name) != kVariables.end())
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
    if (!name || !value || !expressionNameProblem(name->scalar, "a parameter").empty() || parameters->index(name->scalar)) continue;
    const auto number = parseNumberWithUnit(value->scalar);
    if (!number || number->dimension) continue;  // parameters carry no unit: the expressions using them are in SI
    parameters->add(name->scalar, number->value);
  }
  return parameters;
}

}  // namespace dpm
