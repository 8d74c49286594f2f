// Preparing a scene once (docs/protocol.md): insertion from_file reads a snapshot of another run's 'hdf5'
// output, and the run records where it started from.
// - a run writes its hdf5 output; a second case inserts from it: positions, velocities, angular velocities and
//   radii are the source's bit for bit (the last snapshot, one by index, one by time), species are matched by
//   name (the second case lists them in another order), held particles are skipped or kept (held: keep);
// - the record (RunPlan::startedFrom, summary.json 'started_from') names the file, the snapshot, its time, the
//   source's final time and the file's checksum; the checksum is FNV-1a 64, checked against its published test
//   vectors; a 'checksum' key that does not match the file is refused;
// - a missing file, a snapshot index out of range, a species the case does not declare, an HDF5 file that is not
//   a dpmapp output and HDF5-only keys on a CSV table are clear errors at the key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "case_helpers.hpp"
#include "engine/run_summary.hpp"
#include "io/file_checksum.hpp"
#include "io/hdf5_file.hpp"
#include "output_driver.hpp"

namespace dpm {
namespace {

namespace fs = std::filesystem;

// A fill: a held base particle, a lattice of glass beads falling onto a plane and a spinning steel bead,
// 1,000 steps of 20 us, a snapshot every 250 steps (5 in all).
const char* kSource = R"(simulation:
  end_time: 0.02 s
  time_step: 2e-5 s
  domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}
  gravity: [0, 0, -9.81]
species:
  - {name: base, density: 2500}
  - {name: glass, density: 2500}
  - {name: steel, density: 7800}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3 s}
    tangential: {type: linear_coulomb, stiffness: 500 N/m, friction: 0.3}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
motions:
  - {type: fixed, species: base}
particles:
  - {type: particle, species: base, radius: 1 mm, position: [0.01, 0.01, 0.001]}
  - {type: lattice, species: glass, radius: 1 mm, spacing: 3 mm, region: {min: [0.002, 0.002, 0.004], max: [0.018, 0.018, 0.009]}}
  - {type: particle, species: steel, radius: 1.5 mm, position: [0.015, 0.005, 0.015], velocity: [0.1, 0, 0], angular_velocity: [0, 20, 3]}
outputs:
  - {type: hdf5, every_steps: 250}
)";

struct SourceRun {
  SourceRun() : folder("scene_source"), plan(test::planFromYaml("scene_source", kSource)) {
    test::OutputDriver run(plan, 1000);
    run.start(folder.path());
    initial = plan.simulation->particles();
    run.stepTo(1000);
    run.finish();
  }
  fs::path file() const { return folder.path() / "particles.h5"; }
  test::ScratchFolder folder;  // before the plan: the plan closes its files first
  RunPlan plan;
  ParticleStore initial;
};

const SourceRun& source() {
  static const SourceRun run;
  return run;
}

std::string targetCase(const std::string& keys) {
  return R"(simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}
  initial_overlap: {allow: 0.05, force_at_start: full}
species:
  - {name: steel, density: 7800}
  - {name: glass, density: 2500}
  - {name: base, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3 s}
particles:
  - {type: from_file, file: )" + source().file().string() + keys + "}\n";
}

// The free particles of `from` (in storage order, which is the file's) against those of `to`, bit for bit.
void expectSameParticles(const ParticleStore& from, const SpeciesTable& fromSpecies, const RunPlan& to,
                         std::size_t count) {
  const ParticleStore& p = to.simulation->particles();
  ASSERT_EQ(p.owned(), count);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(p.position[i], from.position[i]) << i;
    EXPECT_EQ(p.velocity[i], from.velocity[i]) << i;
    EXPECT_EQ(p.angularVelocity[i], from.angularVelocity[i]) << i;
    EXPECT_EQ(p.radius[i], from.radius[i]) << i;
    EXPECT_EQ(to.simulation->species()[p.species[i]].name, fromSpecies[from.species[i]].name) << i;
  }
}

TEST(ScenePreparation, InsertsTheLastSnapshotBitForBit) {
  const Simulation& src = *source().plan.simulation;
  ASSERT_GT(src.particles().mobile(), 20u);
  ASSERT_EQ(src.particles().owned(), src.particles().mobile() + 1);  // the held base
  ASSERT_GT(src.particles().angularVelocity[0].norm() + src.particles().velocity[0].norm(), 0);  // a moving scene
  RunPlan plan = test::planFromYaml("scene_target", targetCase(""));
  expectSameParticles(src.particles(), src.species(), plan, src.particles().mobile());
}

TEST(ScenePreparation, SnapshotByIndexOrTimeAndHeldKept) {
  const ParticleStore& initial = source().initial;
  const SpeciesTable& species = source().plan.simulation->species();
  for (const char* keys : {", snapshot: 0", ", snapshot: -5", ", snapshot_time: 0.004 s"}) {
    RunPlan plan = test::planFromYaml("scene_target_index", targetCase(keys));
    expectSameParticles(initial, species, plan, initial.mobile());
    ASSERT_EQ(plan.startedFrom.size(), 1u);
    EXPECT_EQ(plan.startedFrom[0].snapshot, 0u) << keys;
  }
  RunPlan kept = test::planFromYaml("scene_target_held", targetCase(", snapshot: 0, held: keep"));
  ASSERT_EQ(kept.simulation->particles().owned(), initial.owned());
  // Held particles come last in the source's store (and in its file); kept, they are free here (no motion).
  const std::size_t base = initial.owned() - 1;
  EXPECT_EQ(kept.simulation->particles().position[base], initial.position[base]);
  EXPECT_EQ(kept.simulation->species()[kept.simulation->particles().species[base]].name, "base");
}

