#include "case/load_case.hpp"

#include "case/case_overrides.hpp"
#include "case/case_spec.hpp"
#include "expr/parameters.hpp"
#include "params/validate.hpp"
#include "registry/catalog.hpp"

namespace dpm {
namespace {

// What both entry points do once the tree is read (or failed to be).
LoadedCase validateCase(std::optional<Node> tree, const std::string& path, const std::vector<std::string>& overrides,
                        Diagnostics& diagnostics) {
  if (!tree) throw CaseError(diagnostics);
  if (!tree->isMap()) {
    diagnostics.error(tree->where, "a case file must be a map of sections (simulation, species, ...), got " +
                                       tree->kindName());
    throw CaseError(diagnostics);
  }
  applyOverrides(*tree, overrides, diagnostics);
  if (!diagnostics.empty()) throw CaseError(diagnostics);
  auto parameters = readParameters(*tree);  // before the expressions are parsed: they may use them
  Params params = validateTree(*tree, caseSpec(), catalog(), diagnostics, parameters);
  if (!diagnostics.empty()) throw CaseError(diagnostics);
  return {path, std::move(*tree), std::move(params), std::move(parameters)};
}

}  // namespace

LoadedCase loadCase(const std::string& path, const std::vector<std::string>& overrides) {
  Diagnostics diagnostics;
  auto tree = readCaseFile(path, diagnostics);
  return validateCase(std::move(tree), path, overrides, diagnostics);
}

LoadedCase loadCaseText(const std::string& text, const std::string& displayName, CaseFormat format,
                        const std::vector<std::string>& overrides) {
  Diagnostics diagnostics;
  auto tree = readCaseText(text, displayName, format, diagnostics);
  return validateCase(std::move(tree), displayName, overrides, diagnostics);
}

}  // namespace dpm
