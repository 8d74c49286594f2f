// Outputs continue after a restart as if the run had never stopped: a run checkpoints its outputs, goes on
// writing, is killed, and a new run resumes them from the checkpoint. Its folder must then hold what an
// uninterrupted run writes: every .pvd lists each snapshot once, in time order; CSV files are cut back to
// their checkpoint length and continued; the HDF5 file drops the snapshots written after the checkpoint.
// Damaged state is refused with FormatError, missing files with RunError.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "case_helpers.hpp"
#include "core/diagnostics.hpp"
#include "output_driver.hpp"
#include "packing_case.hpp"

using namespace dpm;
namespace fs = std::filesystem;

namespace {

// 0.1 s at 2e-5 s: 5000 steps. The checkpoint falls between snapshots of every output.
constexpr long kEnd = 5000, kCheckpoint = 1700, kKilled = 3300;
const std::string kOutputs =
    "[{type: vtk, interval: 0.01 s, contacts: true}, {type: hdf5, interval: 0.015 s}, "
    "{type: energy_series, every_steps: 100}, {type: particle_trace, interval: 0.007 s, max_particles: 5}]";

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::pair<double, std::string>> pvdEntries(const fs::path& pvd) {
  const std::string text = readText(pvd);
  std::vector<std::pair<double, std::string>> entries;
  const std::regex dataset(R"re(<DataSet timestep="([^"]+)"[^>]*file="([^"]+)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it)
    entries.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return entries;
}

std::set<std::string> snapshotFiles(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".vtu" || e.path().extension() == ".vtp" || e.path().filename().string()[0] == '.')
      names.insert(e.path().filename().string());
  return names;
}

// The HDF5 file read with the plain C API: /time and the names of the snapshot groups.
struct Hdf5Summary {
  std::vector<double> time;
  std::vector<long long> step;
  std::vector<std::string> groups;
};

Hdf5Summary readHdf5(const fs::path& file) {
  Hdf5Summary s;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return s;
  for (const char* name : {"time", "step"}) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    if (name[0] == 't') {
      s.time.resize(n);
      if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.time.data());
    } else {
      s.step.resize(n);
      if (n) H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.step.data());
    }
    H5Sclose(space);
    H5Dclose(d);
  }
  const hid_t g = H5Gopen2(f, "snapshots", H5P_DEFAULT);
  H5G_info_t info;
  H5Gget_info(g, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[64] = {};
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    s.groups.emplace_back(name);
  }
  H5Gclose(g);
  H5Fclose(f);
  return s;
}

std::vector<std::string> groupNames(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < n; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "%06zu", k);
    names.emplace_back(name);
  }
  return names;
}

RunPlan packingPlan(const std::string& name) { return test::planFromYaml(name, test::packingCase(kOutputs, "0.1 s")); }

}  // namespace

