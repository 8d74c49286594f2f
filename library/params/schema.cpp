#include "params/schema.hpp"

#include <regex>

namespace dpm {
namespace {

using nlohmann::json;

// A number followed by a unit, e.g. "2 mm", "2500 kg/m^3", "30 rpm".
const char* kNumberWithUnit = R"(^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*[^\s\d].*$)";

std::string describe(const ParamSpec& p) {
  std::string d = p.doc;
  if (p.dimension != Dimension::none()) d += " [" + p.dimension.siUnit() + "]";
  if (p.defaultText) d += " (default: " + *p.defaultText + ")";
  return d;
}

json numberSchema(const ParamSpec& p) {
  json n = {{"type", "number"}};
  if (p.range.min) n[p.range.minOpen ? "exclusiveMinimum" : "minimum"] = *p.range.min;
  if (p.range.max) n[p.range.maxOpen ? "exclusiveMaximum" : "maximum"] = *p.range.max;
  if (p.dimension == Dimension::none()) return n;
  return {{"anyOf", {n, {{"type", "string"}, {"pattern", kNumberWithUnit}}}}};
}

json vectorSchema(const json& component) {
  return {{"anyOf",
           {{{"type", "array"}, {"items", component}, {"minItems", 3}, {"maxItems", 3}}, {{"type", "string"}}}}};
}

json specSchema(const Spec& spec, bool isComponent);

json valueSchema(const ParamSpec& p) {
  json s;
  switch (p.type) {
    case ParamType::Real: s = numberSchema(p); break;
    case ParamType::Integer:
      s = {{"type", "integer"}};
      if (p.range.min) s["minimum"] = *p.range.min;
      if (p.range.max) s["maximum"] = *p.range.max;
      break;
    case ParamType::Bool: s = {{"type", "boolean"}}; break;
    case ParamType::String:
    case ParamType::Name:
    case ParamType::Reference: s = {{"type", "string"}}; break;
    case ParamType::Choice: s = {{"enum", p.choices}}; break;
    case ParamType::Vector3: {
      ParamSpec component;
      component.dimension = p.dimension;
      s = vectorSchema(numberSchema(component));
      break;
    }
    case ParamType::RealList: {
      ParamSpec item;
      item.dimension = p.dimension;
      item.range = p.range;
      s = {{"anyOf", {{{"type", "array"}, {"items", numberSchema(item)}, {"minItems", 1}}, {{"type", "string"}}}}};
      break;
    }
    case ParamType::VectorList: {
      ParamSpec component;
      component.dimension = p.dimension;
      s = {{"type", "array"}, {"items", vectorSchema(numberSchema(component))}, {"minItems", 1}};
      break;
    }
    case ParamType::RealFunction: s = {{"type", {"number", "string"}}}; break;
    case ParamType::VectorFunction: s = vectorSchema({{"type", {"number", "string"}}}); break;
    case ParamType::ReferenceList: {
      json a = {{"type", "array"}, {"items", {{"type", "string"}}}};
      a["minItems"] = 1;
      if (p.exactCount) a["minItems"] = a["maxItems"] = *p.exactCount;
      s = {{"anyOf", {a, {{"type", "string"}, {"minLength", 1}}}}};
      break;
    }
    case ParamType::Section: s = specSchema(*p.section, false); break;
    case ParamType::SectionList:
      s = {{"type", {"array", "null"}}, {"items", specSchema(*p.section, false)}};
      break;
    case ParamType::Component:
      s = {{"$ref", "#/$defs/" + p.kind}};
      if (!p.shorthandType.empty()) s = {{"anyOf", {{{"type", {"number", "string"}}}, s}}};
      break;
    case ParamType::ComponentList:
      s = {{"type", {"array", "null"}}, {"items", {{"$ref", "#/$defs/" + p.kind}}}};
      break;
  }
  s["description"] = describe(p);
  return s;
}

json specSchema(const Spec& spec, bool isComponent) {
  json properties = json::object();
  json required = json::array();
  if (isComponent) {
    properties["type"] = {{"const", spec.name()}};
    required.push_back("type");
  }
  for (const auto& p : spec.params()) {
    properties[p.name] = valueSchema(p);
    if (p.required && !p.defaultText && p.type != ParamType::SectionList && p.type != ParamType::ComponentList)
      required.push_back(p.name);
  }
  json s = {{"type", "object"},
            {"description", spec.doc()},
            {"properties", properties},
            {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  return s;
}

}  // namespace

json caseSchema(const Spec& rootSpec, const Catalog& catalog) {
  json defs = json::object();
  for (const auto& [kindName, kind] : catalog.kinds()) {
    json choices = json::array();
    for (const auto& [typeName, spec] : kind.types) {
      defs[kindName + "." + typeName] = specSchema(spec, true);
      choices.push_back({{"$ref", "#/$defs/" + kindName + "." + typeName}});
    }
    // An empty kind (nothing registered yet) accepts nothing, as the application does.
    defs[kindName] = choices.empty() ? json{{"not", json::object()}, {"description", kind.doc}}
                                     : json{{"oneOf", choices}, {"description", kind.doc}};
  }
  json schema = specSchema(rootSpec, false);
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["$id"] = "https://dpmapp.example/schema/case.schema.json";
  schema["title"] = "dpmapp case file";
  schema["$defs"] = defs;
  return schema;
}

json treeToJson(const Node& node) {
  static const std::regex integer(R"(^[-+]?\d+$)");
  static const std::regex real(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");
  switch (node.kind) {
    case Node::Kind::Null: return nullptr;
    case Node::Kind::Scalar:
      if (node.quoted) return node.scalar;
      if (std::regex_match(node.scalar, integer)) return std::stoll(node.scalar);
      if (std::regex_match(node.scalar, real)) return std::stod(node.scalar);
      if (node.scalar == "true") return true;
      if (node.scalar == "false") return false;
      return node.scalar;
    case Node::Kind::Sequence: {
      json a = json::array();
      for (const auto& item : node.items) a.push_back(treeToJson(item));
      return a;
    }
    case Node::Kind::Map: {
      json o = json::object();
      for (const auto& e : node.entries) o[e.key] = treeToJson(e.value);
      return o;
    }
  }
  return nullptr;
}

}  // namespace dpm
