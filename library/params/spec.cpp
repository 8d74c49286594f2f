#include "params/spec.hpp"

#include "core/text.hpp"

namespace dpm {

bool Range::contains(double v) const {
  if (min && (minOpen ? v <= *min : v < *min)) return false;
  if (max && (maxOpen ? v >= *max : v > *max)) return false;
  return true;
}

std::string Range::str() const {
  const auto num = formatNumber;
  if (min && max)
    return std::string("in ") + (minOpen ? "(" : "[") + num(*min) + ", " + num(*max) + (maxOpen ? ")" : "]");
  if (min) return (minOpen ? "> " : ">= ") + num(*min);
  if (max) return (maxOpen ? "< " : "<= ") + num(*max);
  return "any value";
}

std::string ParamSpec::typeName() const {
  const std::string unit = dimension == Dimension::none() ? "" : " [" + dimension.siUnit() + "]";
  switch (type) {
    case ParamType::Real: return "number" + unit;
    case ParamType::Integer: return "integer";
    case ParamType::Bool: return "true/false";
    case ParamType::String: return "text";
    case ParamType::Choice: return "one of " + [this] {
      std::string s;
      for (const auto& c : choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }();
    case ParamType::ChoiceList: return "list of words from " + [this] {
      std::string s;
      for (const auto& c : choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }();
    case ParamType::Vector3: return "3-vector" + unit;
    case ParamType::RealList: return "list of numbers" + unit;
    case ParamType::VectorList: return "list of 3-vectors" + unit;
    case ParamType::RealFunction: return "number or expression in t" + unit;
    case ParamType::VectorFunction: return "3-vector of numbers or expressions in t" + unit;
    case ParamType::Name: return "name (unique " + nameSpace + " name)";
    case ParamType::Reference: return nameSpace + " name";
    case ParamType::ReferenceList: return "list of " + nameSpace + " names";
    case ParamType::Section: return "map (" + section->name() + ")";
    case ParamType::SectionList: return "list of maps (" + section->name() + ")";
    case ParamType::Component:
      return kind + " (map with 'type'" + (typeWhenOmitted.empty() ? "" : "; without it a " + typeWhenOmitted) + ")";
    case ParamType::ComponentList: return "list of " + kind + " (maps with 'type')";
  }
  return "?";
}

bool Spec::completeByDefault() const {
  for (const auto& p : params_)
    if (p.required && !p.defaultText) return false;
  return true;
}

const ParamSpec* Spec::find(const std::string& key) const {
  for (const auto& p : params_)
    if (p.name == key) return &p;
  return nullptr;
}

std::vector<std::string> Spec::keys() const {
  std::vector<std::string> k;
  for (const auto& p : params_) k.push_back(p.name);
  return k;
}

ParamSpec& Spec::add(std::string name, ParamType type, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = type;
  p.doc = std::move(doc);
  params_.push_back(std::move(p));
  return params_.back();
}

ParamSpec& Spec::real(std::string name, Dimension d, std::string doc) {
  auto& p = add(std::move(name), ParamType::Real, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec& Spec::integer(std::string name, std::string doc) {
  return add(std::move(name), ParamType::Integer, std::move(doc));
}
ParamSpec& Spec::boolean(std::string name, std::string doc) {
  return add(std::move(name), ParamType::Bool, std::move(doc));
}
ParamSpec& Spec::string(std::string name, std::string doc) {
  return add(std::move(name), ParamType::String, std::move(doc));
}
ParamSpec& Spec::choice(std::string name, std::vector<std::string> choices, std::string doc) {
  auto& p = add(std::move(name), ParamType::Choice, std::move(doc));
  p.choices = std::move(choices);
  return p;
}
ParamSpec& Spec::choices(std::string name, std::vector<std::string> choices, std::string doc) {
  auto& p = add(std::move(name), ParamType::ChoiceList, std::move(doc));
  p.choices = std::move(choices);
  return p;
}
ParamSpec& Spec::vector(std::string name, Dimension d, std::string doc) {
  auto& p = add(std::move(name), ParamType::Vector3, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec& Spec::reals(std::string name, Dimension d, std::string doc) {
  auto& p = add(std::move(name), ParamType::RealList, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec& Spec::vectors(std::string name, Dimension d, std::string doc) {
  auto& p = add(std::move(name), ParamType::VectorList, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec& Spec::function(std::string name, Dimension d, std::string doc) {
  auto& p = add(std::move(name), ParamType::RealFunction, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec& Spec::vectorFunction(std::string name, Dimension d, std::string doc) {
  auto& p = add(std::move(name), ParamType::VectorFunction, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec& Spec::defines(std::string name, std::string nameSpace, std::string doc) {
  auto& p = add(std::move(name), ParamType::Name, std::move(doc));
  p.nameSpace = std::move(nameSpace);
  return p;
}
ParamSpec& Spec::reference(std::string name, std::string nameSpace, std::string doc) {
  auto& p = add(std::move(name), ParamType::Reference, std::move(doc));
  p.nameSpace = std::move(nameSpace);
  return p;
}
ParamSpec& Spec::references(std::string name, std::string nameSpace, std::string doc) {
  auto& p = add(std::move(name), ParamType::ReferenceList, std::move(doc));
  p.nameSpace = std::move(nameSpace);
  return p;
}
ParamSpec& Spec::section(std::string name, Spec spec, std::string doc) {
  auto& p = add(std::move(name), ParamType::Section, std::move(doc));
  p.section = std::make_shared<const Spec>(std::move(spec));
  return p;
}
ParamSpec& Spec::sectionList(std::string name, Spec spec, std::string doc) {
  auto& p = add(std::move(name), ParamType::SectionList, std::move(doc));
  p.section = std::make_shared<const Spec>(std::move(spec));
  p.required = false;
  return p;
}
ParamSpec& Spec::component(std::string name, std::string kind, std::string doc) {
  auto& p = add(std::move(name), ParamType::Component, std::move(doc));
  p.kind = std::move(kind);
  return p;
}
ParamSpec& Spec::componentList(std::string name, std::string kind, std::string doc) {
  auto& p = add(std::move(name), ParamType::ComponentList, std::move(doc));
  p.kind = std::move(kind);
  p.required = false;
  return p;
}

}  // namespace dpm