TEST(OutputRestart, ResumedOutputsMatchAnUninterruptedRun) {
  const test::ScratchFolder referenceScratch("restart_reference"), resumedScratch("restart_resumed");
  const fs::path &reference = referenceScratch.path(), &folder = resumedScratch.path();
  {
    RunPlan plan = packingPlan("restart_a");
    test::OutputDriver run(plan, kEnd);
    run.start(reference);
    run.stepTo(kEnd);
    run.finish();
  }
  std::vector<std::string> states;
  std::size_t vtkAtCheckpoint = 0, hdf5AtCheckpoint = 0;
  {
    RunPlan plan = packingPlan("restart_b");
    test::OutputDriver run(plan, kEnd);
    run.start(folder);
    run.stepTo(kCheckpoint);
    states = run.saveStates();
    vtkAtCheckpoint = pvdEntries(folder / "particles.pvd").size();
    hdf5AtCheckpoint = readHdf5(folder / "particles.h5").time.size();
    run.stepTo(kKilled);  // and then the run is killed: no close()
    ASSERT_GT(pvdEntries(folder / "particles.pvd").size(), vtkAtCheckpoint + 1) << "the killed run must write on";
    ASSERT_GT(readHdf5(folder / "particles.h5").time.size(), hdf5AtCheckpoint + 1);
    // ... in the middle of writing a snapshot and an index (io/atomic_file.hpp names their temporaries).
    std::ofstream(folder / ".particles_000007.vtu.tmp99999") << "half a snapshot";
    std::ofstream(folder / ".contacts.pvd.tmp99999") << "half an index";
  }
  {
    RunPlan plan = packingPlan("restart_c");
    while (plan.simulation->steps() < kCheckpoint) plan.simulation->step();  // the restored simulation
    test::OutputDriver run(plan, kEnd);
    run.resume(folder, states);

    // Right after resume: the series and the HDF5 file are back at the checkpoint.
    EXPECT_EQ(pvdEntries(folder / "particles.pvd").size(), vtkAtCheckpoint);
    EXPECT_EQ(pvdEntries(folder / "contacts.pvd").size(), vtkAtCheckpoint);
    EXPECT_FALSE(fs::exists(folder / ("particles_00000" + std::to_string(vtkAtCheckpoint) + ".vtu")))
        << "snapshots written after the checkpoint are removed";
    const Hdf5Summary h5 = readHdf5(folder / "particles.h5");
    EXPECT_EQ(h5.time.size(), hdf5AtCheckpoint);
    EXPECT_EQ(h5.step.size(), hdf5AtCheckpoint);
    EXPECT_EQ(h5.groups, groupNames(hdf5AtCheckpoint));

    run.stepTo(kEnd);
    run.finish();
  }

  for (const char* series : {"particles.pvd", "walls.pvd", "contacts.pvd"}) {
    SCOPED_TRACE(series);
    const auto entries = pvdEntries(folder / series);
    ASSERT_EQ(entries.size(), 11u);  // t = 0, 0.01, ..., 0.1
    std::set<std::string> files;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      files.insert(entries[k].second);
      if (k) EXPECT_GT(entries[k].first, entries[k - 1].first);
    }
    EXPECT_EQ(files.size(), entries.size()) << "each snapshot once";
    EXPECT_EQ(readText(folder / series), readText(reference / series));
  }
  EXPECT_EQ(snapshotFiles(folder), snapshotFiles(reference)) << "no stale snapshot or temporary is left";
  EXPECT_EQ(readText(folder / "particles_000010.vtu"), readText(reference / "particles_000010.vtu"));

  EXPECT_EQ(readText(folder / "energy.csv"), readText(reference / "energy.csv"));
  EXPECT_EQ(readText(folder / "trace.csv"), readText(reference / "trace.csv"));

  const Hdf5Summary resumed = readHdf5(folder / "particles.h5"), uninterrupted = readHdf5(reference / "particles.h5");
  EXPECT_EQ(resumed.time.size(), 8u);  // t = 0, 0.015, ..., 0.09 and the final state
  EXPECT_EQ(resumed.time, uninterrupted.time);
  EXPECT_EQ(resumed.step, uninterrupted.step);
  EXPECT_EQ(resumed.groups, groupNames(resumed.time.size()));
}

TEST(OutputRestart, CsvIsCutBackToItsCheckpointLength) {
  const test::ScratchFolder scratch("csv_cut_run");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml("csv_cut", test::packingCase("[{type: energy_series, every_steps: 10}]", "0.1 s"));
  test::OutputDriver run(plan, kEnd);
  run.start(folder);
  run.stepTo(95);
  const auto states = run.saveStates();
  const std::string atCheckpoint = readText(folder / "energy.csv");
  run.stepTo(200);
  ASSERT_GT(readText(folder / "energy.csv").size(), atCheckpoint.size());

  RunPlan again = test::planFromYaml("csv_cut_again", test::packingCase("[{type: energy_series, every_steps: 10}]", "0.1 s"));
  test::OutputDriver resumed(again, kEnd);
  resumed.resume(folder, states);
  EXPECT_EQ(readText(folder / "energy.csv"), atCheckpoint);
  // Rows of steps 0..90 and the header: the next row the resumed run writes is step 100.
  EXPECT_EQ(std::count(atCheckpoint.begin(), atCheckpoint.end(), '\n'), 11);
}

namespace {

// A state section as an output would write it, with arbitrary content.
std::string section(const std::string& name, const BinaryWriter& content) {
  BinaryWriter w;
  w.putSection(name, content);
  return w.bytes();
}

BinaryWriter header(double nextTime, std::int64_t lastStep) {
  BinaryWriter w;
  w.put<std::uint32_t>(1);
  w.put<double>(nextTime);
  w.put<std::int64_t>(lastStep);
  return w;
}

void resumeWith(Output& out, const fs::path& folder, const std::string& bytes) {
  BinaryReader in(bytes, "test state");
  out.resume(folder, in);
}

}  // namespace

