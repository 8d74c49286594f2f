// The committed schema and case reference must be what the registry generates now.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "case/case_spec.hpp"
#include "case_helpers.hpp"
#include "params/doc.hpp"
#include "params/schema.hpp"
#include "registry/catalog.hpp"

using namespace dpm;

namespace {
std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(CommittedFiles, SchemaIsUpToDate) {
  const std::string generated = caseSchema(caseSpec(), catalog()).dump(2) + "\n";
  EXPECT_TRUE(readFile(test::sourceDir() / "schema/case.schema.json") == generated)
      << "schema/case.schema.json is stale: run  build/app/dpmapp schema > schema/case.schema.json";
}

TEST(CommittedFiles, CaseReferenceIsUpToDate) {
  EXPECT_TRUE(readFile(test::sourceDir() / "docs/case-reference.md") == caseReferenceMarkdown(caseSpec(), catalog()))
      << "docs/case-reference.md is stale: run  build/app/dpmapp doc --markdown > docs/case-reference.md";
}
