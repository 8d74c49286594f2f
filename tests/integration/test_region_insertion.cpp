// Insertion into regions (random, lattice, rate), mixtures by volume fraction, and deletion in a region, through
// whole cases as `dpmapp run` builds them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "../mean_radius_cubed.hpp"
#include "case_helpers.hpp"

using namespace dpm;

namespace {

constexpr double kPi = std::numbers::pi;

std::string caseWith(const std::string& particles, const std::string& extra = "",
                     const std::string& domain = "{min: [0, 0, 0], max: [0.1, 0.1, 0.1]}") {
  return "simulation: {end_time: 1, time_step: 1e-5, gravity: [0, 0, 0], domain: " + domain + "}\n"
         "species: [{name: a, density: 2500}, {name: b, density: 5000}, {name: c, density: 1000}]\n"
         "contact_laws: [{normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3}}]\n"
         "particles:\n  - " + particles + "\n" + extra;
}

std::vector<Vec3> positions(const Simulation& s) {
  const auto& p = s.particles();
  return {p.position.begin(), p.position.begin() + static_cast<std::ptrdiff_t>(p.owned())};
}

// Every particle wholly inside: 200 points on its surface satisfy `inside` (the region written again here).
void expectWhollyInside(const Simulation& s, const std::function<bool(const Vec3&)>& inside) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.owned(); ++i)
    for (int k = 0; k < 200; ++k) {
      const Vec3 u = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
      ASSERT_TRUE(inside(p.position[i] + p.radius[i] * u)) << "particle " << i << " at " << p.position[i].transpose();
    }
}

}  // namespace

// The box keys of before regions, a typed box and an intersection of boxes (which is a box) place the same
// particles, bit for bit.
TEST(RegionInsertion, BareBoxTypedBoxAndBoxIntersectionGiveTheSameParticles) {
  const std::string common = "{type: random_box, species: [a, b], fractions: [3, 1], count: 200, "
                             "radius: {type: uniform, min: 1 mm, max: 2 mm}, random_velocity: 0.1, region: ";
  const auto bare = test::planFromYaml("box_bare", caseWith(common + "{min: [0.01, 0, 0], max: [0.09, 0.1, 0.05]}}"));
  const auto typed = test::planFromYaml("box_typed", caseWith(common + "{type: box, min: [0.01, 0, 0], max: [0.09, 0.1, 0.05]}}"));
  const auto meet = test::planFromYaml(
      "box_meet", caseWith(common + "{type: intersection, regions: [{type: box, min: [0.01, 0, 0], max: [0.1, 0.1, 0.05]}, "
                                    "{type: box, min: [0, 0, 0], max: [0.09, 0.1, 0.08]}]}}"));
  ASSERT_EQ(bare.simulation->particles().owned(), 200u);
  EXPECT_EQ(positions(*bare.simulation), positions(*typed.simulation));
  EXPECT_EQ(positions(*bare.simulation), positions(*meet.simulation));
  EXPECT_EQ(bare.simulation->particles().velocity, typed.simulation->particles().velocity);
}

// Random placement into a hollow cylinder sector (r 10..45 mm, 0..270 deg, z 10..90 mm): every particle lies
// wholly inside, and the centres fill the sector evenly: the share in the first 135 deg is half (binomial,
// 4 standard errors).
TEST(RegionInsertion, RandomParticlesLieWhollyInsideACylinderSector) {
  const auto plan = test::planFromYaml(
      "sector_random",
      caseWith("{type: random_box, species: a, count: 400, radius: 2 mm, region: {type: cylinder, point: [0.05, 0.05, 0], "
               "axis: [0, 0, 1], r_min: 10 mm, r_max: 45 mm, axial_min: 10 mm, axial_max: 90 mm, start_angle: 0, "
               "end_angle: 270 deg}}"));
  const Simulation& s = *plan.simulation;
  ASSERT_EQ(s.particles().owned(), 400u);
  const auto inside = [](const Vec3& x) {
    const double u = x.x() - 0.05, w = x.y() - 0.05, rho = std::hypot(u, w);
    double a = std::atan2(w, u);
    if (a < 0) a += 2 * kPi;
    return rho >= 0.01 && rho <= 0.045 && x.z() >= 0.01 && x.z() <= 0.09 && a <= 1.5 * kPi;
  };
  expectWhollyInside(s, inside);
  int firstHalf = 0;
  for (const Vec3& x : positions(s)) {
    double a = std::atan2(x.y() - 0.05, x.x() - 0.05);
    firstHalf += (a < 0 ? a + 2 * kPi : a) < 0.75 * kPi;
  }
  EXPECT_NEAR(firstHalf / 400.0, 0.5, 4 * std::sqrt(0.25 / 400));
}