TEST(OutputRestart, DamagedStateIsAFormatError) {
  const test::ScratchFolder scratch("damaged_run");
  const fs::path& folder = scratch.path();
  RunPlan plan = test::planFromYaml(
      "damaged", test::packingCase("[{type: vtk, contacts: true}, {type: hdf5}, {type: energy_series}]", "0.1 s"));
  Output& vtk = *plan.outputs[0];
  Output& hdf5 = *plan.outputs[1];
  Output& csv = *plan.outputs[2];

  BinaryWriter negative = header(0, -1);
  negative.put<std::int64_t>(-3);  // a snapshot count of -3
  EXPECT_THROW(resumeWith(vtk, folder, section("vtk", negative)), FormatError);
  EXPECT_THROW(resumeWith(hdf5, folder, section("hdf5", negative)), FormatError);
  EXPECT_THROW(resumeWith(csv, folder, section("energy_series", negative)), FormatError);

  BinaryWriter huge = header(0, -1);
  huge.put<std::uint64_t>(std::uint64_t{1} << 50);
  EXPECT_THROW(resumeWith(hdf5, folder, section("hdf5", huge)), FormatError);

  EXPECT_THROW(resumeWith(csv, folder, section("energy_series", header(0, -7))), FormatError);  // last step -7
  EXPECT_THROW(resumeWith(csv, folder, section("energy_series", header(std::nan(""), 4))), FormatError);
  EXPECT_THROW(resumeWith(hdf5, folder, section("vtk", header(0, 4))), FormatError) << "another output's state";
  EXPECT_THROW(resumeWith(csv, folder, section("energy_series", header(0, 4)).substr(0, 20)), FormatError);

  // A series whose times go backwards, and one naming a file outside the folder.
  for (const auto& [first, second] : {std::pair<std::string, std::string>{"a.vtu", "b.vtu"}, {"a.vtu", "../b.vtu"}}) {
    BinaryWriter w = header(0, 10);
    w.put<std::uint64_t>(2);
    w.put<std::uint8_t>(1);  // particles, with two entries
    w.put<std::uint64_t>(2);
    w.put<double>(first == "a.vtu" && second == "b.vtu" ? 0.5 : 0.1);
    w.putString(first);
    w.put<std::int32_t>(0);
    w.put<double>(0.2);
    w.putString(second);
    w.put<std::int32_t>(0);
    w.put<std::uint8_t>(1);  // walls, empty
    w.put<std::uint64_t>(0);
    w.put<std::uint8_t>(1);  // contacts, empty
    w.put<std::uint64_t>(0);
    EXPECT_THROW(resumeWith(vtk, folder, section("vtk", w)), FormatError) << first << ", " << second;
  }
  EXPECT_TRUE(fs::is_empty(folder)) << "a refused state must not touch the folder";
}

TEST(OutputRestart, MissingFilesAreARunErrorNamingThem) {
  const std::string outputs = "[{type: vtk}, {type: hdf5}, {type: particle_trace}]";
  const test::ScratchFolder runScratch("missing_run"), emptyScratch("missing_empty");
  const fs::path &folder = runScratch.path(), &empty = emptyScratch.path();
  std::vector<std::string> states;
  {
    RunPlan plan = test::planFromYaml("missing", test::packingCase(outputs, "0.1 s"));
    test::OutputDriver run(plan, kEnd);
    run.start(folder);
    run.stepTo(10);
    states = run.saveStates();
  }
  RunPlan plan = test::planFromYaml("missing_again", test::packingCase(outputs, "0.1 s"));
  const std::vector<std::string> missing = {"particles_000000.vtu", "particles.h5", "trace.csv"};
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    try {
      resumeWith(*plan.outputs[k], empty, states[k]);
      ADD_FAILURE() << "resuming output " << k << " in an empty folder must fail";
    } catch (const RunError& e) {
      EXPECT_NE(std::string(e.what()).find((empty / missing[k]).string()), std::string::npos) << e.what();
    }
  }
  // A CSV shorter than at the checkpoint cannot be continued either.
  fs::resize_file(folder / "trace.csv", 10);
  EXPECT_THROW(resumeWith(*plan.outputs[2], folder, states[2]), RunError);
}

TEST(OutputRestart, ASeriesSwitchedOnAtTheRestartStartsThere) {
  // A restart may change the outputs: the contact network, off before the checkpoint, is on after it.
  const test::ScratchFolder scratch("switch_on_run");
  const fs::path& folder = scratch.path();
  std::vector<std::string> states;
  {
    RunPlan plan = test::planFromYaml("switch_off", test::packingCase("[{type: vtk, every_steps: 100}]", "0.1 s"));
    test::OutputDriver run(plan, 400);
    run.start(folder);
    run.stepTo(150);  // snapshots 0 and 1 (steps 0, 100)
    states = run.saveStates();
  }
  RunPlan plan = test::planFromYaml("switch_on", test::packingCase("[{type: vtk, every_steps: 100, contacts: true}]", "0.1 s"));
  while (plan.simulation->steps() < 150) plan.simulation->step();
  test::OutputDriver run(plan, 400);
  run.resume(folder, states);
  run.stepTo(400);
  run.finish();
  const auto particles = pvdEntries(folder / "particles.pvd"), contacts = pvdEntries(folder / "contacts.pvd");
  ASSERT_EQ(particles.size(), 5u);  // steps 0, 100, ..., 400
  ASSERT_EQ(contacts.size(), 3u);   // steps 200, 300, 400, numbered like the particle files
  EXPECT_EQ(contacts.front().second, "contacts_000002.vtp");
  EXPECT_EQ(contacts.front().first, particles[2].first);
}
