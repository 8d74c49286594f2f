#pragma once
// Typed factories, one table per kind of product. Registering a component adds its spec to the catalog
// and its factory here in one call, so a component cannot be buildable without being documented.
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "params/params.hpp"
#include "registry/catalog.hpp"

namespace dpm {

class BuildContext;

template <class Product>
class Factory {
 public:
  using Make = std::function<std::unique_ptr<Product>(const Params&, BuildContext&)>;

  static void add(Catalog& catalog, const std::string& kind, Spec spec, Make make) {
    const std::string type = spec.name();
    catalog.kind(kind, "").types.emplace(type, std::move(spec));
    table()[type] = std::move(make);
  }
  static std::unique_ptr<Product> make(const Params& params, BuildContext& context) {
    const auto it = table().find(params.type);
    if (it == table().end()) throw std::logic_error("no factory registered for '" + params.type + "'");
    return it->second(params, context);
  }

 private:
  static std::map<std::string, Make>& table() {
    static std::map<std::string, Make> t;
    return t;
  }
};

}  // namespace dpm
