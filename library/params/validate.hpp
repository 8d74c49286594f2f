#pragma once
// Checks a case tree against the specs and converts it to Params. Every problem is collected; the
// result is only usable when `diagnostics` stayed empty.
#include <memory>

#include "core/diagnostics.hpp"
#include "params/node.hpp"
#include "params/params.hpp"
#include "params/spec.hpp"
#include "registry/catalog.hpp"

namespace dpm {

class Parameters;

// `parameters`: the case's named parameters (expr/parameters.hpp), which its expressions may use.
Params validateTree(const Node& root, const Spec& rootSpec, const Catalog& catalog, Diagnostics& diagnostics,
                    std::shared_ptr<Parameters> parameters = nullptr);

}  // namespace dpm
