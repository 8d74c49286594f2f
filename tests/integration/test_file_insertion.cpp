// Insertion 'from_file': the particles of a CSV table, exactly as written (columns in any order, units in the
// header as dpmapp writes them, species by name or index, a shift), and every problem of a table named by file
// and line.
#include <gtest/gtest.h>

#include <fstream>

#include "case_helpers.hpp"

namespace dpm {
namespace {

std::string caseFor(const std::string& insertion) {
  return R"(simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
species:
  - {name: glass, density: 2500}
  - {name: steel, density: 7800}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3 s}
particles:
  - )" + insertion + "\n";
}

// planFromYaml writes the case into a scratch folder of its own; the table must sit beside it, so the tests give
// the table by absolute path.
struct Table {
  explicit Table(const std::string& text) : folder("file_insertion_table") {
    path = folder.path() / "table.csv";
    std::ofstream(path) << text;
  }
  test::ScratchFolder folder;
  std::filesystem::path path;
};

TEST(FileInsertion, ReadsEveryColumnAsWritten) {
  const Table table("# a comment line\nspecies [1],radius [m],z [m],y [m],x [m],vx [m/s],wz [rad/s],id [1]\n"
                    "steel,0.002,0.01,0.02,0.03,0.5,-3,17\n1,0.001,0.05,0.05,0.05,0,0,18\nglass,0.0015,0.08,0.02,0.02,0,0,19\n");
  RunPlan plan = test::planFromYaml("from_file", caseFor("{type: from_file, file: " + table.path.string() +
                                                         ", shift: [0.001, 0, 0]}"));
  const ParticleStore& p = plan.simulation->particles();
  ASSERT_EQ(p.owned(), 3u);
  std::vector<std::size_t> byRadius = {0, 1, 2};
  std::sort(byRadius.begin(), byRadius.end(), [&](auto a, auto b) { return p.radius[a] > p.radius[b]; });
  const std::size_t first = byRadius[0], second = byRadius[2], third = byRadius[1];
  EXPECT_EQ(p.position[first], Vec3(0.031, 0.02, 0.01));
  EXPECT_EQ(p.velocity[first], Vec3(0.5, 0, 0));
  EXPECT_EQ(p.angularVelocity[first], Vec3(0, 0, -3));
  EXPECT_EQ(p.species[first], 1);
  EXPECT_DOUBLE_EQ(p.mass(first), 7800 * 4.0 / 3.0 * M_PI * 8e-9);
  EXPECT_EQ(p.species[second], 1);  // by index
  EXPECT_EQ(p.species[third], 0);   // by name
  EXPECT_EQ(p.position[third], Vec3(0.021, 0.02, 0.08));
}

TEST(FileInsertion, WrapsCentresBeyondAPeriodicFaceIntoTheDomain) {
  // A periodic run's snapshots hold centres up to half the skin beyond a periodic face (it wraps them at list
  // rebuilds): periodic in y, a centre at y = -0.0008 is the one at 0.1 - 0.0008 (a closed axis still refuses
  // a centre outside: the test below).
  const Table table("x [m],y [m],z [m],radius [m]\n0.05,-0.0008,0.05,0.001\n0.02,0.1005,0.05,0.001\n");
  std::string yaml = caseFor("{type: from_file, species: glass, file: " + table.path.string() + "}");
  yaml += "boundaries:\n  - {type: periodic, axis: y}\n";
  RunPlan plan = test::planFromYaml("from_file_periodic", yaml);
  const ParticleStore& p = plan.simulation->particles();
  ASSERT_EQ(p.owned(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(p.position[i].y(), 0.0);
    EXPECT_LT(p.position[i].y(), 0.1);
  }
  const std::size_t a = p.position[0].x() > 0.04 ? 0 : 1;
  EXPECT_DOUBLE_EQ(p.position[a].y(), 0.1 - 0.0008);
  EXPECT_DOUBLE_EQ(p.position[1 - a].y(), 0.0005);
}

TEST(FileInsertion, ProblemsNameTheFileAndLine) {
  const auto message = [](const std::string& text, const std::string& keys = "") {
    const Table table(text);
    return test::buildProblem("from_file_bad", caseFor("{type: from_file, file: " + table.path.string() + keys + "}"));
  };
  EXPECT_NE(message("x,y,z,species\n0.05,0.05,0.05,glass\n").find("table.csv' line 1: the header has no column 'radius'"),
            std::string::npos);
  EXPECT_NE(message("x [mm],y,z,radius,species\n50,50,50,1,glass\n").find("column 'x' is in [mm]; give it in SI units, [m]"),
            std::string::npos);
  EXPECT_NE(message("x,y,z,radius,species\n0.05,0.05,0.05,0.001,sand\n").find("line 2: unknown species 'sand'"),
            std::string::npos);
  EXPECT_NE(message("x,y,z,radius,species\n0.05,0.05,five,0.001,glass\n").find("line 2: 'z' is not a number: 'five'"),
            std::string::npos);
  EXPECT_NE(message("x,y,z,radius\n0.05,0.05,0.2,0.001\n", ", species: glass").find("lies outside the domain"),
            std::string::npos);
  EXPECT_NE(message("x,y,z,radius\n0.05,0.05,0.05,0.001\n").find("has no 'species' column"), std::string::npos);
  EXPECT_NE(message("x,y,z,radius,species\n").find("has a header but no particles"), std::string::npos);
}

}  // namespace
}  // namespace dpm
