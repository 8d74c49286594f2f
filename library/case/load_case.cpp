#include "case/load_case.hpp"

#include "case/case_spec.hpp"
#include "params/validate.hpp"
#include "registry/catalog.hpp"

namespace dpm {

LoadedCase loadCase(const std::string& path) {
  Diagnostics diagnostics;
  auto tree = readCaseFile(path, diagnostics);
  if (!tree) throw CaseError(diagnostics);
  if (!tree->isMap()) {
    diagnostics.error(tree->where, "a case file must be a map of sections (simulation, species, ...), got " +
                                       tree->kindName());
    throw CaseError(diagnostics);
  }
  Params params = validateTree(*tree, caseSpec(), catalog(), diagnostics);
  if (!diagnostics.empty()) throw CaseError(diagnostics);
  return {path, std::move(*tree), std::move(params)};
}

}  // namespace dpm
