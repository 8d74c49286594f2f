#pragma once
// The human-readable parts of the JSON Schema: a plain `description` (every validator and editor shows it)
// and a `markdownDescription` (VS Code and other editors using its JSON language service render it on hover).
// Both come from the same declaration as `dpmapp doc`, so the editor says what the reference says.
#include <string>

#include "params/spec.hpp"
#include "registry/catalog.hpp"

namespace dpm {

std::string plainDescription(const ParamSpec& p);
std::string markdownDescription(const ParamSpec& p);

// A component type, and a kind with the list of its types.
std::string markdownDescription(const Spec& type, const std::string& kindName);
std::string markdownDescription(const ComponentKind& kind);

// What an editor says when a text value is not a number with a unit of the right dimension
// (`patternErrorMessage`, instead of the long generated pattern). `bound` is e.g. "", "positive".
std::string quantityMismatchMessage(const Dimension& d, const std::string& bound);

}  // namespace dpm