// A lattice in a ball keeps exactly the sites of its bounds' lattice where a particle of the largest radius
// (1.5 mm) lies wholly inside, counted here independently.
TEST(RegionInsertion, LatticeInABallKeepsTheSitesWithRoom) {
  const auto plan = test::planFromYaml(
      "ball_lattice", caseWith("{type: lattice, species: a, spacing: 4 mm, radius: {type: uniform, min: 1 mm, max: 1.5 mm}, "
                               "region: {type: sphere, centre: [0.05, 0.05, 0.05], radius: 0.04}}"));
  const Vec3 centre(0.05, 0.05, 0.05), corner = centre.array() - 0.04;
  long expected = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k)
        expected += (corner + 0.004 * Vec3(i + 0.5, j + 0.5, k + 0.5) - centre).norm() <= 0.04 - 1.5e-3;
  std::printf("[reference] lattice in a ball: %ld sites of 8000 (%.1f%%; ball/cube = %.1f%%)\n", expected,
              100 * expected / 8000.0, 100 * kPi / 6);
  EXPECT_EQ(static_cast<long>(plan.simulation->particles().owned()), expected);
  expectWhollyInside(*plan.simulation, [&](const Vec3& x) { return (x - centre).norm() <= 0.04; });
}

// Rate insertion into half a ball (an intersection with a half-space): the rate is honoured and every
// particle appears wholly inside.
TEST(RegionInsertion, RateInsertionIntoHalfABall) {
  RunPlan plan = test::planFromYaml(
      "half_ball_rate",
      caseWith("{type: rate_box, species: a, rate: 20000, radius: 1 mm, region: {type: intersection, regions: ["
               "{type: sphere, centre: [0.05, 0.05, 0.05], radius: 0.03}, {type: half_space, point: [0.05, 0.05, 0.05], "
               "normal: [0, 0, -1]}]}}"));
  Simulation& s = *plan.simulation;
  for (int i = 0; i < 1000; ++i) s.step();  // 0.01 s, no gravity: the particles stay where they appeared
  EXPECT_NEAR(static_cast<double>(s.particles().owned()), 20000 * 0.01, 1.0);
  expectWhollyInside(s, [](const Vec3& x) { return (x - Vec3(0.05, 0.05, 0.05)).norm() <= 0.03 && x.z() >= 0.05; });
}

TEST(RegionInsertion, RegionsThatCannotHoldTheParticlesAreRefused) {
  const auto errorOf = [](const std::string& name, const std::string& particles) -> std::string {
    try {
      test::planFromYaml(name, caseWith(particles));
    } catch (const CaseError& e) {
      return e.what();
    }
    return "";
  };
  const std::string outside = errorOf("ball_outside", "{type: random_box, species: a, count: 1, radius: 1 mm, "
                                                      "region: {type: sphere, centre: [0.05, 0.05, 0.05], radius: 0.06}}");
  EXPECT_NE(outside.find("the region's bounding box [-0.01, -0.01, -0.01] to [0.11, 0.11, 0.11] m reaches outside the domain"),
            std::string::npos)
      << outside;
  const std::string thin = errorOf("thin_shell", "{type: random_box, species: a, count: 1, radius: 2 mm, region: {type: cylinder, "
                                                 "point: [0.05, 0.05, 0], axis: [0, 0, 1], r_min: 40 mm, r_max: 43 mm, "
                                                 "axial_min: 0, axial_max: 0.1}}");
  EXPECT_NE(thin.find("no particle of radius 0.002 m fits wholly inside the region"), std::string::npos) << thin;
  const std::string lattice = errorOf("thin_lattice", "{type: lattice, species: a, spacing: 4 mm, radius: 1 mm, region: "
                                                      "{type: cylinder, point: [0.05, 0.05, 0], axis: [0, 0, 1], r_min: 40 mm, "
                                                      "r_max: 41 mm, axial_min: 0, axial_max: 0.1}}");
  EXPECT_NE(lattice.find("no lattice site of the region has room for a whole particle"), std::string::npos) << lattice;
}

