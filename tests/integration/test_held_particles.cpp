// Held particles (motions: fixed, rigid, conveyor): they are not integrated, their prescribed velocity enters
// the contacts, and the work they do is booked. Each test compares with a kinematic or mechanical result:
// - a belt of fixed spheres on a square lattice drags a sphere sitting in one of its pockets at the belt speed
//   (with four contact points not on one line, the only sticking motion is the belt's translation);
// - a sphere resting on top of a big held sphere that spins slides with friction: its acceleration is mu g
//   (Coulomb sliding, normal force m g), and is zero when the big sphere is fixed;
// - a rigid rotation turns every held particle by the angle w t and keeps its distance from the axis;
// - the audited energy balance closes with the held particles' work in it;
// - a checkpoint of a scene with held particles continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "case_helpers.hpp"
#include "contact/contact_energy.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

constexpr double kR = 1e-3, kG = 9.81;

// A periodic 16 x 16 mm box with a one-layer square lattice of `base` spheres (radius 1 mm, spacing 2 mm, centres
// at z = 1 mm) and one free sphere in the pocket at (4, 4) mm, just above its rest height r + sqrt(2) r.
std::string beltCase(const std::string& motion, const std::string& outputs = "") {
  const double z = kR + std::sqrt(2.0) * kR + 1e-6;
  return R"(simulation:
  end_time: 0.3 s
  domain: {min: [0, 0, 0], max: [0.016, 0.016, 0.01]}
  gravity: [0, 0, -9.81]
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
species:
  - {name: base, density: 2500}
  - {name: bead, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.3, contact_duration: 1e-4 s}
    tangential: {type: linear_coulomb, stiffness: 2000, friction: 0.5}
particles:
  - {type: lattice, species: base, radius: 1 mm, spacing: 2 mm, region: {min: [0, 0, 0], max: [0.016, 0.016, 0.002]}}
  - {type: particle, species: bead, radius: 1 mm, position: [0.004, 0.004, )" +
         std::to_string(z) + R"(]}
motions:
  - )" + motion + "\n" + outputs;
}

const ParticleStore& store(const RunPlan& plan) { return plan.simulation->particles(); }

std::size_t indexOfSpecies(const ParticleStore& p, int species) {
  for (std::size_t i = 0; i < p.owned(); ++i)
    if (p.species[i] == species) return i;
  return p.owned();
}

void runFor(Simulation& sim, double seconds) {
  sim.ensureForces();
  while (sim.time() < seconds) sim.step();
}

TEST(HeldParticles, FixedParticlesStayPutAndCarryTheBead) {
  RunPlan plan = test::planFromYaml("held_fixed", beltCase("{type: fixed, species: base}"));
  const ParticleStore& p = store(plan);
  ASSERT_EQ(p.owned(), 65u);
  EXPECT_EQ(p.mobile(), 1u);  // the bead, first
  std::map<std::uint64_t, Vec3> start;  // by id: the store reorders particles (cell order)
  for (std::size_t i = 1; i < 65; ++i) start[p.id[i]] = p.position[i];
  runFor(*plan.simulation, 0.1);
  EXPECT_EQ(p.mobile(), 1u);
  for (std::size_t i = 1; i < 65; ++i) {
    EXPECT_EQ(p.position[i], start.at(p.id[i])) << "held particle " << p.id[i] << " moved";
    EXPECT_EQ(p.velocity[i], Vec3::Zero());
  }
  // The bead rests in its pocket: at r + sqrt(2) r less the overlap its weight makes on four springs.
  const double restHeight = kR + std::sqrt(2.0) * kR;
  EXPECT_NEAR(p.position[0].z(), restHeight, 0.01 * kR);
  EXPECT_LT(p.velocity[0].norm(), 1e-6);
}

