#pragma once
// The effective case: the case as written, with every default the spec supplies written out, so that a
// run folder's run.yaml says exactly what ran. It is a valid case file itself.
#include <string>

#include "params/node.hpp"
#include "params/spec.hpp"
#include "registry/catalog.hpp"

namespace dpm {

// `casePath`: the original file, named in a header comment (relative file names in the case, such as mesh
// files, are relative to its folder).
std::string effectiveCaseYaml(const Node& tree, const Spec& root, const Catalog& catalog, const std::string& casePath);

// The case file an effective case's header comment names (the `casePath` it was written with), or "" for
// a text without that header: so that readers of a run folder (the 'hdf5' output) need not repeat its wording.
std::string caseFileNamedIn(const std::string& effectiveYaml);

}  // namespace dpm