TEST(ScenePreparation, RecordsWhereTheRunStartedFrom) {
  RunPlan plan = test::planFromYaml("scene_target_record", targetCase(", snapshot: 2"));
  ASSERT_EQ(plan.startedFrom.size(), 1u);
  const SceneSource& s = plan.startedFrom[0];
  EXPECT_EQ(s.file, fs::absolute(source().file()).lexically_normal());
  EXPECT_EQ(s.snapshot, 2u);
  EXPECT_EQ(s.snapshots, 5u);
  EXPECT_NEAR(s.snapshotTime, 500 * 2e-5, 1e-15);  // step 500 (the time is a sum of steps: round-off)
  EXPECT_DOUBLE_EQ(s.finalTime, source().plan.simulation->time());
  EXPECT_EQ(s.checksum, fileChecksum(source().file()));
  EXPECT_EQ(s.particles, source().plan.simulation->particles().mobile());

  const test::ScratchFolder folder("scene_summary");
  const fs::path written = writeRunSummary(folder.path(), plan, RunHistory{}, "complete", 0, {}, {});
  std::ifstream in(written);
  const auto summary = nlohmann::json::parse(in);
  ASSERT_TRUE(summary.contains("started_from"));
  const auto& from = summary["started_from"][0];
  EXPECT_EQ(from["path"], s.file.string());
  EXPECT_EQ(from["snapshot"], 2);
  EXPECT_EQ(from["final_time"].get<double>(), s.finalTime);
  EXPECT_EQ(from["checksum"], s.checksum);
}

TEST(ScenePreparation, ChecksumIsFnv1a64) {
  // The published FNV-1a 64 test vectors: "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c, "foobar" ->
  // 85944171f73967e8 (Fowler, Noll, Vo; the FNV reference test suite).
  const test::ScratchFolder folder("checksum");
  const auto checksumOf = [&](const std::string& bytes) {
    const fs::path file = folder.path() / "bytes";
    std::ofstream(file, std::ios::binary) << bytes;
    return fileChecksum(file);
  };
  EXPECT_EQ(checksumOf(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(checksumOf("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(checksumOf("foobar"), "fnv1a64:85944171f73967e8");
  // Longer than one read buffer (64 KiB): the pieces chain into the hash of the whole, computed here in one go
  // from the FNV-1a definition (offset basis 14695981039346656037, prime 1099511628211).
  const std::string longText(70000, 'x');
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : longText) hash = (hash ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  EXPECT_EQ(checksumOf(longText), std::string("fnv1a64:") + hex);
}

TEST(ScenePreparation, ProblemsAreNamedAtTheKey) {
  auto message = [](const std::string& yaml) {
    return test::buildProblem("scene_bad", yaml);
  };
  const std::string checksum = fileChecksum(source().file());
  EXPECT_EQ(message(targetCase(", checksum: \"" + checksum + "\"")), "accepted");
  EXPECT_NE(message(targetCase(", checksum: \"fnv1a64:0123456789abcdef\""))
                .find("is not the file this case was set up with: its checksum is " + checksum),
            std::string::npos);
  EXPECT_NE(message(targetCase(", snapshot: 5")).find("snapshot 5 is not in '" + source().file().string() +
                                                      "': it has 5 snapshots (0 to 4, or -1 to -5 from the last)"),
            std::string::npos);
  EXPECT_NE(message(targetCase(", snapshot: -6")).find("snapshot -6 is not in"), std::string::npos);
  EXPECT_NE(message(targetCase(", snapshot_time: -1 s")).find("has no snapshot at or before t = -1 s"), std::string::npos);
  EXPECT_NE(message(targetCase(", snapshot: 1, snapshot_time: 0.1 s")).find("give either 'snapshot' or 'snapshot_time'"),
            std::string::npos);
  std::string withoutSteel = targetCase("");
  withoutSteel.replace(withoutSteel.find("name: steel"), 11, "name: stee");
  EXPECT_NE(message(withoutSteel).find("has particles of species 'steel', which this case does not declare; did you "
                                       "mean 'stee'?"),
            std::string::npos) << message(withoutSteel);
  std::string missing = targetCase("");
  missing.replace(missing.find("particles.h5"), 12, "particles.h6");
  EXPECT_NE(message(missing).find("particles.h6' does not exist"), std::string::npos);
  const test::ScratchFolder folder("scene_csv");
  std::ofstream(folder.path() / "table.csv") << "x,y,z,radius,species\n0.01,0.01,0.01,0.001,glass\n";
  std::string csv = targetCase(", snapshot: 1");
  csv.replace(csv.find(source().file().string()), source().file().string().size(), (folder.path() / "table.csv").string());
  EXPECT_NE(message(csv).find("'snapshot' is for an HDF5 source"), std::string::npos) << message(csv);
  // An HDF5 file that is not a dpmapp output (no format attribute): refused, saying what it needs.
  Hdf5File::create(folder.path() / "other.h5").flushAndClose();
  std::string other = targetCase("");
  other.replace(other.find(source().file().string()), source().file().string().size(), (folder.path() / "other.h5").string());
  EXPECT_NE(message(other).find("is an HDF5 file but not a dpmapp snapshot file"), std::string::npos) << message(other);
}

}  // namespace
}  // namespace dpm
