// Failures of the 'hdf5' output are RunErrors naming the file, and HDF5 itself prints nothing. (The
// layout is checked by an independent reader, h5py: tests/cli/test_hdf5_layout.py.)
#include <gtest/gtest.h>
#include <hdf5.h>

#include "case_helpers.hpp"
#include "core/diagnostics.hpp"
#include "output_driver.hpp"
#include "packing_case.hpp"

using namespace dpm;
namespace fs = std::filesystem;

namespace {

// Runs `action`, which must throw a RunError mentioning `path` (and `detail`, HDF5's own reason), with
// nothing on stderr.
template <class Action>
void expectQuietRunError(Action&& action, const fs::path& path, const std::string& detail = "") {
  testing::internal::CaptureStderr();
  try {
    action();
    ADD_FAILURE() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "HDF5 must not print its error stack";
}

}  // namespace

TEST(Hdf5Output, FileThatCannotBeCreatedIsARunError) {
  const test::ScratchFolder scratch("h5_create_run");
  RunPlan plan = test::planFromYaml("h5_create", test::packingCase("[{type: hdf5}]", "0.1 s"));
  const fs::path folder = scratch.path() / "no_such_folder";
  expectQuietRunError([&] { plan.outputs[0]->open(folder); }, folder / "particles.h5", "No such file or directory");
}

TEST(Hdf5Output, FileRemovedDuringTheRunIsARunError) {
  const test::ScratchFolder scratch("h5_removed_run");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("h5_removed", test::packingCase("[{type: hdf5, every_steps: 10}]", "0.1 s"));
  test::OutputDriver run(plan, 5000);
  run.start(folder);
  run.stepTo(15);
  fs::remove(folder / "particles.h5");
  expectQuietRunError([&] { run.stepTo(25); }, folder / "particles.h5", "No such file or directory");
}

TEST(Hdf5Output, ForeignFileIsNotContinued) {
  const test::ScratchFolder scratch("h5_foreign_run");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("h5_foreign", test::packingCase("[{type: hdf5, every_steps: 10}]", "0.1 s"));
  test::OutputDriver run(plan, 5000);
  run.start(folder);
  run.stepTo(15);
  const auto states = run.saveStates();
  // Someone else's HDF5 file under the same name: no 'format' attribute.
  H5Fclose(H5Fcreate((folder / "particles.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  RunPlan again = test::planFromYaml("h5_foreign_again", test::packingCase("[{type: hdf5, every_steps: 10}]", "0.1 s"));
  expectQuietRunError([&] { test::OutputDriver(again, 5000).resume(folder, states); }, folder / "particles.h5",
                      "not a dpmapp snapshot file");
}
