#include "params/schema.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <regex>

#include "params/schema_defaults.hpp"
#include "params/schema_text.hpp"
#include "params/unit_pattern.hpp"

namespace dpm {
namespace {

using nlohmann::json;

// A stable identifier, not a download address: the schema is schema/case.schema.json in the repository and
// `dpmapp schema` prints it (docs/editor-setup.md says how to point an editor at it).
const char* kSchemaId = "urn:dpmapp:schema:case";

// The sign a value written with a unit must have: exact for a lower bound of zero (every unit's factor to SI
// is positive); other bounds are left to dpmapp (see unit_pattern.hpp).
SignRule signRule(const Range& r) {
  if (!r.min || *r.min != 0.0) return SignRule::Any;
  return r.minOpen ? SignRule::Positive : SignRule::NonNegative;
}

// "kg m^-3" -> "kg_m-3": a $defs key that needs no escaping in a JSON pointer.
std::string unitKey(const Dimension& d) {
  std::string key;
  for (const char c : d.siUnit())
    if (c != '^') key += c == ' ' ? '_' : c;
  return key;
}

json withRange(json s, const Range& r) {
  if (r.min) s[r.minOpen ? "exclusiveMinimum" : "minimum"] = *r.min;
  if (r.max) s[r.maxOpen ? "exclusiveMaximum" : "maximum"] = *r.max;
  return s;
}

// Builds the schema of the root spec, collecting the definitions it refers to (component kinds and types,
// the text form of each quantity) in `defs_`.
class SchemaWriter {
 public:
  explicit SchemaWriter(const Catalog& catalog) : catalog_(catalog) {}

  json defs() const { return defs_; }

  void addKinds() {
    for (const auto& [kindName, kind] : catalog_.kinds()) {
      for (const auto& [typeName, spec] : kind.types) {
        json typeSchema = specSchema(spec, true);
        typeSchema["markdownDescription"] = markdownDescription(spec, kindName);
        defs_[kindName + "." + typeName] = typeSchema;
      }
      defs_[kindName] = kindSchema(kind);
    }
  }

