#include <gtest/gtest.h>

#include "case/case_spec.hpp"
#include "params/validate.hpp"

using namespace dpm;

namespace {

// Validates a YAML text and returns all messages, one per line.
std::string errorsOf(const std::string& yaml, Params* out = nullptr) {
  Diagnostics d;
  const auto tree = readYaml(yaml, "t.yaml", d);
  if (!tree) return d.str();
  Params p = validateTree(*tree, caseSpec(), catalog(), d);
  if (out) *out = p;
  return d.str();
}

const std::string kValid = R"y(simulation:
  end_time: 1 s
  domain: {min: [0, 0, 0], max: [1 mm, 1 mm, 1 mm]}
species:
  - {name: glass, density: 2.5 g/cm^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 100}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1], velocity: [0, 0, "0.1*sin(2*pi*t)"]}
)y";

}  // namespace

TEST(Validation, ValidCaseConvertsUnitsAndFillsDefaults) {
  Params p;
  EXPECT_EQ(errorsOf(kValid, &p), "");
  const Params& sim = p.section("simulation");
  EXPECT_DOUBLE_EQ(sim.section("domain").vector("max").x(), 1e-3);
  EXPECT_EQ(sim.vector("gravity"), Vec3::Zero());  // default
  EXPECT_EQ(sim.integer("seed"), 1);
  EXPECT_DOUBLE_EQ(p.list("species")[0].real("density"), 2500);
  const Params& wall = p.list("walls")[0];
  EXPECT_EQ(wall.type, "plane");
  EXPECT_NEAR(wall.vectorFunction("velocity")(0.25).z(), 0.1, 1e-15);
  EXPECT_FALSE(p.list("contact_laws")[0].section("normal").has("damping"));  // optional, no default
}

TEST(Validation, UnknownKeySuggestsTheClosestOne) {
  const std::string e = errorsOf(R"y(simulation:
  end_tme: 1
)y");
  EXPECT_NE(e.find("t.yaml:2:3: unknown key 'end_tme' in 'simulation'; did you mean 'end_time'?"), std::string::npos)
      << e;
}

TEST(Validation, UnknownTypeListsTheValidTypes) {
  const std::string e = errorsOf(kValid + "boundaries:\n  - {type: periodc, axis: x}\n");
  EXPECT_NE(e.find("unknown boundary type 'periodc'; did you mean 'periodic'? (valid boundary types: 'delete_box', 'periodic')"),
            std::string::npos)
      << e;
}

TEST(Validation, AllErrorsAreReportedTogether) {
  const std::string e = errorsOf(R"y(simulation:
  end_time: -1
  domain: {min: [0, 0], max: [1, 1, 1]}
species:
  - {name: glass, density: 25 deg}
)y");
  EXPECT_NE(e.find("t.yaml:2:13: 'end_time' in 'simulation' is out of range"), std::string::npos) << e;
  EXPECT_NE(e.find("t.yaml:3:17: 'min' in 'domain' of 'simulation' must have 3 components, got 2"), std::string::npos) << e;
  EXPECT_NE(e.find("the unit of '25 deg' is rad, but 'density' expects kg m^-3"), std::string::npos) << e;
}

TEST(Validation, MissingRequiredKeyNamesIt) {
  const std::string e = errorsOf("simulation:\n  domain: {min: [0, 0, 0], max: [1, 1, 1]}\n");
  EXPECT_NE(e.find("t.yaml:1:1: missing required key 'end_time' in 'simulation'"), std::string::npos) << e;
}

TEST(Validation, UndefinedSpeciesIsReportedWithSuggestion) {
  std::string text = kValid;
  const std::string from = "species: glass, point";
  text.replace(text.find(from), from.size(), "species: glas, point");
  const std::string e = errorsOf(text);
  EXPECT_NE(e.find("'species' refers to undefined species 'glas'; did you mean 'glass'?"), std::string::npos) << e;
}

TEST(Validation, DuplicateKeyPointsAtBothPlaces) {
  const std::string e = errorsOf("simulation:\n  end_time: 1\n  end_time: 2\n");
  EXPECT_NE(e.find("t.yaml:3:3: duplicate key 'end_time' in 'simulation' (first given at 2:3)"), std::string::npos)
      << e;
}

TEST(Validation, MalformedExpressionPointsInsideTheQuotes) {
  std::string text = kValid;
  text.replace(text.find("0.1*sin(2*pi*t)"), 15, "0.1*sin(2*pi*t");
  const std::string e = errorsOf(text);
  EXPECT_NE(e.find("malformed expression '0.1*sin(2*pi*t'"), std::string::npos) << e;
  EXPECT_NE(e.find("t.yaml:9:"), std::string::npos) << e;
}

TEST(Validation, ScalarShorthandForComponents) {
  Params p;
  const std::string e = errorsOf(kValid + R"y(particles:
  - {type: lattice, species: glass, radius: 0.1 mm, spacing: 0.25 mm, region: {min: [0, 0, 0], max: [1 mm, 1 mm, 1 mm]}}
)y", &p);
  EXPECT_EQ(e, "");
  const Params& radius = p.list("particles")[0].section("radius");
  EXPECT_EQ(radius.type, "constant");
  EXPECT_DOUBLE_EQ(radius.real("value"), 1e-4);
}
