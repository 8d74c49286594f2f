#pragma once
// Human-readable reference of the case language, generated from the same specs as the schema.
#include <string>

#include "params/spec.hpp"
#include "registry/catalog.hpp"

namespace dpm {

std::string specDoc(const Spec& spec, bool isComponent);                   // one component or section, as text
std::string kindDoc(const ComponentKind& kind);                            // every type of a kind, as text
std::string caseReferenceMarkdown(const Spec& rootSpec, const Catalog& catalog);  // the whole language

}  // namespace dpm
