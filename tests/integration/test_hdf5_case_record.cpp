// The 'hdf5' output carries the run folder's record of its case (/case: the case as given, its format and
// path, the effective case), byte for byte; a folder without a record gives a file without /case. The
// layout as h5py reads it from a real `dpmapp run`: tests/cli/test_hdf5_layout.py.
#include <gtest/gtest.h>

#include <fstream>

#include "case/case_spec.hpp"
#include "case_helpers.hpp"
#include "io/hdf5_file.hpp"
#include "packing_case.hpp"
#include "params/effective_case.hpp"
#include "registry/catalog.hpp"

using namespace dpm;
namespace fs = std::filesystem;

TEST(CaseRecord, EffectiveCaseNamesItsCaseFile) {
  const test::ScratchFolder scratch("effective_case_path");
  const auto file = scratch.path() / "with spaces: and colons.yaml";
  std::ofstream(file) << test::packingCase("[{type: hdf5}]", "0.1 s");
  const LoadedCase loaded = loadCase(file.string());
  const std::string effective = effectiveCaseYaml(loaded.tree, caseSpec(), catalog(), file.string());
  EXPECT_EQ(caseFileNamedIn(effective), file.string());
  // run.yaml puts its '--set' and 'started from' lines before the header.
  EXPECT_EQ(caseFileNamedIn("# with --set simulation.end_time=1\n# started from /a/particles.h5 (...)\n" + effective),
            file.string());
  EXPECT_EQ(caseFileNamedIn("simulation: {end_time: 1}\n"), "") << "no header: no path";
  EXPECT_EQ(caseFileNamedIn(""), "");
}

TEST(CaseRecord, Hdf5FileCopiesTheFoldersCaseByteForByte) {
  const test::ScratchFolder scratch("h5_case_record");
  const fs::path& folder = scratch.path();
  // What `dpmapp run` puts there before the first step; an XML case (any text: nothing parses it here) with
  // a non-ASCII character, trailing spaces and no final newline, to see every byte kept.
  const std::string given = "<case>\n  <simulation end_time=\"0.1 s\"/>  \n</case> \xc3\xa9";
  const std::string effective = "# The effective case of this run: /cases/drum twin.xml with every default written "
                                "out. Relative file names are relative to that file's folder.\nsimulation: {}\n";
  std::ofstream(folder / "case.xml", std::ios::binary) << given;
  std::ofstream(folder / "run.yaml", std::ios::binary) << effective;
  RunPlan plan = test::planFromYaml("h5_case", test::packingCase("[{type: hdf5}]", "0.1 s"));
  plan.outputs[0]->open(folder);

  Hdf5File f = Hdf5File::openForAppend(folder / "particles.h5");
  ASSERT_TRUE(f.exists(f.root(), "case"));
  const H5Handle group = f.openGroup(f.root(), "case");
  EXPECT_EQ(f.stringAttribute(group.get(), "text"), given);
  EXPECT_EQ(f.stringAttribute(group.get(), "format"), "xml");
  EXPECT_EQ(f.stringAttribute(group.get(), "path"), "/cases/drum twin.xml");
  EXPECT_EQ(f.stringAttribute(group.get(), "effective"), effective);
}

TEST(CaseRecord, NoRecordInTheFolderNoCaseInTheFile) {
  // A run driven through the library: nothing wrote case.yaml or run.yaml.
  const test::ScratchFolder scratch("h5_no_case_record");
  RunPlan plan = test::planFromYaml("h5_no_case", test::packingCase("[{type: hdf5}]", "0.1 s"));
  plan.outputs[0]->open(scratch.path());
  Hdf5File f = Hdf5File::openForAppend(scratch.path() / "particles.h5");
  EXPECT_FALSE(f.exists(f.root(), "case"));
}
