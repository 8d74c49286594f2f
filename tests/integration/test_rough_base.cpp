// Insertion 'rough_base': the bed's geometry against what each arrangement must give.
// - random: coverage x area / (pi r^2) particles, none overlapping another, all touching the plane;
// - hexagonal: one particle per (sqrt(3)/2) s^2 of area (the triangular lattice), layers stacked close packed at
//   s sqrt(2/3), no two closer than s;
// - inside a cylinder: every centre at R - r from the axis, rings closed (equal angular steps);
// - a ring of a plane: every centre between the radii;
// - asking a random bed for more than random sequential placement reaches is refused (it jams near 0.547).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_helpers.hpp"

namespace dpm {
namespace {

constexpr double kR = 0.5e-3;

std::string bedCase(const std::string& bed, const std::string& domain = "{min: [0, 0, 0], max: [0.02, 0.01, 0.01]}") {
  return "simulation:\n  end_time: 0.01 s\n  domain: " + domain + R"(
species:
  - {name: base, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-4 s}
particles:
  - {type: rough_base, species: base, radius: 0.5 mm, )" + bed + R"(}
motions:
  - {type: fixed, species: base}
)";
}

double closestPair(const ParticleStore& p) {
  double closest = 1e300;
  for (std::size_t i = 0; i < p.owned(); ++i)
    for (std::size_t j = i + 1; j < p.owned(); ++j) closest = std::min(closest, (p.position[i] - p.position[j]).norm());
  return closest;
}

TEST(RoughBase, ARandomBedHasItsCoverageWithoutOverlaps) {
  RunPlan plan = test::planFromYaml("bed_random", bedCase("surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}, "
                                                          "coverage: 0.45"));
  const ParticleStore& p = plan.simulation->particles();
  const double expected = 0.45 * 0.02 * 0.01 / (std::numbers::pi * kR * kR);  // 114.6
  // The area is measured from 20,000 draws: all of them are inside here, so the count is exact up to rounding.
  EXPECT_NEAR(static_cast<double>(p.owned()), expected, 0.5 + 1e-9);
  EXPECT_EQ(p.mobile(), 0u);
  EXPECT_GE(closestPair(p), 2 * kR);
  for (std::size_t i = 0; i < p.owned(); ++i) EXPECT_DOUBLE_EQ(p.position[i].z(), kR);
}

TEST(RoughBase, HexagonalLayersAreClosePacked) {
  RunPlan plan = test::planFromYaml(
      "bed_hex", bedCase("surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}, arrangement: hexagonal, layers: 2"));
  const ParticleStore& p = plan.simulation->particles();
  const double s = 2 * kR, area = 0.02 * 0.01;
  std::size_t bottom = 0, top = 0;
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const double z = p.position[i].z();
    if (std::abs(z - kR) < 1e-12) ++bottom;
    else if (std::abs(z - (kR + s * std::sqrt(2.0 / 3.0))) < 1e-12) ++top;
    else ADD_FAILURE() << "a particle at height " << z << " is in no layer";
  }
  // One site per (sqrt(3)/2) s^2; the edges of the domain cost at most a row and a column (20 and 12 sites).
  const double perLayer = area / (std::sqrt(3.0) / 2 * s * s);
  EXPECT_NEAR(static_cast<double>(bottom), perLayer, 32);
  EXPECT_NEAR(static_cast<double>(top), perLayer, 32);
  EXPECT_GE(closestPair(p), s * (1 - 1e-12));  // touching neighbours, no overlap, in and between layers
  EXPECT_LE(closestPair(p), s * (1 + 1e-12));
}

TEST(RoughBase, ABedInsideACylinderTouchesItAndClosesItsRings) {
  RunPlan plan = test::planFromYaml(
      "bed_cylinder",
      bedCase("surface: {type: cylinder, point: [0, 0, 0], axis: [0, 1, 0], radius: 10 mm}, arrangement: square",
              "{min: [-0.011, 0, -0.011], max: [0.011, 0.004, 0.011]}"));
  const ParticleStore& p = plan.simulation->particles();
  ASSERT_GT(p.owned(), 0u);
  std::map<long, std::vector<double>> rings;  // by axial position (in units of 1e-7 m), the angles
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const Vec3& x = p.position[i];
    EXPECT_NEAR(std::hypot(x.x(), x.z()), 10e-3 - kR, 1e-15);
    rings[std::lround(x.y() / 1e-7)].push_back(std::atan2(x.z(), x.x()));
  }
  EXPECT_EQ(rings.size(), 4u);  // 4 mm of axis at a spacing of 1 mm
  const auto sites = static_cast<std::size_t>(std::floor(2 * std::numbers::pi * (10e-3 - kR) / (2 * kR)));
  for (auto& [y, angles] : rings) {
    EXPECT_EQ(angles.size(), sites);
    std::sort(angles.begin(), angles.end());
    for (std::size_t k = 1; k < angles.size(); ++k)
      EXPECT_NEAR(angles[k] - angles[k - 1], 2 * std::numbers::pi / static_cast<double>(sites), 1e-12);
  }
}

TEST(RoughBase, ARingOfAPlaneKeepsItsRadii) {
  RunPlan plan = test::planFromYaml(
      "bed_ring", bedCase("surface: {type: plane, point: [0.01, 0.005, 0], normal: [0, 0, 1], ring: [2 mm, 4 mm]}, "
                          "coverage: 0.4"));
  const ParticleStore& p = plan.simulation->particles();
  const double expected = 0.4 * std::numbers::pi * (16e-6 - 4e-6) / (std::numbers::pi * kR * kR);  // 19.2
  // The ring's area is measured by 20,000 draws over the domain's 2e-4 m^2: 1.9% of them fall in the ring,
  // a binomial relative error of 1/sqrt(20000 * 0.019) = 5%; 3 sigma.
  EXPECT_NEAR(static_cast<double>(p.owned()), expected, 0.15 * expected + 0.5);
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const double rho = std::hypot(p.position[i].x() - 0.01, p.position[i].y() - 0.005);
    EXPECT_GE(rho, 2e-3);
    EXPECT_LE(rho, 4e-3);
  }
}

TEST(RoughBase, ARandomBedBeyondJammingIsRefused) {
  try {
    test::planFromYaml("bed_jam", bedCase("surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}, coverage: 0.7, "
                                          "max_attempts: 200"));
    FAIL() << "a coverage above the jamming limit was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("the random bed jammed after"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dpm

namespace dpm {
namespace {

TEST(RoughBase, ItsSpeciesMustBeHeld) {
  std::string yaml = bedCase("surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}");
  yaml = yaml.substr(0, yaml.find("motions:"));
  try {
    test::planFromYaml("bed_free", yaml);
    FAIL() << "a free rough base was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("the rough_base's species 'base' is not held: add it to 'motions'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dpm
