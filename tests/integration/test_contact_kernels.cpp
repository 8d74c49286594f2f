// The force kernels compiled for one slot set (linear + Coulomb, linear frictionless, Hertz + Mindlin, linear +
// Coulomb + spring-dashpot-slider rolling) against
// the general kernel that reads every slot per contact: the same scene must give the same state bit for bit,
// and a scene whose laws fit no compiled kernel must take the general one.
#include <gtest/gtest.h>

#include <cstring>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
// A dense, colliding, fully periodic gas of two sizes (so that images, reactions across faces, flips of the
// stored spring by id order and the reduced quantities of unequal pairs are all exercised).
std::string gas(const std::string& law, const std::string& kernel) {
  return R"(simulation:
  end_time: 1
  time_step: 1e-6
  domain: {min: [0, 0, 0], max: [6 mm, 6 mm, 6 mm]}
  gravity: [0, 0, -9.81]
  contact_kernel: )" + kernel + R"(
species:
  - {name: g, density: 2500, youngs_modulus: 1e7, poisson_ratio: 0.3}
contact_laws:
  - )" + law + R"(
particles:
  - {type: random_box, species: g, count: 200, radius: {type: uniform, min: 0.25 mm, max: 0.5 mm},
     region: {min: [0, 0, 0], max: [6 mm, 6 mm, 6 mm]}, random_velocity: 0.5}
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}
)";
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b, std::size_t n) {
  return std::memcmp(a.data(), b.data(), n * sizeof(Vec3)) == 0;
}

void expectSameRun(const std::string& law, const std::string& compiledName) {
  RunPlan compiled = test::planFromYaml("kernel_compiled", gas(law, "auto"));
  RunPlan general = test::planFromYaml("kernel_general", gas(law, "general"));
  Simulation& a = *compiled.simulation;
  Simulation& b = *general.simulation;
  EXPECT_EQ(a.contactKernelName(), compiledName);
  EXPECT_EQ(b.contactKernelName(), "general (asked for)");
  const double before = a.kineticEnergy();
  std::size_t contactSteps = 0;
  for (int i = 0; i < 5000; ++i) a.step(), b.step(), contactSteps += a.contactCount();
  ASSERT_GT(contactSteps, 5000u) << "the gas must collide for the comparison to mean anything";
  EXPECT_NE(a.kineticEnergy(), before);
  const auto& p = a.particles();
  const auto& q = b.particles();
  ASSERT_EQ(p.owned(), q.owned());
  EXPECT_TRUE(sameBits(p.position, q.position, p.owned()));
  EXPECT_TRUE(sameBits(p.velocity, q.velocity, p.owned()));
  EXPECT_TRUE(sameBits(p.angularVelocity, q.angularVelocity, p.owned()));
  EXPECT_TRUE(sameBits(p.force, q.force, p.owned()));
}
}  // namespace

TEST(ContactKernels, LinearCoulombCompiledEqualsGeneral) {
  expectSameRun(
      "{normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}, "
      "tangential: {type: linear_coulomb, stiffness: 714, friction: 0.5}}",
      "compiled for linear spring-dashpot + Coulomb friction");
}

TEST(ContactKernels, LinearFrictionlessCompiledEqualsGeneral) {
  expectSameRun("{normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}}",
                "compiled for linear spring-dashpot without friction");
}

TEST(ContactKernels, HertzMindlinCompiledEqualsGeneral) {
  expectSameRun("{normal: {type: hertz, restitution: 0.7, design_speed: 2}, tangential: {type: mindlin, friction: 0.4}}",
                "compiled for Hertz + Mindlin");
}

TEST(ContactKernels, LinearCoulombRollingCompiledEqualsGeneral) {
  expectSameRun(
      "{normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}, "
      "tangential: {type: linear_coulomb, stiffness: 714, friction: 0.5}, "
      "rolling: {type: spring_dashpot_slider, stiffness: 1000, damping: 1e-3, friction: 0.1}}",
      "compiled for linear spring-dashpot + Coulomb friction + spring-dashpot-slider rolling resistance");
}

TEST(ContactKernels, ConstantTorqueRollingTakesTheGeneralKernel) {
  RunPlan plan = test::planFromYaml(
      "kernel_rolling",
      gas("{normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}, "
          "tangential: {type: linear_coulomb, stiffness: 714, friction: 0.5}, "
          "rolling: {type: constant_torque, friction: 0.1}}",
          "auto"));
  EXPECT_EQ(plan.simulation->contactKernelName(), "general (no compiled kernel for this slot set)");
}

// Held particles feel neither each other nor walls: the scene needs no law between two held species, and
// one given (here frictionless, unlike the others) does not keep the free pairs off their compiled kernel.
TEST(ContactKernels, TheLawBetweenHeldSpeciesNeitherIsNeededNorChoosesTheKernel) {
  auto scene = [](const std::string& baseLaw) {
    return R"(simulation:
  end_time: 1
  time_step: 1e-6
  domain: {min: [0, 0, -0.002], max: [0.016, 0.016, 0.02]}
  gravity: [0, 0, -9.81]
species:
  - {name: base, density: 2500}
  - {name: bead, density: 2500}
contact_laws:
  - {species: [bead, bead], normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3},
     tangential: {type: linear_coulomb, stiffness: 714, friction: 0.5}}
  - {species: [bead, base], normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3},
     tangential: {type: linear_coulomb, stiffness: 714, friction: 0.5}}
)" + baseLaw + R"(particles:
  - {type: lattice, species: base, radius: 1 mm, spacing: 2 mm, region: {min: [0, 0, 0], max: [0.016, 0.016, 0.002]}}
  - {type: lattice, species: bead, radius: 1 mm, spacing: 2.5 mm, region: {min: [0, 0, 0.004], max: [0.016, 0.016, 0.012]}}
motions:
  - {type: fixed, species: base}
walls:
  - {type: plane, species: base, point: [0, 0, -0.001], normal: [0, 0, 1]}
)";
  };
  RunPlan without = test::planFromYaml("held_no_law", scene(""));
  EXPECT_EQ(without.simulation->contactKernelName(), "compiled for linear spring-dashpot + Coulomb friction");
  RunPlan with = test::planFromYaml(
      "held_frictionless_law",
      scene("  - {species: [base, base], normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}}\n"));
  EXPECT_EQ(with.simulation->contactKernelName(), "compiled for linear spring-dashpot + Coulomb friction");
}