TEST(HeldParticles, ABeltOfParticlesDragsABeadAtTheBeltSpeed) {
  constexpr double kSpeed = 0.05;
  RunPlan plan = test::planFromYaml(
      "held_belt", beltCase("{type: conveyor, species: base, direction: [1, 0, 0], speed: \"0.05*min(t/0.05, 1)\", "
                            "wrap: [0, 0.016]}"));
  runFor(*plan.simulation, 0.3);
  const ParticleStore& p = store(plan);
  const std::size_t bead = indexOfSpecies(p, 1);
  EXPECT_NEAR(p.velocity[bead].x(), kSpeed, 1e-3 * kSpeed);
  EXPECT_NEAR(p.velocity[bead].y(), 0, 1e-3 * kSpeed);
  EXPECT_NEAR(p.velocity[bead].z(), 0, 1e-3 * kSpeed);
  EXPECT_LT(p.angularVelocity[bead].norm() * kR, 1e-3 * kSpeed);
  // Every belt particle moved at the belt speed and stayed on the belt's range along x.
  for (std::size_t i = p.mobile(); i < p.owned(); ++i) {
    EXPECT_EQ(p.velocity[i], Vec3(kSpeed, 0, 0));
    EXPECT_GE(p.position[i].x(), 0);
    EXPECT_LT(p.position[i].x(), 0.016);
  }
}

// A bead of radius r on top of a held sphere of radius 10 r spinning about y at w: the surface under the bead
// moves at w R along x, far faster than the bead, so the contact slides and pulls with mu m g.
std::string spinCase(double spin) {
  return R"(simulation:
  end_time: 0.01 s
  domain: {min: [-0.02, -0.02, -0.02], max: [0.02, 0.02, 0.02]}
  gravity: [0, 0, -9.81]
species:
  - {name: drum, density: 2500}
  - {name: bead, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.1, contact_duration: 1e-4 s}
    tangential: {type: linear_coulomb, stiffness: 2000, friction: 0.4}
particles:
  - {type: particle, species: drum, radius: 10 mm, position: [0, 0, 0]}
  - {type: particle, species: bead, radius: 1 mm, position: [0, 0, 0.011]}
motions:
  - {type: rigid, species: drum, centre: [0, 0, 0], angular_velocity: [0, )" +
         std::to_string(spin) + ", 0]}\n";
}

TEST(HeldParticles, FrictionSeesTheSurfaceVelocityOfASpinningHeldSphere) {
  constexpr double kMu = 0.4, kTime = 2e-3;
  RunPlan spinning = test::planFromYaml("held_spin", spinCase(10.0));  // surface speed 0.1 m/s
  runFor(*spinning.simulation, kTime);
  const ParticleStore& p = store(spinning);
  const std::size_t bead = indexOfSpecies(p, 1);
  // Settling onto the contact takes a few contact durations; then a = mu g along +x.
  EXPECT_NEAR(p.velocity[bead].x(), kMu * kG * kTime, 0.05 * kMu * kG * kTime);
  RunPlan still = test::planFromYaml("held_still", spinCase(0.0));
  runFor(*still.simulation, kTime);
  EXPECT_LT(std::abs(store(still).velocity[indexOfSpecies(store(still), 1)].x()), 1e-9);
}

TEST(HeldParticles, ARigidRotationTurnsEveryParticleByOmegaT) {
  constexpr double kOmega = 3.0, kTime = 0.05;
  RunPlan plan = test::planFromYaml(
      "held_rigid", beltCase("{type: rigid, species: base, centre: [0.008, 0.008, 0], angular_velocity: [0, 0, 3]}")
                        .replace(beltCase("").find("  - {type: periodic, axis: x}"), 0, ""));
  const ParticleStore& p = store(plan);
  std::vector<std::pair<std::uint64_t, Vec3>> start;
  for (std::size_t i = p.mobile(); i < p.owned(); ++i) start.emplace_back(p.id[i], p.position[i]);
  plan.simulation->ensureForces();
  while (plan.simulation->time() < kTime) plan.simulation->step();
  const double turned = kOmega * plan.simulation->time();
  const Vec3 centre(0.008, 0.008, 0);
  for (const auto& [id, x0] : start) {
    std::size_t i = p.mobile();
    while (p.id[i] != id) ++i;
    const Vec3 a = x0 - centre, b = p.position[i] - centre;
    EXPECT_NEAR(b.head<2>().norm(), a.head<2>().norm(), 1e-12);
    EXPECT_EQ(b.z(), a.z());
    const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.head<2>().dot(b.head<2>()));
    EXPECT_NEAR(angle, turned, 1e-9);
    EXPECT_NEAR((p.velocity[i] - Vec3(0, 0, kOmega).cross(b)).norm(), 0, 1e-12);
  }
}

