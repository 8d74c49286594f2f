#include "commands.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "case/case_spec.hpp"
#include "case/load_case.hpp"
#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "engine/build_run.hpp"
#include "engine/run_loop.hpp"
#include "params/doc.hpp"
#include "params/schema.hpp"
#include "registry/catalog.hpp"

namespace dpm::app {
namespace fs = std::filesystem;

int reportCaseError(const CaseError& e) {
  for (const auto& d : e.diagnostics().items()) fmt::print(stderr, "{}: error: {}\n", d.where.str(), d.message);
  fmt::print(stderr, "{} error{} found; nothing was run.\n", e.diagnostics().size(),
             e.diagnostics().size() == 1 ? "" : "s");
  return kInvalidCase;
}

int checkCommand(const std::vector<std::string>& cases, const std::vector<std::string>& overrides,
                 const BuildLimits& limits) {
  int worst = kOk;
  for (const auto& path : cases) {
    try {
      const LoadedCase loaded = loadCase(path, overrides);
      const RunPlan plan = buildRun(loaded, limits);
      fmt::print("{}: ok\n", path);
      for (const auto& note : plan.notes) fmt::print("  {}\n", note);
    } catch (const CaseError& e) {
      worst = reportCaseError(e);
    } catch (const std::exception& e) {
      fmt::print(stderr, "{}: error: {}\n", path, e.what());
      worst = kInvalidCase;
    }
  }
  return worst;
}

int schemaCommand() {
  std::cout << caseSchema(caseSpec(), catalog()).dump(2) << "\n";
  return kOk;
}

int listCommand() {
  for (const auto& [name, kind] : catalog().kinds()) {
    fmt::print("{} — {}\n", name, kind.doc);
    for (const auto& type : kind.typeNames()) fmt::print("    {}\n", type);
  }
  return kOk;
}

namespace {

// `dpmapp doc walls` or `doc species`: a top-level key of the case, documented by its section's spec or its
// component kind. Null when `name` is not one.
const ParamSpec* topLevelKey(const std::string& name) { return caseSpec().find(name); }

int docTopLevel(const ParamSpec& key, const std::string& type) {
  if (key.type == ParamType::Component || key.type == ParamType::ComponentList) {
    const ComponentKind* k = catalog().findKind(key.kind);
    if (k && type.empty()) {
      std::cout << kindDoc(*k);
      return kOk;
    }
    return docCommand(key.kind, type, false);
  }
  if (!type.empty()) {
    fmt::print(stderr, "'{}' is a section of the case, not a kind of component: it has no types; try 'dpmapp doc {}'\n",
               key.name, key.name);
    return kUsage;
  }
  if (key.section) {
    std::cout << key.name << ": " << key.doc << "\n" << specDoc(*key.section, false);
  } else {
    std::cout << key.name << " (" << key.typeName() << "): " << key.doc << "\n";
  }
  return kOk;
}

}  // namespace

int docCommand(const std::string& kind, const std::string& type, bool markdown) {
  if (markdown) {
    std::cout << caseReferenceMarkdown(caseSpec(), catalog());
    return kOk;
  }
  if (kind.empty() || kind == "case") {
    std::cout << specDoc(caseSpec(), false)
              << "\nOne section: dpmapp doc <section>; kinds of components: dpmapp list; one kind: dpmapp doc <kind> "
                 "[<type>]\n";
    return kOk;
  }
  const ComponentKind* k = catalog().findKind(kind);
  if (!k) {
    if (const ParamSpec* key = topLevelKey(kind)) return docTopLevel(*key, type);
    const std::vector<std::string> sections = caseSpec().keys();
    std::vector<std::string> kinds;
    for (const auto& [name, info] : catalog().kinds()) kinds.push_back(name);
    std::vector<std::string> names = sections;
    names.insert(names.end(), kinds.begin(), kinds.end());
    const std::string suggestion = closestMatch(kind, names);
    fmt::print(stderr, "unknown section or kind '{}'{}; sections: {}; kinds: {}\n", kind,
               suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?", fmt::join(sections, ", "),
               fmt::join(kinds, ", "));
    return kUsage;
  }
  if (type.empty()) {
    std::cout << kindDoc(*k);
    return kOk;
  }
  const Spec* spec = catalog().findType(kind, type);
  if (!spec) {
    const std::string suggestion = closestMatch(type, k->typeNames());
    fmt::print(stderr, "unknown {} type '{}'{}; types: {}\n", kind, type,
               suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?", fmt::join(k->typeNames(), ", "));
    return kUsage;
  }
  std::cout << specDoc(*spec, true);
  return kOk;
}

int convertCommand(const std::string& casePath) {
  Diagnostics diagnostics;
  const auto tree = readCaseFile(casePath, diagnostics);
  if (!tree) return reportCaseError(CaseError(diagnostics));
  std::cout << treeToJson(*tree).dump(2) << "\n";
  return kOk;
}

}  // namespace dpm::app
