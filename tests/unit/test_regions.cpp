// Regions against independent geometry: membership point by point, volumes against formulas and a Monte Carlo
// count of their own, uniform sampling, the signed distance as a proof of "wholly inside", bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "core/diagnostics.hpp"
#include "engine/build_context.hpp"
#include "params/node.hpp"
#include "params/validate.hpp"
#include "regions/region.hpp"
#include "regions/region_key.hpp"
#include "registry/catalog.hpp"

using namespace dpm;

namespace {

constexpr double kPi = std::numbers::pi;
const Box kDomain{Vec3(-2, -2, -2), Vec3(2, 2, 2)};

// A region from its YAML text, through validation and the registry as in a case (key 'region' of a test spec).
std::unique_ptr<Region> regionFrom(const std::string& yaml, const Box& domain = kDomain) {
  Spec root("test", "a region");
  regionKey(root, "region", "the region");
  Diagnostics d;
  const auto node = readYaml("region: " + yaml + "\n", "test.yaml", d);
  if (!node) throw CaseError(d);
  const Params p = validateTree(*node, root, catalog(), d);
  if (!d.empty()) throw CaseError(d);
  SpeciesTable species;
  std::mt19937_64 rng(1);
  BuildContext context(species, domain, 1.0, rng, ".");
  return makeRegion(p.section("region"), context);
}

// The message of the error that building `yaml` gives (empty: none).
std::string errorOf(const std::string& yaml) {
  try {
    regionFrom(yaml);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

Vec3 uniformIn(const Box& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double x = u(rng), y = u(rng), z = u(rng);
  return b.min + Vec3(x, y, z).cwiseProduct(b.size());
}

// The angle of v about the z axis from +x in [0, 2 pi), written independently of the cylinder's own.
double polarAngle(double x, double y) {
  const double a = std::atan2(y, x);
  return a < 0 ? a + 2 * kPi : a;
}

struct Reference {
  std::string name, yaml;
  std::function<bool(const Vec3&)> inside;  // the region's definition, written again here
  double volume;                            // by a formula (exact)
};

// Every kind, and combinations of them, in the domain [-2, 2]^3.
std::vector<Reference> references() {
  // Two unit balls with centres 1 apart overlap in a lens of two caps of height h = 1/2: pi h^2 (3 - h) / 3 each.
  const double lens = 2 * kPi * 0.25 * (3 - 0.5) / 3;
  return {
      {"box", "{min: [-1, -0.5, 0], max: [1.5, 0.5, 0.25]}",
       [](const Vec3& x) { return x.x() >= -1 && x.x() <= 1.5 && std::abs(x.y()) <= 0.5 && x.z() >= 0 && x.z() <= 0.25; },
       2.5 * 1 * 0.25},
      {"sphere", "{type: sphere, centre: [0.5, 0, -0.5], radius: 1.2}",
       [](const Vec3& x) { return (x - Vec3(0.5, 0, -0.5)).norm() <= 1.2; }, 4.0 / 3 * kPi * std::pow(1.2, 3)},
      {"cylinder", "{type: cylinder, point: [0, 0, 0], axis: [0, 0, 2], r_max: 1.5, axial_min: -1, axial_max: 0.5}",
       [](const Vec3& x) { return std::hypot(x.x(), x.y()) <= 1.5 && x.z() >= -1 && x.z() <= 0.5; },
       kPi * 1.5 * 1.5 * 1.5},
      {"cylinder shell sector",
       "{type: cylinder, point: [0, 0, 0.2], axis: [0, 0, 1], r_min: 0.5, r_max: 1.8, axial_min: -1, axial_max: 1, "
       "start_angle: 30 deg, end_angle: 250 deg}",
       [](const Vec3& x) {
         const double rho = std::hypot(x.x(), x.y()), a = polarAngle(x.x(), x.y());
         return rho >= 0.5 && rho <= 1.8 && x.z() >= -0.8 && x.z() <= 1.2 && a >= kPi / 6 && a <= 250 * kPi / 180;
       },
       (220.0 / 360) * kPi * (1.8 * 1.8 - 0.5 * 0.5) * 2},
      {"cylinder sector across angle zero, axis along x",  // angle zero: +y; from 300 deg to 400 deg (= 40 deg)
       "{type: cylinder, point: [0, 0, 0], axis: [1, 0, 0], r_max: 1.5, axial_min: -1.5, axial_max: 1.5, "
       "start_angle: 300 deg, end_angle: 400 deg}",
       [](const Vec3& x) {
         const double a = polarAngle(x.y(), x.z());  // about x: from +y towards +z
         return std::hypot(x.y(), x.z()) <= 1.5 && std::abs(x.x()) <= 1.5 && (a >= 300 * kPi / 180 || a <= 40 * kPi / 180);
       },
       (100.0 / 360) * kPi * 1.5 * 1.5 * 3},
      {"half_space along an axis", "{type: half_space, point: [0, 0, 0.5], normal: [0, 0, 1]}",
       [](const Vec3& x) { return x.z() <= 0.5; }, 4 * 4 * 2.5},
      {"half_space oblique", "{type: half_space, point: [1, 1, 1], normal: [1, 1, 1]}",
       [](const Vec3& x) { return x.x() + x.y() + x.z() <= 3; },
       // The domain less the corner tetrahedron x + y + z > 3 (legs of 3 from the corner [2, 2, 2]).
       64 - 27.0 / 6},
      {"intersection: half a ball",
       "{type: intersection, regions: [{type: sphere, centre: [0, 0, 0], radius: 1.5}, "
       "{type: half_space, point: [0, 0, 0], normal: [0, 0, -1]}]}",
       [](const Vec3& x) { return x.norm() <= 1.5 && x.z() >= 0; }, 2.0 / 3 * kPi * std::pow(1.5, 3)},
      {"union: a lens counted once",
       "{type: union, regions: [{type: sphere, centre: [-0.5, 0, 0], radius: 1}, {type: sphere, centre: [0.5, 0, 0], radius: 1}]}",
       [](const Vec3& x) { return (x - Vec3(-0.5, 0, 0)).norm() <= 1 || (x - Vec3(0.5, 0, 0)).norm() <= 1; },
       2 * 4.0 / 3 * kPi - lens},
      {"union of apart boxes (analytic)",
       "{type: union, regions: [{type: box, min: [-2, -2, -2], max: [-1, -1, -1]}, {type: box, min: [0, 0, 0], max: [1, 2, 2]}]}",
       [](const Vec3& x) { return (x.array() <= -1).all() || ((x.array() >= 0).all() && x.x() <= 1); }, 1 + 4},
      {"complement of a ball", "{type: complement, region: {type: sphere, centre: [0, 0, 0], radius: 1}}",
       [](const Vec3& x) { return x.norm() > 1; }, 64 - 4.0 / 3 * kPi},
      {"complement of a bare box", "{type: complement, region: {min: [-2, -2, -2], max: [2, 2, 0]}}",
       [](const Vec3& x) { return x.z() > 0; }, 32},
      {"nested: a ring of a tube without a slab",
       "{type: intersection, regions: [{type: cylinder, point: [0, 0, 0], axis: [0, 1, 0], r_min: 1, r_max: 1.5, "
       "axial_min: -1, axial_max: 1}, {type: complement, region: {type: box, min: [-2, -0.25, -2], max: [2, 0.25, 2]}}]}",
       [](const Vec3& x) {
         const double rho = std::hypot(x.x(), x.z());
         return rho >= 1 && rho <= 1.5 && std::abs(x.y()) <= 1 && std::abs(x.y()) > 0.25;
       },
       kPi * (1.5 * 1.5 - 1) * 1.5},
  };
}

}  // namespace

// Point by point: the region's membership is the definition written again here, on 200,000 random points of
// the domain (points within 1e-9 of a surface are skipped: round-off decides those).
TEST(Regions, MembershipMatchesTheGeometryPointByPoint) {
  for (const auto& ref : references()) {
    const auto region = regionFrom(ref.yaml);
    std::mt19937_64 rng(7);
    int disagree = 0, inside = 0;
    for (int k = 0; k < 200'000; ++k) {
      const Vec3 x = uniformIn(kDomain, rng);
      if (std::abs(region->signedDistance(x)) < 1e-9) continue;
      const bool expected = ref.inside(x);
      inside += expected;
      disagree += region->contains(x) != expected;
    }
    EXPECT_EQ(disagree, 0) << ref.name;
    EXPECT_GT(inside, 1000) << ref.name << ": the test points must reach the region";
  }
}

// Volumes: the region's own (analytic, or its Monte Carlo estimate within 4 of its stated standard errors)
// and an independent Monte Carlo count of contains() over the domain, both against the formula. The count
// uses n = 400,000 points: its binomial standard error is 64 sqrt(p (1 - p) / n) m^3 (at most 0.05 m^3 here);
// the tolerance is 4 of them.
TEST(Regions, VolumesAgreeWithFormulasAndAMonteCarloCount) {
  for (const auto& ref : references()) {
    const auto region = regionFrom(ref.yaml);
    const RegionVolume& v = region->volume();
    if (v.exact()) {
      EXPECT_NEAR(v.value, ref.volume, 1e-12 * ref.volume) << ref.name << " (analytic)";
    } else {
      EXPECT_EQ(v.samples, Region::kVolumeSamples) << ref.name;
      // The stated error is the binomial one of the estimate itself.
      const double boxVolume = region->bounds().size().prod(), p = v.value / boxVolume;
      EXPECT_NEAR(v.standardError, boxVolume * std::sqrt(p * (1 - p) / static_cast<double>(v.samples)), 1e-12)
          << ref.name;
      EXPECT_NEAR(v.value, ref.volume, 4 * v.standardError) << ref.name << " (Monte Carlo)";
    }
    constexpr int n = 400'000;
    std::mt19937_64 rng(11);
    int hits = 0;
    for (int k = 0; k < n; ++k) hits += region->contains(uniformIn(kDomain, rng));
    const double p = static_cast<double>(hits) / n, domain = kDomain.size().prod();
    EXPECT_NEAR(domain * p, ref.volume, 4 * domain * std::sqrt(p * (1 - p) / n)) << ref.name << " (count)";
    // The bounds hold the whole region.
    std::mt19937_64 again(13);
    for (int k = 0; k < 20'000; ++k) {
      const Vec3 x = uniformIn(kDomain, again);
      if (ref.inside(x)) EXPECT_TRUE(region->bounds().contains(x)) << ref.name;
    }
  }
}

// The signed distance proves a sphere inside: whenever signedDistance(x) <= -r (r = 0.1), 64 points on the
// sphere of radius r about x are all inside; for box, sphere and half-space it is the exact distance.
TEST(Regions, SignedDistanceNeverOverstatesTheDepth) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> gauss;
  for (const auto& ref : references()) {
    const auto region = regionFrom(ref.yaml);
    int proven = 0;
    for (int k = 0; k < 5000; ++k) {
      const Vec3 x = uniformIn(kDomain, rng);
      const double r = 0.1;
      if (region->signedDistance(x) > -r) continue;
      ++proven;
      for (int j = 0; j < 64; ++j) {
        const Vec3 u = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        ASSERT_TRUE(ref.inside(x + r * u)) << ref.name << " at " << x.transpose();
      }
    }
    EXPECT_GT(proven, 10) << ref.name;
  }
  const auto ball = regionFrom("{type: sphere, centre: [0, 0, 0], radius: 1}");
  EXPECT_DOUBLE_EQ(ball->signedDistance(Vec3(0.25, 0, 0)), -0.75);
  EXPECT_DOUBLE_EQ(ball->signedDistance(Vec3(0, 3, 0)), 2);
  const auto box = regionFrom("{min: [0, 0, 0], max: [1, 2, 3]}");
  EXPECT_DOUBLE_EQ(box->signedDistance(Vec3(0.5, 0.4, 1)), -0.4);
  EXPECT_DOUBLE_EQ(box->signedDistance(Vec3(2, 3, 3)), std::sqrt(2.0));
  const auto half = regionFrom("{type: half_space, point: [0, 0, 1], normal: [0, 3, 4]}");
  EXPECT_DOUBLE_EQ(half->signedDistance(Vec3(0, 0, 0)), -0.8);
}

// Sampling is uniform: 200,000 points of a hollow cylinder sector in 4 x 4 x 4 cells of equal volume (equal
// steps of r^2, of angle and of z) have a chi-square with 63 degrees of freedom (mean 63, standard deviation
// 11.2); the bound 63 + 6 x 11.2 fails a uniform sampler with a probability below 1e-6. A union, whose volume is
// a Monte Carlo estimate, is checked by its mean: the centroid of two overlapping unit balls is their midpoint,
// and each coordinate's mean has a standard error below 1 / sqrt(n).
TEST(Regions, SamplingIsUniform) {
  const auto shell = regionFrom(
      "{type: cylinder, point: [0, 0, 0], axis: [0, 0, 1], r_min: 0.5, r_max: 1.5, axial_min: 0, axial_max: 1, "
      "start_angle: 0, end_angle: 90 deg}");
  std::mt19937_64 rng(19);
  constexpr int n = 200'000, cells = 64;
  std::vector<int> counts(cells, 0);
  for (int k = 0; k < n; ++k) {
    const Vec3 x = shell->sample(rng);
    ASSERT_TRUE(shell->contains(x));
    const double r2 = x.head<2>().squaredNorm(), a = polarAngle(x.x(), x.y());
    const int i = std::min(3, static_cast<int>((r2 - 0.25) / (2.25 - 0.25) * 4));
    const int j = std::min(3, static_cast<int>(a / (kPi / 2) * 4));
    const int l = std::min(3, static_cast<int>(x.z() * 4));
    ++counts[(i * 4 + j) * 4 + l];
  }
  double chi2 = 0;
  const double expected = static_cast<double>(n) / cells;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  std::printf("[reference] hollow sector sampling: chi-square %.1f with 63 degrees of freedom\n", chi2);
  EXPECT_LT(chi2, 63 + 6 * std::sqrt(2 * 63.0));

  const auto lens = regionFrom(
      "{type: union, regions: [{type: sphere, centre: [-0.5, 1, 0], radius: 1}, {type: sphere, centre: [0.5, 1, 0], radius: 1}]}");
  Vec3 mean = Vec3::Zero();
  for (int k = 0; k < n; ++k) mean += lens->sample(rng) / n;
  EXPECT_LT((mean - Vec3(0, 1, 0)).cwiseAbs().maxCoeff(), 4 / std::sqrt(double(n)));
}

// A region that fills almost none of its bounds is refused with a message, quickly, instead of a sampling loop
// that would run for hours.
TEST(Regions, AThinRegionIsRefusedForSamplingNotAHang) {
  const auto thin = regionFrom("{type: cylinder, point: [0, 0, 0], axis: [0, 0, 1], r_min: 0.99999, r_max: 1, "
                               "axial_min: 0, axial_max: 1}");
  EXPECT_LT(thin->fractionOfBounds(), Region::kSmallestFraction);
  std::mt19937_64 rng(23);
  const auto start = std::chrono::steady_clock::now();
  try {
    thin->sample(rng);
    FAIL() << "a region filling 1.6e-5 of its bounds must be refused";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("too little to draw points in it by rejection"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:1:"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(Regions, BadInputNamesFileLineAndKey) {
  EXPECT_NE(errorOf("{type: sphere, centre: [0, 0, 0], radius: -1}")
                .find("test.yaml:1:51: 'radius' in region 'sphere' is out of range: -1 (m) is not > 0"),
            std::string::npos)
      << errorOf("{type: sphere, centre: [0, 0, 0], radius: -1}");
  const std::string radial = errorOf("{type: cylinder, point: [0, 0, 0], axis: [0, 0, 1], r_min: 2, r_max: 1, axial_min: 0, axial_max: 1}");
  EXPECT_NE(radial.find("test.yaml:1:68: 'r_min' (2 m) of a cylinder region must be below 'r_max' (1 m)"),
            std::string::npos)
      << radial;
  EXPECT_NE(errorOf("{type: cylinder, point: [0, 0, 0], axis: [0, 0, 0], r_max: 1, axial_min: 0, axial_max: 1}")
                .find("'axis' of a cylinder region must not be zero"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: cylinder, point: [0, 0, 0], axis: [0, 0, 1], r_max: 1, axial_min: 0, axial_max: 1, "
                    "start_angle: 90 deg, end_angle: 45 deg}")
                .find("must turn by more than 0 and at most 360 deg, got -45 deg"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: spere, centre: [0, 0, 0], radius: 1}").find("unknown region type 'spere'; did you mean 'sphere'?"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: half_space, point: [0, 0, 5], normal: [0, 0, -1]}")
                .find("the half_space region does not meet the simulation domain"),
            std::string::npos);
  // Empty intersections: bounds apart (found from the bounds), and bounds overlapping but the balls apart
  // (found by the Monte Carlo volume at build time).
  const std::string apart = errorOf("{type: intersection, regions: [{type: box, min: [0, 0, 0], max: [1, 1, 1]}, "
                                    "{type: sphere, centre: [-1, -1, -1], radius: 0.5}]}");
  EXPECT_NE(apart.find("test.yaml:1:85: the intersection is empty: region 2"), std::string::npos) << apart;
  const std::string corners = errorOf("{type: intersection, regions: [{type: sphere, centre: [0, 0, 0], radius: 1}, "
                                      "{type: sphere, centre: [1.9, 1.9, 1.9], radius: 1.2}]}");
  EXPECT_NE(corners.find("the intersection is empty: none of 1000000 random points"), std::string::npos) << corners;
  EXPECT_NE(errorOf("{type: complement, region: {min: [-3, -3, -3], max: [3, 3, 3]}}").find("the complement is empty"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: union, regions: [{type: sphere, centre: [0, 0, 0], radius: 1}]}")
                .find("a union needs at least two regions"),
            std::string::npos);
}
