// simulation.outside_domain: a particle whose centre leaves the domain across a face that is not periodic is
// deleted (default), kept (warn) or stops the run (stop). Reference: free fall from rest at heights h_i with no
// contacts conserves m g h_i (velocity Verlet integrates constant gravity exactly in position; its energy errs by
// O(g^2 dt^2) per particle), so the energy the deletions carry out is sum m_i g h_i, with the potential -m g.x
// measured from z = 0, the floor of the domain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
constexpr double kG = 9.81, kRadius = 1e-3, kDensity = 2500;
constexpr double kHeights[] = {0.004, 0.009, 0.013, 0.018};

std::string fallCase(const std::string& policy, bool periodicX = false) {
  std::string text = "simulation: {end_time: 0.2 s, time_step: 1e-5 s, gravity: [0, 0, -9.81], outside_domain: " + policy +
                     ", domain: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}\n"
                     "species: [{name: g, density: 2500}]\n"
                     "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 0.5, damping: 0}}]\n"
                     "particles:\n";
  for (int i = 0; i < 4; ++i)
    text += "  - {type: particle, species: g, radius: 1 mm, position: [" + std::to_string(0.003 + 0.004 * i) +
            ", 0.01, " + std::to_string(kHeights[i]) + "]" + (periodicX ? ", velocity: [0.4, 0, 0]" : "") + "}\n";
  if (periodicX) text += "boundaries: [{type: periodic, axis: x}]\n";
  return text;
}

void runUntil(Simulation& s, double t) {
  while (s.time() < t) s.step();
}
}  // namespace

TEST(OutsideDomain, DeletedParticlesCarryOutTheirFreeFallEnergy) {
  RunPlan plan = test::planFromYaml("fall_delete", fallCase("delete"));
  Simulation& s = *plan.simulation;
  const double mass = kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  double expected = 0;
  for (double h : kHeights) expected += mass * kG * h;
  runUntil(s, 0.1);  // the highest falls 18 mm in 61 ms
  EXPECT_EQ(s.particles().owned(), 0u);
  EXPECT_EQ(s.leftDomain(), 4u);
  EXPECT_EQ(s.removed(), 4u);
  const EnergyBalance e = s.energyBalance();
  EXPECT_NEAR(e.removed / expected, 1, 1e-3) << "the energy carried out: m g h each";
  EXPECT_NEAR(e.dissipated(), 0, 1e-3 * expected) << "no contacts: nothing is dissipated";
}

TEST(OutsideDomain, WarnKeepsThemAndCountsThem) {
  RunPlan plan = test::planFromYaml("fall_warn", fallCase("warn"));
  Simulation& s = *plan.simulation;
  runUntil(s, 0.1);
  EXPECT_EQ(s.particles().owned(), 4u);
  EXPECT_EQ(s.outsideDomainNow(), 4u);
  EXPECT_EQ(s.leftDomain(), 0u);
  EXPECT_LT(s.particles().position[0].z(), -0.03);  // still falling: z = h - g t^2 / 2
}

TEST(OutsideDomain, StopFailsTheRunNamingTheParticle) {
  RunPlan plan = test::planFromYaml("fall_stop", fallCase("stop"));
  Simulation& s = *plan.simulation;
  try {
    runUntil(s, 0.1);
    FAIL() << "the run went on";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 0 left the domain"), std::string::npos) << e.what();  // lowest
  }
  // It stopped within a rebuild of the exit: at most half a skin below the floor, which the first falls to at
  // t = sqrt(2 h / g) = 28.6 ms.
  EXPECT_LT(s.time(), std::sqrt(2 * (kHeights[0] + 0.5e-3) / kG) + 2e-3);
}

TEST(OutsideDomain, PeriodicFacesWrapInsteadOfDeleting) {
  RunPlan plan = test::planFromYaml("fall_periodic", fallCase("stop", true));
  Simulation& s = *plan.simulation;
  runUntil(s, 0.02);  // 8 mm along x at 0.4 m/s: the last two cross x = 0.02; none reaches the floor yet
  EXPECT_EQ(s.particles().owned(), 4u);
  EXPECT_EQ(s.outsideDomainNow(), 0u);
}
