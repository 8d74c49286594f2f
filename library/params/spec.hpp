#pragma once
// Parameter specifications: each component declares its parameters once, here. Validation, `dpmapp doc`,
// the JSON Schema and the defaults written into the effective case all read the same declaration.
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"

namespace dpm {

class Spec;

enum class ParamType {
  Real,            // a number, optionally with a unit of the declared dimension
  Integer,
  Bool,
  String,
  Choice,          // one of a fixed list of words
  ChoiceList,      // a list of words from a fixed list (each at most once)
  Vector3,         // three numbers
  RealList,        // a list of numbers, each optionally with a unit of the declared dimension
  VectorList,      // a list of 3-vectors
  RealFunction,    // a number or a muParser expression in t
  VectorFunction,  // three numbers or expressions in t
  Name,            // defines a name in a namespace (e.g. a species), must be unique
  Reference,       // refers to a name defined elsewhere in the case
  ReferenceList,   // a list of references
  Section,         // a nested map with its own spec
  SectionList,     // a list of nested maps sharing one spec
  Component,       // a map with 'type', chosen from a registry kind
  ComponentList,   // a list of such maps
};

struct Range {
  std::optional<double> min, max;
  bool minOpen = false, maxOpen = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range nonNegative() { return {0.0, std::nullopt, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range atLeast(double a) { return {a, std::nullopt, false, false}; }
  bool contains(double v) const;
  bool bounded() const { return min || max; }
  std::string str() const;  // "> 0", "in [0, 1]"
};

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  Dimension dimension;
  std::string doc;
  bool required = true;
  std::optional<std::string> defaultText;  // written as a user would write it
  Range range;
  std::vector<std::string> choices;
  std::string nameSpace;                    // for Name / Reference / ReferenceList
  std::optional<std::size_t> exactCount;    // for ReferenceList
  std::shared_ptr<const Spec> section;      // for Section / SectionList
  std::string kind;                         // for Component / ComponentList
  // For Component: a bare scalar means {type: shorthandType, shorthandKey: scalar}.
  std::string shorthandType, shorthandKey;
  // For Component: a map without 'type' is of this type (`region: {min, max}` is a box, as it was before
  // regions had types).
  std::string typeWhenOmitted;

  // Builder-style refinements, used right after declaring the parameter.
  ParamSpec& byDefault(std::string text) {
    defaultText = std::move(text);
    required = false;
    return *this;
  }
  ParamSpec& optional() {
    required = false;
    return *this;
  }
  ParamSpec& in(Range r) {
    range = r;
    return *this;
  }
  ParamSpec& count(std::size_t n) {
    exactCount = n;
    return *this;
  }
  ParamSpec& shorthand(std::string type, std::string key) {
    shorthandType = std::move(type);
    shorthandKey = std::move(key);
    return *this;
  }
  ParamSpec& omittedTypeIs(std::string type) {
    typeWhenOmitted = std::move(type);
    return *this;
  }

  bool timeVarying() const { return type == ParamType::RealFunction || type == ParamType::VectorFunction; }
  std::string typeName() const;  // for docs: "length (m)", "list of species", ...
};

class Spec {
 public:
  Spec(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const std::deque<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(const std::string& key) const;
  // Whether a section of this spec, left out, is all defaults (no key it needs lacks one). An optional section
  // that is not (a measurement's box) is then absent, not empty.
  bool completeByDefault() const;
  std::vector<std::string> keys() const;

  ParamSpec& real(std::string name, Dimension d, std::string doc);
  ParamSpec& integer(std::string name, std::string doc);
  ParamSpec& boolean(std::string name, std::string doc);
  ParamSpec& string(std::string name, std::string doc);
  ParamSpec& choice(std::string name, std::vector<std::string> choices, std::string doc);
  ParamSpec& choices(std::string name, std::vector<std::string> choices, std::string doc);
  ParamSpec& vector(std::string name, Dimension d, std::string doc);
  ParamSpec& reals(std::string name, Dimension d, std::string doc);
  ParamSpec& vectors(std::string name, Dimension d, std::string doc);
  ParamSpec& function(std::string name, Dimension d, std::string doc);
  ParamSpec& vectorFunction(std::string name, Dimension d, std::string doc);
  ParamSpec& defines(std::string name, std::string nameSpace, std::string doc);
  ParamSpec& reference(std::string name, std::string nameSpace, std::string doc);
  ParamSpec& references(std::string name, std::string nameSpace, std::string doc);
  ParamSpec& section(std::string name, Spec spec, std::string doc);
  ParamSpec& sectionList(std::string name, Spec spec, std::string doc);
  ParamSpec& component(std::string name, std::string kind, std::string doc);
  ParamSpec& componentList(std::string name, std::string kind, std::string doc);

 private:
  ParamSpec& add(std::string name, ParamType type, std::string doc);
  std::string name_, doc_;
  std::deque<ParamSpec> params_;  // a deque keeps references valid while a spec is being declared
};

}  // namespace dpm