TEST(HeldParticles, TheAuditedEnergyBalanceClosesWithTheBeltsWork) {
  RunPlan plan = test::planFromYaml(
      "held_energy",
      beltCase("{type: conveyor, species: base, direction: [1, 0, 0], speed: \"0.05*min(t/0.05, 1)\"}",
               "outputs:\n  - {type: energy_balance, every_steps: 1000}\n"));
  runFor(*plan.simulation, 0.2);
  const EnergyBalance e = plan.simulation->energyBalance();
  // The belt gave the bead its kinetic energy (1/2 m V^2) and what the contacts dissipated on the way.
  const double mass = 2500 * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  const double kinetic = 0.5 * mass * 0.05 * 0.05;
  EXPECT_NEAR(plan.simulation->kineticEnergy(), kinetic, 1e-3 * kinetic);
  EXPECT_GT(e.heldWork, (1 - 1e-3) * kinetic);
  const ContactEnergyLedger& c = plan.simulation->contactEnergy();
  // The bound of the wall tests (test_energy_balance.cpp): the step's share of a contact, pi dt / t_c, of the
  // energy that flowed (here the belt's work); measured: 1.1e-4 of it.
  const double dt = plan.simulation->settings().timeStep;
  EXPECT_LT(std::abs(auditedBalanceError(e, c)), M_PI * dt / 1e-4 * e.heldWork)
      << "held work " << e.heldWork << ", dissipated " << c.dissipated() << ", stored " << c.stored();
}

TEST(HeldParticles, ACheckpointContinuesBitForBit) {
  const std::string yaml =
      beltCase("{type: conveyor, species: base, direction: [1, 0, 0], speed: \"0.05*min(t/0.05, 1)\", wrap: [0, 0.016]}");
  RunPlan straight = test::planFromYaml("held_restart", yaml);
  const std::string twoN = test::stateAfter(*straight.simulation, 20000);
  RunPlan first = test::planFromYaml("held_restart", yaml);
  const std::string atN = test::stateAfter(*first.simulation, 10000);
  RunPlan second = test::planFromYaml("held_restart", yaml);
  BinaryReader in(atN, "state");
  second.simulation->restoreState(in);
  EXPECT_TRUE(test::stateAfter(*second.simulation, 20000) == twoN);
}

TEST(HeldParticles, HeldParticlesMayOverlapEachOtherButNotFreeOnes) {
  const std::string scene = R"(simulation:
  end_time: 0.01 s
  domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}
species:
  - {name: base, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-4 s}
particles:
  - {type: particle, species: base, radius: 1 mm, position: [0, 0, 0]}
  - {type: particle, species: base, radius: 1 mm, position: [0.001, 0, 0]}
)";
  EXPECT_NO_THROW(test::planFromYaml("held_overlap", scene + "motions:\n  - {type: fixed, species: base}\n"));
  EXPECT_THROW(test::planFromYaml("held_overlap", scene), CaseError);
}

TEST(HeldParticles, ASpeciesHasOneMotion) {
  try {
    test::planFromYaml("held_twice", beltCase("{type: fixed, species: base}\n  - {type: fixed, species: [base]}"));
    FAIL() << "a species held twice was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("species 'base' is already held by motions[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dpm
