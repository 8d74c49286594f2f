// simulation.initial_overlap: a packing that overlaps at the start is accepted up to the stated fraction of the
// smaller radius, and its contacts start without a force jump (the overlap at t = 0 is an offset the normal
// force does not count, kept until the contact opens and following it down as it opens).
// - two beads overlapped by 5% of the radius, gravity off, at rest: the force at the start is 0, not k delta,
//   and they stay at rest (no kinetic energy appears); the same for a bead overlapping a plane;
// - the same beads approaching at speed v: the contact is a linear spring from the offset, so the deepest
//   overlap is offset + v sqrt(m*/k) (energy: m* v^2 / 2 = k x^2 / 2) and, undamped, they part at the speed
//   they came with (restitution 1);
// - beyond the fraction the scene is still refused, naming the particles and the overlap; without the key
//   any overlap is refused as before;
// - a checkpoint of a scene with offsets (pairs and a wall, under gravity) continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "case_helpers.hpp"

namespace dpm {
namespace {

constexpr double kR = 1e-3, kK = 1000, kDensity = 2500;

// Two beads of radius 1 mm on the x axis, centres 2R - overlap apart, with velocities +v/2 and -v/2.
std::string pairCase(double overlap, double v, const std::string& initialOverlap = "initial_overlap: {allow: 0.1}") {
  const double half = 0.5 * (2 * kR - overlap);
  return R"(simulation:
  end_time: 0.1 s
  domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}
  )" + initialOverlap + R"(
species:
  - {name: glass, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [)" + std::to_string(-half) + R"(, 0, 0], velocity: [)" +
         std::to_string(0.5 * v) + R"(, 0, 0]}
  - {type: particle, species: glass, radius: 1 mm, position: [)" + std::to_string(half) + R"(, 0, 0], velocity: [)" +
         std::to_string(-0.5 * v) + R"(, 0, 0]}
)";
}

double mass() { return kDensity * 4.0 / 3.0 * M_PI * kR * kR * kR; }

double gap(const ParticleStore& p) { return (p.position[1] - p.position[0]).norm() - 2 * kR; }

TEST(InitialOverlap, OverlappingPairStartsWithoutForceAndStaysAtRest) {
  const double overlap = 0.05 * kR;
  RunPlan plan = test::planFromYaml("overlap_pair", pairCase(overlap, 0));
  Simulation& sim = *plan.simulation;
  sim.ensureForces();
  const ParticleStore& p = sim.particles();
  ASSERT_NEAR(-gap(p), overlap, 1e-12 * kR);  // the overlap is there
  // Without the offset the force would be k delta = 0.05 N; it must be 0 (no spring is loaded at the start).
  EXPECT_LT(p.force[0].norm(), 1e-12 * kK * overlap) << p.force[0].transpose();
  EXPECT_LT(p.force[1].norm(), 1e-12 * kK * overlap);
  for (int k = 0; k < 2000; ++k) sim.step();  // 2,000 steps, several contact durations
  EXPECT_LE(sim.kineticEnergy(), 1e-30) << "an overlap at rest must not push the beads apart";
  EXPECT_NEAR(-gap(p), overlap, 1e-12 * kR);
  EXPECT_EQ(sim.contactCount(), 1u);  // still in contact, with no force
}

TEST(InitialOverlap, BeadOverlappingAPlaneStartsWithoutForce) {
  const double overlap = 0.05 * kR;
  RunPlan plan = test::planFromYaml("overlap_plane", R"(simulation:
  end_time: 0.1 s
  domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}
  initial_overlap: {allow: 0.1}
species:
  - {name: glass, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [0, 0, )" + std::to_string(kR - overlap) + R"(]}
)");
  Simulation& sim = *plan.simulation;
  sim.ensureForces();
  EXPECT_LT(sim.particles().force[0].norm(), 1e-12 * kK * overlap) << sim.particles().force[0].transpose();
  for (int k = 0; k < 2000; ++k) sim.step();
  EXPECT_LE(sim.kineticEnergy(), 1e-30);
  EXPECT_NEAR(sim.particles().position[0].z(), kR - overlap, 1e-12 * kR);
}

TEST(InitialOverlap, ApproachingPairCompressesFromTheOffsetAndPartsAtItsSpeed) {
  const double overlap = 0.05 * kR, v = 0.01;  // 1 cm/s relative: a further overlap of v sqrt(m*/k) = 0.72 um
  RunPlan plan = test::planFromYaml("overlap_approach", pairCase(overlap, v));
  Simulation& sim = *plan.simulation;
  sim.ensureForces();
  const ParticleStore& p = sim.particles();
  const double reducedMass = 0.5 * mass();
  const double expectedDeepest = overlap + v * std::sqrt(reducedMass / kK);
  double deepest = 0;
  const double tc = M_PI * std::sqrt(reducedMass / kK);  // half a period of the undamped spring
  while (sim.time() < 3 * tc) {
    sim.step();
    deepest = std::max(deepest, -gap(p));
  }
  // Velocity Verlet at the default step (t_c/50) samples the peak within (pi/50)^2/2 ~ 0.2% of the extra overlap.
  EXPECT_NEAR(deepest, expectedDeepest, 2e-3 * (expectedDeepest - overlap));  // measured: 5e-5
  // Parted from the spring: they still overlap (by less than the offset, which followed them down) with no force.
  EXPECT_LT(-gap(p), overlap);
  EXPECT_EQ(p.force[0].norm(), 0.0);
  const double partingSpeed = (p.velocity[1] - p.velocity[0]).x();
  // Undamped: they leave at the speed they came with; velocity Verlet at t_c/50 keeps the energy of a linear
  // spring within (pi/50)^2/8 = 0.05%, the speed within half that (measured: 1.6e-5).
  EXPECT_NEAR(partingSpeed, v, 2.5e-4 * v) << "undamped: they leave at the speed they came with";
}

TEST(InitialOverlap, BeyondTheAllowedFractionIsRefusedNamingTheParticles) {
  auto message = [](const std::string& yaml) {
    return test::buildProblem("overlap_refused", yaml);
  };
  const std::string beyond = message(pairCase(0.15 * kR, 0));
  EXPECT_NE(beyond.find("particle 0 (from particles[0] at line 10) and particle 1 (from particles[1] at line 11) "
                        "overlap by 0.00015 m (15% of the smaller radius, above simulation.initial_overlap.allow = 10%)"),
            std::string::npos) << beyond;
  const std::string without = message(pairCase(0.05 * kR, 0, "gravity: [0, 0, 0]"));
  EXPECT_NE(without.find("or accept them with simulation.initial_overlap: {allow: FRACTION}"), std::string::npos) << without;
  EXPECT_NE(message(pairCase(0.05 * kR, 0, "initial_overlap: {allow: 0.6}")).find("must be below simulation.max_overlap"),
            std::string::npos);
}

// A heap of overlapping beads on a plane under gravity: offsets on pairs and on the wall contacts, some of which
// open and some deepen. A checkpoint half way continues bit for bit (the offsets are in it).
TEST(InitialOverlap, CheckpointWithOffsetsContinuesBitForBit) {
  const std::string yaml = R"(simulation:
  end_time: 0.1 s
  domain: {min: [-0.01, -0.01, -0.01], max: [0.01, 0.01, 0.01]}
  gravity: [0, 0, -9.81]
  initial_overlap: {allow: 0.1}
species:
  - {name: glass, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m, damping: 0.002 kg/s}
    tangential: {type: linear_coulomb, stiffness: 800 N/m, friction: 0.4}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [0, 0, 0.00096]}
  - {type: particle, species: glass, radius: 1 mm, position: [0.00192, 0, 0.00097]}
  - {type: particle, species: glass, radius: 1 mm, position: [0.00096, 0.0001, 0.00262]}
)";
  RunPlan straight = test::planFromYaml("overlap_restart", yaml);
  const std::string twoN = test::stateAfter(*straight.simulation, 4000);
  RunPlan first = test::planFromYaml("overlap_restart", yaml);
  first.simulation->recordContacts(true);
  const std::string atN = test::stateAfter(*first.simulation, 2000);
  const auto& records = first.simulation->contactRecords();
  ASSERT_TRUE(std::any_of(records.begin(), records.end(), [](const ContactRecord& r) { return r.startOffset > 0; }))
      << "a pair must still carry its start offset at the checkpoint, or the restart would not test it";
  RunPlan second = test::planFromYaml("overlap_restart", yaml);
  BinaryReader in(atN, "state");
  second.simulation->restoreState(in);
  EXPECT_TRUE(test::stateAfter(*second.simulation, 4000) == twoN);
  EXPECT_GT(straight.simulation->contactCount(), 0u);
}

}  // namespace
}  // namespace dpm

namespace dpm {
namespace {

// force_at_start: full accepts the overlap and lets it act as the law says, F = k delta at once (a packing
// settled by dpmapp under the same law), with no offsets stored.
TEST(InitialOverlap, FullForceAtStartIsTheLawsForce) {
  const double overlap = 0.05 * kR;
  RunPlan plan = test::planFromYaml("overlap_full", pairCase(overlap, 0, "initial_overlap: {allow: 0.1, force_at_start: full}"));
  Simulation& sim = *plan.simulation;
  sim.ensureForces();
  EXPECT_NEAR(sim.particles().force[1].x(), kK * overlap, 1e-9 * kK * overlap);  // pushed away along +x
}

}  // namespace
}  // namespace dpm
