#include "params/schema_defaults.hpp"

#include <regex>
#include <vector>

#include "core/text.hpp"
#include "core/units.hpp"

namespace dpm {
namespace {

using nlohmann::json;

// A number without a unit becomes a JSON number; anything else ("1800 s", an expression) stays text.
json scalar(const std::string& text) {
  static const std::regex integer(R"(^[-+]?\d+$)");
  const std::string t = trim(text);
  if (std::regex_match(t, integer)) return std::stoll(t);
  const auto parsed = parseNumberWithUnit(t);
  if (parsed && !parsed->dimension) return parsed->value;
  return t;
}

// "0 0 0", "1, 2, 3" or "1 2 3 mm" (a trailing unit for every component), as the validator splits them.
std::vector<std::string> parts(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == ',' || text[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < text.size() && text[i] != ' ' && text[i] != ',' && text[i] != '\t') ++i;
    if (i > begin) out.push_back(text.substr(begin, i - begin));
  }
  return out;
}

json list(const std::string& text, std::optional<std::size_t> size) {
  auto items = parts(text);
  if (size && items.size() == *size + 1 && !parseNumberWithUnit(items.back())) {
    for (std::size_t i = 0; i < *size; ++i) items[i] += " " + items.back();
    items.pop_back();
  }
  if (size && items.size() != *size) return text;  // the schema's one-string form takes it as written
  json a = json::array();
  for (const auto& item : items) a.push_back(scalar(item));
  return a;
}

}  // namespace

std::optional<json> defaultJson(const ParamSpec& p) {
  if (!p.defaultText) return std::nullopt;
  const std::string& text = *p.defaultText;
  switch (p.type) {
    case ParamType::Real:
    case ParamType::Integer:
    case ParamType::RealFunction: return scalar(text);
    case ParamType::Bool: {
      const std::string t = trim(text);
      if (t == "true" || t == "yes" || t == "on") return true;
      if (t == "false" || t == "no" || t == "off") return false;
      return text;
    }
    case ParamType::Vector3:
    case ParamType::VectorFunction: return list(text, 3);
    case ParamType::RealList: return list(text, std::nullopt);
    case ParamType::ChoiceList:
    case ParamType::ReferenceList: {
      json a = json::array();
      for (const auto& item : parts(text)) a.push_back(item);
      return a;
    }
    case ParamType::String:
    case ParamType::Choice:
    case ParamType::Name:
    case ParamType::Reference: return text;
    case ParamType::VectorList:
    case ParamType::Section:
    case ParamType::SectionList:
    case ParamType::Component:
    case ParamType::ComponentList: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace dpm
