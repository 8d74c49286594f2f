#pragma once
// Checks a case tree against the specs and converts it to Params. Every problem is collected; the
// result is only usable when `diagnostics` stayed empty.
#include "core/diagnostics.hpp"
#include "params/node.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"
#include "registry/catalog.hpp"

namespace dpm {

Params validateTree(const Node& root, const Spec& rootSpec, const Catalog& catalog, Diagnostics& diagnostics);

}  // namespace dpm
