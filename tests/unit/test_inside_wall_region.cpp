// Region 'inside_wall' against the analytic shapes of its walls: membership point by point at random points
// (Monte Carlo over a box around the solid), exact volumes against formulas, and the walls that have no inside.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "params/node.hpp"
#include "params/validate.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "registry/catalog.hpp"
#include "registry/factory.hpp"
#include "walls/wall.hpp"

using namespace dpm;

namespace {

const Box kDomain{Vec3(-2, -2, -2), Vec3(2, 2, 2)};

// The region `region` of a YAML text that also lists `walls`, built as a case builds it: walls first.
std::unique_ptr<Region> regionWithWalls(const std::string& walls, const std::string& region) {
  Spec root("test", "walls and a region");
  Spec material("species", "a material for the walls");
  material.defines("name", "species", "its name");
  root.sectionList("species", std::move(material), "the materials");
  root.componentList("walls", "wall", "the walls");
  regionKey(root, "region", "the region");
  Diagnostics d;
  const auto node = readYaml("species: [{name: g}]\nwalls:\n" + walls + "region: " + region + "\n", "test.yaml", d);
  if (!node) throw CaseError(d);
  const Params p = validateTree(*node, root, catalog(), d);
  if (!d.empty()) throw CaseError(d);
  SpeciesTable species;
  species.add({"g", 2500, 0, 0.3, false, {}});
  std::mt19937_64 rng(1);
  BuildContext context(species, kDomain, 1.0, rng, ".");
  std::vector<std::unique_ptr<Wall>> built;
  for (const auto& w : p.list("walls")) {
    built.push_back(Factory<Wall>::make(w, context));
    context.wallTypes.push_back(w.type);
  }
  context.wallCount = built.size();
  context.walls = &built;
  return makeRegion(p.section("region"), context);  // keeps nothing of the walls
}

std::string errorOf(const std::string& walls, const std::string& region) {
  try {
    regionWithWalls(walls, region);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

// Every one of n random points in `box` is inside the region exactly when `inside` says so.
// Returns the fraction of the box's points inside (by `inside`): an estimate of the region's volume independent
// of the region's own.
double expectMembership(const Region& region, const Box& box, const std::function<bool(const Vec3&)>& inside) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  long long agreed = 0, in = 0;
  constexpr long long n = 200'000;
  for (long long k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const Vec3 q = box.min + Vec3(x, y, z).cwiseProduct(box.size());
    agreed += region.contains(q) == inside(q);
    in += inside(q);
  }
  EXPECT_EQ(agreed, n);
  EXPECT_GT(in, n / 20) << "the test box should be well filled";
  return static_cast<double>(in) / n;
}

const std::string kSpecies = "species: g";

TEST(InsideWallRegion, ACylinderWallsInsideIsTheInfiniteCylinderCutToTheDomain) {
  // Axis along z through (0.3, -0.2): inside where (x - 0.3)^2 + (y + 0.2)^2 < 0.5^2, for every z; the domain is
  // 4 m long in z, so the volume is pi 0.25 * 4 m^3, exactly (the disc lies within the domain across the axis).
  const auto r = regionWithWalls("  - {type: cylinder, " + kSpecies + ", point: [0.3, -0.2, 0], axis: [0, 0, 1], "
                                 "radius: 0.5, particles: outside}\n", "{type: inside_wall, wall: 0}");
  expectMembership(*r, {Vec3(-0.4, -0.9, -2), Vec3(1, 0.5, 2)}, [](const Vec3& x) {
    return std::pow(x.x() - 0.3, 2) + std::pow(x.y() + 0.2, 2) < 0.25;
  });
  ASSERT_TRUE(r->volume().exact());
  EXPECT_NEAR(r->volume().value, std::numbers::pi * 0.25 * 4, 1e-12);
  EXPECT_NEAR(r->bounds().min.x(), -0.2, 1e-15);
  EXPECT_NEAR(r->bounds().max.z(), 2, 1e-15);
}

TEST(InsideWallRegion, AnObliqueCylinderHasAMonteCarloVolume) {
  const auto r = regionWithWalls("  - {type: cylinder, " + kSpecies + ", point: [0, 0, 0], axis: [1, 1, 0], radius: 0.8}\n",
                                 "{type: inside_wall, wall: 0}");
  const double fraction = expectMembership(*r, kDomain, [](const Vec3& x) {
    const double along = (x.x() + x.y()) / std::sqrt(2.0);
    return x.squaredNorm() - along * along < 0.64;
  });
  const RegionVolume v = r->volume();
  EXPECT_FALSE(v.exact());
  // The region's estimate against this test's (200,000 points of the 64 m^3 domain): within 4 combined
  // standard errors.
  const double boxVolume = 64, mine = fraction * boxVolume;
  const double myError = boxVolume * std::sqrt(fraction * (1 - fraction) / 200'000);
  EXPECT_NEAR(v.value, mine, 4 * std::hypot(v.standardError, myError));
}

TEST(InsideWallRegion, AnIntersectionWallsInsideIsItsConvexSolidWithItsExactVolume) {
  // The corner tetrahedron x, y, z >= 0, x + y + z <= 1: volume 1/6.
  const auto r = regionWithWalls(
      "  - {type: intersection, " + kSpecies + ", faces: [{point: [0, 0, 0], normal: [-1, 0, 0]}, {point: [0, 0, 0], "
      "normal: [0, -1, 0]}, {point: [0, 0, 0], normal: [0, 0, -1]}, {point: [1, 0, 0], normal: [1, 1, 1]}]}\n",
      "{type: inside_wall, wall: 0}");
  expectMembership(*r, {Vec3(-0.1, -0.1, -0.1), Vec3(1.1, 1.1, 1.1)}, [](const Vec3& x) {
    return x.x() >= 0 && x.y() >= 0 && x.z() >= 0 && x.x() + x.y() + x.z() <= 1;
  });
  ASSERT_TRUE(r->volume().exact());
  EXPECT_NEAR(r->volume().value, 1.0 / 6, 1e-12);
  EXPECT_NEAR(r->bounds().max.x(), 1, 1e-12);
  // A box 1 x 0.5 x 2 m: volume 1 m^3.
  const auto box = regionWithWalls(
      "  - {type: intersection, " + kSpecies + ", faces: [{point: [0.5, 0, 0], normal: [1, 0, 0]}, {point: [-0.5, 0, 0], "
      "normal: [-1, 0, 0]}, {point: [0, 0.25, 0], normal: [0, 1, 0]}, {point: [0, -0.25, 0], normal: [0, -1, 0]}, "
      "{point: [0, 0, 1], normal: [0, 0, 1]}, {point: [0, 0, -1], normal: [0, 0, -1]}]}\n",
      "{type: inside_wall, wall: 0}");
  EXPECT_NEAR(box->volume().value, 1.0, 1e-12);
  EXPECT_TRUE(box->contains(Vec3(0.49, -0.24, 0.99)));
  EXPECT_FALSE(box->contains(Vec3(0.51, 0, 0)));
}

TEST(InsideWallRegion, WallsWithoutAnInsideAreRefusedByType) {
  EXPECT_NE(errorOf("  - {type: plane, " + kSpecies + ", point: [0, 0, 0], normal: [0, 0, 1]}\n", "{type: inside_wall, wall: 0}")
                .find("walls[0] ('plane') has no inside to test points against; inside_wall takes a 'cylinder' or an "
                      "'intersection' wall"),
            std::string::npos);
  EXPECT_NE(errorOf("  - {type: axisymmetric, " + kSpecies + ", point: [0, 0, 0], axis: [0, 0, 1], radii: [0.5, 0.2], heights: [0, 1]}\n",
                    "{type: inside_wall, wall: 0}")
                .find("walls[0] ('axisymmetric') has no inside"),
            std::string::npos);
  EXPECT_NE(errorOf("  - {type: plane, " + kSpecies + ", point: [0, 0, 0], normal: [0, 0, 1]}\n", "{type: inside_wall, wall: 1}")
                .find("there is no wall 1"),
            std::string::npos);
}

}  // namespace