  json specSchema(const Spec& spec, bool isComponent) {
    json properties = json::object();
    json required = json::array();
    if (isComponent) {
      properties["type"] = {{"const", spec.name()}, {"description", "selects this component: " + spec.doc()}};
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

 private:
  // A kind dispatches on `type` (a discriminator) instead of trying every type with oneOf: a validator then
  // reports an unknown key or a bad value inside the one component meant, at its own path, and an unknown
  // type at `type`, instead of "not valid under any of the given schemas" at the component.
  json kindSchema(const ComponentKind& kind) const {
    // An empty kind (nothing registered yet) accepts nothing, as the application does.
    if (kind.types.empty()) return {{"not", json::object()}, {"description", kind.doc}};
    json names = json::array(), typeDocs = json::array(), dispatch = json::array();
    for (const auto& [typeName, spec] : kind.types) {
      names.push_back(typeName);
      typeDocs.push_back(spec.doc());
      dispatch.push_back({{"if", {{"properties", {{"type", {{"const", typeName}}}}}, {"required", {"type"}}}},
                          {"then", {{"$ref", "#/$defs/" + kind.name + "." + typeName}}}});
    }
    return {{"type", "object"},
            {"description", kind.doc},
            {"markdownDescription", markdownDescription(kind)},
            {"properties", {{"type", {{"enum", names},
                                      {"description", "the " + kind.name + " type"},
                                      {"markdownEnumDescriptions", typeDocs}}}}},
            {"required", {"type"}},
            {"allOf", dispatch}};
  }

  // A real number: a JSON number in SI within the range, or, with a dimension, text with a unit of it. The
  // text form comes first: editors using VS Code's JSON language service then report its patternErrorMessage
  // for a bad unit rather than "Incorrect type. Expected number".
  json quantitySchema(const Dimension& d, const Range& r) {
    const json plain = withRange({{"type", "number"}}, r);
    if (d == Dimension::none()) return plain;
    return {{"anyOf", {{{"$ref", "#/$defs/" + quantityDef(d, signRule(r))}}, plain}}};
  }

  std::string quantityDef(const Dimension& d, SignRule sign) {
    const std::string bound =
        sign == SignRule::Positive ? "positive" : sign == SignRule::NonNegative ? "non-negative" : "";
    const std::string key = "quantity." + unitKey(d) + (bound.empty() ? "" : "." + bound);
    if (!defs_.contains(key))
      defs_[key] = {{"type", "string"},
                    {"pattern", quantityPattern(d, sign)},
                    {"description", "a " + (bound.empty() ? "" : bound + " ") + "number with an optional unit of "
                                    "the dimension of " + d.siUnit()},
                    {"patternErrorMessage", quantityMismatchMessage(d, bound)}};
    return key;
  }

  static json vectorSchema(const json& component) {
    return {{"anyOf",
             {{{"type", "array"}, {"items", component}, {"minItems", 3}, {"maxItems", 3}}, {{"type", "string"}}}}};
  }

  // Integers are read as 64-bit: a larger count is an error in dpmapp, so it is one here too.
  static json integerSchema(const Range& r) {
    json s = withRange({{"type", "integer"}}, r);
    if (!r.max) s["maximum"] = std::numeric_limits<std::int64_t>::max();
    if (!r.min) s["minimum"] = std::numeric_limits<std::int64_t>::min();
    return s;
  }

  // `radius: 1 mm` for {type: constant, value: 1 mm}: the plain form takes what the shorthand key takes.
  const ParamSpec* shorthandKey(const ParamSpec& p) const {
    if ((p.type != ParamType::Component && p.type != ParamType::ComponentList) || p.shorthandType.empty()) return nullptr;
    const Spec* type = catalog_.findType(p.kind, p.shorthandType);
    return type ? type->find(p.shorthandKey) : nullptr;
  }

  json shorthandSchema(const ParamSpec& p) {
    const ParamSpec* key = shorthandKey(p);
    if (!key) return {{"type", {"number", "string"}}};
    json s = valueSchema(*key);
    for (const char* annotation : {"description", "markdownDescription", "default"}) s.erase(annotation);
    return s;
  }

  // A map without 'type' is of the default type: if/then/else rather than anyOf, so that a validator reports
  // an error inside the one form meant, at its own key.
  json omittedTypeSchema(const ParamSpec& p, const json& typed) {
    const Spec* type = catalog_.findType(p.kind, p.typeWhenOmitted);
    if (!type) return typed;
    return {{"if", {{"type", "object"}, {"not", {{"required", {"type"}}}}}},
            {"then", specSchema(*type, false)},
            {"else", typed}};
  }

  json valueSchema(const ParamSpec& p) {
    json s;
    switch (p.type) {
      case ParamType::Real: s = quantitySchema(p.dimension, p.range); break;
      case ParamType::Integer: s = integerSchema(p.range); break;
      // dpmapp also reads yes/no/on/off, which YAML 1.2 (check-jsonschema, editors) leaves as text.
      case ParamType::Bool:
        s = {{"anyOf", {{{"type", "boolean"}}, {{"enum", {"true", "false", "yes", "no", "on", "off"}}}}}};
        break;
      case ParamType::String:
      case ParamType::Name:
      case ParamType::Reference: s = {{"type", "string"}}; break;
      case ParamType::Choice: s = {{"enum", p.choices}}; break;
      case ParamType::ChoiceList:  // a list, or the words in one text ("density velocity")
        s = {{"anyOf", {{{"type", "array"}, {"items", {{"enum", p.choices}}}, {"minItems", 1}, {"uniqueItems", true}},
                        {{"type", "string"}, {"minLength", 1}}}}};
        break;
      case ParamType::Vector3: s = vectorSchema(quantitySchema(p.dimension, p.range)); break;
      case ParamType::RealList:
        s = {{"anyOf",
              {{{"type", "array"}, {"items", quantitySchema(p.dimension, p.range)}, {"minItems", 1}},
               {{"type", "string"}}}}};
        break;
      case ParamType::VectorList:
        s = {{"type", "array"}, {"items", vectorSchema(quantitySchema(p.dimension, p.range))}, {"minItems", 1}};
        break;
      // A number is a constant (range-checked); any text may be an expression in t, which only dpmapp parses.
      case ParamType::RealFunction:
        s = {{"anyOf", {withRange({{"type", "number"}}, p.range), {{"type", "string"}}}}};
        break;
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
        if (!p.shorthandType.empty()) s = {{"anyOf", {shorthandSchema(p), s}}};
        if (!p.typeWhenOmitted.empty()) s = omittedTypeSchema(p, s);
        break;
      case ParamType::ComponentList: {
        json item = {{"$ref", "#/$defs/" + p.kind}};
        if (!p.shorthandType.empty()) item = {{"anyOf", {shorthandSchema(p), item}}};
        s = {{"type", {"array", "null"}}, {"items", item}};
        break;
      }
    }
    // A component with a shorthand describes the unit of its plain form (`radius: 1 mm`).
    ParamSpec described = p;
    if (const ParamSpec* key = shorthandKey(p)) described.dimension = key->dimension;
    s["description"] = plainDescription(described);
    s["markdownDescription"] = markdownDescription(described);
    if (const auto d = defaultJson(p)) s["default"] = *d;
    return s;
  }

  const Catalog& catalog_;
  json defs_ = json::object();
};

}  // namespace

json caseSchema(const Spec& rootSpec, const Catalog& catalog) {
  SchemaWriter writer(catalog);
  writer.addKinds();
  json schema = writer.specSchema(rootSpec, false);
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["$id"] = kSchemaId;
  schema["title"] = "dpmapp case file";
  schema["markdownDescription"] =
      rootSpec.doc() + "\n\nThe JSON Schema of dpmapp case files, generated by `dpmapp schema` from the component "
                       "registry (schema/case.schema.json; editor setup: docs/editor-setup.md).";
  schema["$defs"] = writer.defs();
  return schema;
}

json treeToJson(const Node& node) {
  static const std::regex integer(R"(^[-+]?\d+$)");
  static const std::regex real(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");
  switch (node.kind) {
    case Node::Kind::Null: return nullptr;
    case Node::Kind::Scalar:
      if (node.quoted) return node.scalar;
      // Beyond the range of a 64-bit integer or of a double, a number stays the text it is: JSON has no
      // infinity, and a validator then reports the key (a count too large) instead of the converter failing.
      if (std::regex_match(node.scalar, integer) || std::regex_match(node.scalar, real)) {
        const char* text = node.scalar.c_str();
        char* end = nullptr;
        errno = 0;
        if (std::regex_match(node.scalar, integer)) {
          const long long value = std::strtoll(text, &end, 10);
          if (errno == 0) return value;
          errno = 0;
        }
        const double value = std::strtod(text, &end);
        if (errno == 0 && std::isfinite(value)) return value;
        return node.scalar;
      }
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