namespace {

using test::meanRadiusCubed;

// E[r^3] of each size distribution the tests use, by Simpson's rule on its (truncated) density.
double uniformCubed(double a, double b) { return meanRadiusCubed([](double) { return 1.0; }, a, b); }
double normalCubed(double mean, double sd) {
  return meanRadiusCubed([&](double r) { return std::exp(-0.5 * std::pow((r - mean) / sd, 2)); }, mean - 3 * sd, mean + 3 * sd);
}
double logNormalCubed(double median, double sigma) {
  const double mu = std::log(median);
  return meanRadiusCubed([&](double r) { return std::exp(-0.5 * std::pow((std::log(r) - mu) / sigma, 2)) / r; },
                   std::exp(mu - 3 * sigma), std::exp(mu + 3 * sigma));
}

// A lattice of 288,000 sites with two species by volume fractions 0.4 / 0.6: the solid volume of each is its
// target share of the total to within 1% (relative), and the count of each its derived number fraction to 4
// binomial standard errors. The number fractions follow from E[r^3] of each distribution (Simpson's rule above,
// independent of the closed forms in the code). The shares' standard errors, from the multinomial spread of
// the counts, are 0.15-0.25% (printed): 1% is 4 to 7 of them.
void expectVolumeFractions(const std::string& name, const std::string& radii, const std::vector<double>& meanCubedRadius) {
  const std::vector<double> target{0.4, 0.6};
  const std::string particles = "{type: lattice, species: [a, b], fractions_by: volume, fractions: [0.4, 0.6], "
                                "spacing: 3.4 mm, radii: " + radii + ", region: {min: [0, 0, 0], max: [0.2045, 0.2045, 0.2725]}}";
  RunPlan plan = test::planFromYaml(name, caseWith(particles, "", "{min: [0, 0, 0], max: [0.2045, 0.2045, 0.2725]}"));
  const auto& p = plan.simulation->particles();
  ASSERT_EQ(p.owned(), 60u * 60u * 80u);
  std::vector<double> number(2);
  double sum = 0;
  for (int k = 0; k < 2; ++k) sum += number[k] = target[k] / meanCubedRadius[k];
  for (double& f : number) f /= sum;

  std::vector<double> volume(2, 0), count(2, 0);
  double total = 0;
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const double v = 4.0 / 3.0 * kPi * std::pow(p.radius[i], 3);
    volume[static_cast<std::size_t>(p.species[i])] += v;
    count[static_cast<std::size_t>(p.species[i])] += 1;
    total += v;
  }
  const double n = static_cast<double>(p.owned());
  for (int k = 0; k < 2; ++k) {
    const double share = volume[k] / total;
    // d(share)/d(number fraction) = s (1 - s) / (f (1 - f)) for two species (the delta method).
    const double f = number[k], s = target[k];
    const double se = std::sqrt(f * (1 - f) / n) * s * (1 - s) / (f * (1 - f));
    std::printf("[reference] %s species %d: volume share %.5f (target %.1f, %+.2f%%; standard error %.2f%%), "
                "number fraction %.5f (derived %.5f)\n",
                name.c_str(), k, share, s, 100 * (share / s - 1), 100 * se / s, count[k] / n, f);
    EXPECT_NEAR(share, s, 0.01 * s) << name << " species " << k;
    EXPECT_NEAR(count[k] / n, f, 4 * std::sqrt(f * (1 - f) / n)) << name << " species " << k;
  }
  // The total against the analytic expectation: sites times the mixture's mean particle volume.
  const double expected = n * 4.0 / 3.0 * kPi * (number[0] * meanCubedRadius[0] + number[1] * meanCubedRadius[1]);
  EXPECT_NEAR(total, expected, 0.01 * expected) << name;
}

}  // namespace

