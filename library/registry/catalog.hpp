#pragma once
// The specs of every registered component, grouped by kind ("wall", "boundary", ...). Validation, docs
// and the JSON Schema read this; the typed factories that build the components live in factory.hpp.
#include <map>
#include <string>
#include <vector>

#include "params/spec.hpp"

namespace dpm {

struct ComponentKind {
  std::string name;  // "wall"
  std::string doc;   // one line
  std::map<std::string, Spec> types;
  std::vector<std::string> typeNames() const;
};

class Catalog {
 public:
  ComponentKind& kind(const std::string& name, const std::string& doc);  // creates on first use
  const ComponentKind* findKind(const std::string& name) const;
  const Spec* findType(const std::string& kind, const std::string& type) const;
  const std::map<std::string, ComponentKind>& kinds() const { return kinds_; }

 private:
  std::map<std::string, ComponentKind> kinds_;
};

// The process-wide catalog, with every built-in component registered on first use.
const Catalog& catalog();

}  // namespace dpm
