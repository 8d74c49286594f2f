#include "registry/catalog.hpp"

#include "registry/builtin.hpp"

namespace dpm {

std::vector<std::string> ComponentKind::typeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, spec] : types) names.push_back(name);
  return names;
}

ComponentKind& Catalog::kind(const std::string& name, const std::string& doc) {
  auto& k = kinds_[name];
  k.name = name;
  if (!doc.empty()) k.doc = doc;
  return k;
}

const ComponentKind* Catalog::findKind(const std::string& name) const {
  const auto it = kinds_.find(name);
  return it == kinds_.end() ? nullptr : &it->second;
}

const Spec* Catalog::findType(const std::string& kind, const std::string& type) const {
  const auto* k = findKind(kind);
  if (!k) return nullptr;
  const auto it = k->types.find(type);
  return it == k->types.end() ? nullptr : &it->second;
}

const Catalog& catalog() {
  static const Catalog instance = [] {
    Catalog c;
    registerBuiltinComponents(c);
    return c;
  }();
  return instance;
}

}  // namespace dpm