TEST(Mixture, VolumeFractionsHoldWithinOnePercent) {
  expectVolumeFractions("uniform_normal",
                        "[{type: uniform, min: 0.8 mm, max: 1.2 mm}, {type: normal, mean: 1.2 mm, std: 0.15 mm}]",
                        {uniformCubed(0.8e-3, 1.2e-3), normalCubed(1.2e-3, 0.15e-3)});
  expectVolumeFractions("lognormal_constant", "[{type: log_normal, median: 0.9 mm, sigma: 0.2}, 1 mm]",
                        {logNormalCubed(0.9e-3, 0.2), 1e-9});
}

// Particles falling through a ball-shaped outflow are removed as their centres enter it, and the energy they
// carry is booked as removed: in free fall (no contacts) nothing is dissipated.
TEST(DeleteRegion, RemovesParticlesEnteringABallAndBooksTheirEnergy) {
  const std::string yaml =
      "simulation: {end_time: 1, time_step: 1e-4, gravity: [0, 0, -9.81], domain: {min: [0, 0, -0.2], max: [0.1, 0.1, 0.1]}}\n"
      "species: [{name: a, density: 2500}]\n"
      "contact_laws: [{normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3}}]\n"
      "particles: [{type: lattice, species: a, spacing: 10 mm, radius: 2 mm, region: {min: [0, 0, 0.05], max: [0.1, 0.1, 0.1]}}]\n"
      "boundaries: [{type: delete_box, region: {type: sphere, centre: [0.05, 0.05, -0.05], radius: 0.04}}]\n";
  RunPlan plan = test::planFromYaml("ball_outflow", yaml);
  Simulation& s = *plan.simulation;
  const Vec3 centre(0.05, 0.05, -0.05);
  const std::size_t start = s.particles().owned();
  for (int i = 0; i < 1500; ++i) {  // 0.15 s: a fall of 0.11 m
    s.step();
    for (const Vec3& x : positions(s)) ASSERT_GT((x - centre).norm(), 0.04) << "a centre inside the outflow at step " << i;
  }
  // Expected: the columns over the ball whose particles have fallen below the ball's top at their distance from
  // its axis, leaving out those within 1 mm of it (their step decides).
  const double drop = 0.5 * 9.81 * 0.15 * 0.15;
  long sure = 0, unsure = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 5; ++k) {
        const Vec3 x0(0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.055 + 0.01 * k);
        const double rho2 = std::pow(x0.x() - 0.05, 2) + std::pow(x0.y() - 0.05, 2);
        if (rho2 >= 0.04 * 0.04) continue;
        const double gap = (x0.z() - drop) - (centre.z() + std::sqrt(0.04 * 0.04 - rho2));
        if (std::abs(gap) < 1e-3) ++unsure;
        else sure += gap < 0;
      }
  std::printf("[reference] ball outflow: %zu removed (expected %ld, %ld undecided)\n", s.removed(), sure, unsure);
  EXPECT_GE(static_cast<long>(s.removed()), sure);
  EXPECT_LE(static_cast<long>(s.removed()), sure + unsure);
  EXPECT_GT(sure, 20);
  EXPECT_EQ(s.particles().owned(), start - s.removed());
  // Nothing is dissipated but for the bookkeeping's own error: the engine books a removal after the drift, at
  // the half-step velocity, which misses up to m g v dt / 2 per particle (v at most g t). Unbooked, the
  // removed particles' whole energy (about 0.011 J, 500 times this bound) would show here.
  const EnergyBalance e = s.energyBalance();
  const double mass = 2500 * 4.0 / 3.0 * kPi * std::pow(2e-3, 3);
  const double bound = static_cast<double>(s.removed()) * mass * 9.81 * (9.81 * 0.15) * 1e-4 / 2;
  EXPECT_GT(std::abs(e.removed), 100 * bound);
  EXPECT_NEAR(e.dissipated(), 0.0, bound) << "removed " << e.removed;
}
