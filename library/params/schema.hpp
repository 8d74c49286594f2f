#pragma once
// JSON Schema (draft 2020-12) of the case language, generated from the specs in the catalog, and a
// JSON rendering of a case tree so that an independent validator can check XML cases too.
#include <nlohmann/json.hpp>

#include "params/node.hpp"
#include "params/spec.hpp"
#include "registry/catalog.hpp"

namespace dpm {

nlohmann::json caseSchema(const Spec& rootSpec, const Catalog& catalog);

// Scalars are resolved as YAML's core schema would (integers, floats, booleans, else text).
nlohmann::json treeToJson(const Node& node);

}  // namespace dpm
