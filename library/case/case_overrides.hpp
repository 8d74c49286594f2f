#pragma once
// Command-line overrides of a case: `--set simulation.end_time=2s` replaces one value of the case tree before
// it is validated, so a case can be varied (a sweep, a longer run) without copying the file. The override's
// text goes into the checkpoint, so a resumed run keeps it.
//
// Path syntax: keys joined by dots; a list item by its index from 0 (`walls[0].velocity`) or, for lists of
// named items, by its name (`species[glass].density`). A key the case does not give is added (validation then
// checks it like any other). The value is YAML: `2s`, `[0, 0, -9.81]`, `{type: uniform, min: 1mm, max: 2mm}`.
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "params/node.hpp"

namespace dpm {

// Applies each override in order (a later one wins); problems go to `diagnostics`, each located at the
// override ("--set <text>"), and the tree is left as far as it got.
void applyOverrides(Node& tree, const std::vector<std::string>& overrides, Diagnostics& diagnostics);

}  // namespace dpm
