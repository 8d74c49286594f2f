// Insertion during the run at a rate (number or mass), mixtures, size distributions, and outflow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
std::string pourCase(const std::string& rate, const std::string& radius, const std::string& extra = "") {
  return "simulation: {end_time: 1, time_step: 2e-5, gravity: [0, 0, -9.81], outside_domain: warn, "
         "domain: {min: [0, 0, -0.5], max: [0.1, 0.1, 0.1]}}\n"
         "species: [{name: a, density: 2500}, {name: b, density: 5000}]\n"
         "contact_laws: [{normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3}}]\n"
         "particles:\n"
         "  - {type: rate_box, species: [a, b], fractions: [3, 1], radius: " + radius + ", " + rate +
         ", region: {min: [0, 0, 0.05], max: [0.1, 0.1, 0.1]}}\n"
         "boundaries: [{type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, -0.2]}}]\n" + extra;
}
}  // namespace

TEST(RateInsertion, NumberRateAndOutflowKeepCount) {
  RunPlan plan = test::planFromYaml("rate_number", pourCase("rate: 2000", "1 mm"));
  Simulation& s = *plan.simulation;
  EXPECT_EQ(s.particles().owned(), 0u);
  for (int i = 0; i < 15000; ++i) s.step();  // 0.3 s: particles fall 0.25 m within about 0.23 s
  EXPECT_NEAR(static_cast<double>(s.inserted()), 2000 * 0.3, 1.0);
  EXPECT_GT(s.removed(), 0u) << "the first particles must have left through the outflow";
  EXPECT_EQ(s.particles().owned(), s.inserted() - s.removed());
  for (std::size_t i = 0; i < s.particles().owned(); ++i) EXPECT_GT(s.particles().position[i].z(), -0.2);
}

TEST(RateInsertion, MassRateAndMixtureFractions) {
  RunPlan plan = test::planFromYaml("rate_mass", pourCase("mass_rate: 0.1", "{type: discrete, values: [1 mm, 2 mm], weights: [1, 1]}"));
  Simulation& s = *plan.simulation;
  for (int i = 0; i < 5000; ++i) s.step();  // 0.1 s, nothing reaches the outflow yet
  ASSERT_EQ(s.removed(), 0u);
  double mass = 0;
  std::map<int, int> bySpecies;
  std::map<double, int> byRadius;
  for (std::size_t i = 0; i < s.particles().owned(); ++i) {
    mass += s.particles().mass(i);
    ++bySpecies[s.particles().species[i]];
    ++byRadius[s.particles().radius[i]];
  }
  // Inserted mass follows the rate to within the mass of the largest particle (5000 kg/m^3, 2 mm).
  const double largest = 5000 * 4.0 / 3.0 * std::numbers::pi * std::pow(2e-3, 3);
  EXPECT_NEAR(mass, 0.1 * 0.1, largest);
  ASSERT_GT(s.particles().owned(), 40u);
  // Fractions 3:1 by number, and equal weights of the two radii: binomial spread of a few tens of draws.
  const double n = static_cast<double>(s.particles().owned());
  EXPECT_NEAR(bySpecies[0] / n, 0.75, 4 * std::sqrt(0.75 * 0.25 / n));
  EXPECT_EQ(byRadius.size(), 2u);
}

TEST(RateInsertion, InsertedParticlesNeverOverlap) {
  RunPlan plan = test::planFromYaml("rate_dense", pourCase("rate: 20000", "{type: normal, mean: 1.5 mm, std: 0.3 mm}"));
  Simulation& s = *plan.simulation;
  for (int i = 0; i < 500; ++i) s.step();
  ASSERT_GT(s.particles().owned(), 100u);
  EXPECT_LT(s.largestOverlap().relative, 0.05);  // only the small overlaps of real contacts
}

// Fuzzing finding F1 (fuzz-findings.md): a huge rate with an outflow once built up an endless debt, paid by
// brute-force placement (O(N) per trial). Now the debt is capped at the region's capacity and trials look up a
// cell grid: each step places particles until 1000 trials in a row fail, never more than random close
// packing (64%) of the region could hold, and takes milliseconds.
TEST(RateInsertion, AHugeRateWithAnOutflowFillsTheRegionOnceAndGoesOn) {
  RunPlan plan = test::planFromYaml("huge_rate",
                                    "simulation: {end_time: 1, domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}\n"
                                    "species: [{name: glass, density: 2500}]\n"
                                    "contact_laws:\n  - normal: {type: linear_spring_dashpot, stiffness: 1000}\n"
                                    "particles:\n  - {type: rate_box, species: glass, rate: 1e15, radius: 4 mm, "
                                    "region: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}\n"
                                    "boundaries:\n  - {type: delete_box, region: {min: [0, 0, 0], max: [0.001, 0.001, 0.001]}}\n");
  Simulation& s = *plan.simulation;
  s.step();
  const double sphere = 4.0 / 3.0 * std::numbers::pi * std::pow(4e-3, 3), region = 1e-3;
  const double filled = static_cast<double>(s.particles().owned()) * sphere / region;
  std::printf("[reference] one step of rate 1e15: %zu particles, %.1f%% of the region\n", s.particles().owned(), 100 * filled);
  EXPECT_GT(filled, 0.1);  // hundreds in the first step: the rate is honoured as far as there is room
  for (int k = 0; k < 20; ++k) s.step();
  EXPECT_LT(static_cast<double>(s.particles().owned()) * sphere / region, 0.64);
}
