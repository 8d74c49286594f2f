// Controllers (protocol/controller.hpp): a servo lid holds a target force on a packing (tests/integration/
// servo_lid.yaml). In steady state the lid's force, averaged over the last quarter of the run, is within 1% of
// the target; statics checks it independently of the measurement the controller reads: with no gravity the
// floor carries exactly what the lid presses (floor force = -lid force, within 1% of the target). A checkpoint
// taken while the lid still moves continues bit for bit (the controller's integral and output are in it).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "case_helpers.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

std::string servoCase() {
  std::ifstream in(test::sourceDir() / "tests/integration/servo_lid.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Controller, AServoLidHoldsItsTargetForce) {
  constexpr double kTarget = 0.01;  // N
  RunPlan plan = test::planFromYaml("servo", servoCase());
  Simulation& s = *plan.simulation;
  s.ensureForces();
  double lid = 0, floor = 0;
  int samples = 0;
  while (s.time() < 0.2) {
    s.step();
    if (s.time() > 0.15 && s.steps() % 100 == 0) {
      lid += s.protocol()->measurements()[0]->value(s);
      floor += s.protocol()->measurements()[1]->value(s);
      ++samples;
    }
  }
  ASSERT_GT(samples, 50);
  EXPECT_NEAR(lid / samples, kTarget, 0.01 * kTarget);
  EXPECT_NEAR(-floor / samples, kTarget, 0.01 * kTarget);
  EXPECT_LT(s.walls()[1]->reference().z(), 6.2426e-3) << "the lid should have moved down into the packing";
}

TEST(Controller, ACheckpointWhileTheLidMovesContinuesBitForBit) {
  const std::string yaml = servoCase();
  RunPlan straight = test::planFromYaml("servo_restart", yaml);
  const std::string end = test::stateAfter(*straight.simulation, 6000);
  RunPlan first = test::planFromYaml("servo_restart", yaml);
  const std::string middle = test::stateAfter(*first.simulation, 3000);
  ASSERT_NE(first.simulation->walls()[1]->velocity().z(), 0.0);
  RunPlan second = test::planFromYaml("servo_restart", yaml);
  BinaryReader in(middle, "state");
  second.simulation->restoreState(in);
  EXPECT_TRUE(test::stateAfter(*second.simulation, 6000) == end);
}

TEST(Controller, BadControllersAreNamed) {
  const auto message = [](const std::string& from, const std::string& to) {
    std::string yaml = servoCase();
    yaml.replace(yaml.find(from), from.size(), to);
    return test::buildProblem("servo_bad", yaml);
  };
  EXPECT_NE(message("measurement: lid", "measurement: lidd").find("no measurement is named 'lidd' (declared: lid, floor)"),
            std::string::npos);
  EXPECT_NE(message("{type: wall_velocity, wall: 1,", "{type: gravity, wall: 1,").find("unknown actuator type 'gravity'"),
            std::string::npos);
  EXPECT_NE(message("{type: wall_velocity, wall: 1,", "{type: wall_velocity, wall: 5,").find("there is no wall 5"),
            std::string::npos);
}

// One bead at rest (the count stays 1), dt = 2^-14 s, and an I-only law (I = 0.5) on the count driving wall 0:
// `law` gives its target (and limits).
std::string countRampCase(const std::string& law) {
  return test::boxSceneHead("0.1 s", "6.103515625e-5 s") + R"(  - {type: particle, species: g, position: [0, 0, 0.5], radius: 1 mm}
walls:
  - {type: plane, species: g, point: [0, 0, -0.9], normal: [0, 0, 1]}
measurements:
  - {name: n, type: count}
controllers:
  - {name: ramp, measurement: n, integral: 0.5, )" + law + R"(, actuator: {type: wall_velocity, wall: 0, direction: [0, 0, 1]}}
)";
}

TEST(Controller, TheIntegralTermIsTheIntegralOfTheError) {
  // An I-only law on a count that stays 1 with target 3: e = 2 in every step, so after k steps the output is
  // I e k dt = I e t. With dt = 2^-14 s and I = 0.5 every sum is exact in binary: equal, not near.
  RunPlan plan = test::planFromYaml("integral", countRampCase("target: \"3\""));
  Simulation& s = *plan.simulation;
  s.ensureForces();
  for (long k = 1; k <= 300; ++k) {
    s.step();
    ASSERT_EQ(s.protocol()->controllers()[0].output, 0.5 * 2 * s.time()) << "after step " << k;
  }
  EXPECT_EQ(s.time(), 300 * 6.103515625e-5);
  EXPECT_EQ(s.walls()[0]->velocity().z(), 0.5 * 2 * s.time()) << "the wall moves at the output";
}

TEST(Controller, TheIntegralLeavesALimitThatExcludesZeroButDoesNotWindUpPastOne) {
  // I-only, e = -2 in every step, I = 0.5: the unclamped output is -t; the limits [-0.08, -0.02] exclude 0. The
  // output starts clamped at -0.02 while the integral grows towards the range, follows -t from t = 0.02, and
  // stays at -0.08 from t = 0.08 with the integral frozen there (within one step's increment, I |e| dt). Exact
  // binary arithmetic as above: equal, not near.
  const double dt = 6.103515625e-5;
  RunPlan plan = test::planFromYaml("limits", countRampCase("target: \"-1\", limits: [-0.08, -0.02]"));
  Simulation& s = *plan.simulation;
  s.ensureForces();
  for (long k = 1; k <= 1638; ++k) {  // to t = 0.09998
    s.step();
    ASSERT_EQ(s.protocol()->controllers()[0].output, std::clamp(-s.time(), -0.08, -0.02)) << "after step " << k;
  }
  const double integralTerm = 0.5 * s.protocol()->controllers()[0].accumulated;
  EXPECT_LE(integralTerm, -0.08 + 0.5 * 2 * dt);
  EXPECT_GE(integralTerm, -0.08);
}

TEST(Controller, DimensionlessGainsDriveTheSameTrajectoryAsTheirPhysicalProducts) {
  // P = p a/m and I = i a/(m T): with m = 0.25 N, a = 0.0625 m/s, T = 0.5 s, p = -0.0625 and i = -1 are
  // P = -0.015625 m/s/N and I = -0.5 m/s/N/s, exact in binary: the two forms give the same state bit for bit.
  std::string physical = servoCase();
  physical.replace(physical.find("proportional: -2e-2"), 19, "proportional: -0.015625");
  physical.replace(physical.find("integral: -0.6"), 14, "integral: -0.5");
  std::string dimensionless = servoCase();
  dimensionless.replace(dimensionless.find("proportional: -2e-2"), 19,
                        "gain_scales: {measurement: 0.25, actuator: 0.0625, time: 0.5 s}\n    proportional: -0.0625");
  dimensionless.replace(dimensionless.find("integral: -0.6"), 14, "integral: -1");
  RunPlan a = test::planFromYaml("gains_physical", physical);
  RunPlan b = test::planFromYaml("gains_scaled", dimensionless);
  const std::string first = test::stateAfter(*a.simulation, 2000), second = test::stateAfter(*b.simulation, 2000);
  EXPECT_TRUE(first == second);
  EXPECT_NE(a.simulation->protocol()->controllers()[0].output, 0.0);
  // The scaled form's gains are the physical products (converted once at build).
  EXPECT_EQ(b.simulation->protocol()->controllers()[0].proportional, -0.015625);
  EXPECT_EQ(b.simulation->protocol()->controllers()[0].integral, -0.5);
}

// A free bead (r = 1 mm) in a pocket of a belt of held beads (r = 0.499 mm, 1 mm apart) that a PI controller
// drives so that the bead's velocity along x reaches 0.05 m/s. Locked in its pocket the bead goes at the belt's
// speed, so the belt must end at the target too (within 1%, the bead's rocking in the pocket).
std::string conveyorCase() {
  return R"(simulation:
  end_time: 1 s
  time_step: 1e-5 s
  domain: {min: [-0.1, -0.01, -0.01], max: [0.1, 0.01, 0.01]}
  gravity: [0, 0, -9.81]
species:
  - {name: belt, density: 2500}
  - {name: bead, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.05}
    tangential: {type: linear_coulomb, stiffness: 300, friction: 0.5}
particles:
  - {type: lattice, species: belt, spacing: 1 mm, radius: 0.499 mm, region: {min: [-20.5 mm, -2 mm, -0.5 mm], max: [20.5 mm, 2 mm, 0.5 mm]}}
  - {type: particle, species: bead, position: [0.5 mm, 0, 1.35 mm], radius: 1 mm}
motions:
  - {type: conveyor, species: belt, direction: [1, 0, 0], speed: 0}
measurements:
  - {name: vx, type: mean_velocity, species: [bead], component: x}
controllers:
  - {name: drive, measurement: vx, target: "0.05", proportional: 0.2, integral: 40, limits: [0, 0.2],
     actuator: {type: conveyor_speed, motion: 0}}
)";
}

TEST(Controller, AConveyorSpeedDrivesABeadOnTheBeltToItsTarget) {
  RunPlan plan = test::planFromYaml("conveyor_speed", conveyorCase());
  Simulation& s = *plan.simulation;
  s.ensureForces();
  double bead = 0, belt = 0;
  int samples = 0;
  while (s.time() < 0.4) {
    s.step();
    if (s.time() > 0.3 && s.steps() % 50 == 0) {
      bead += s.protocol()->measurements()[0]->value(s);
      belt += s.protocol()->controllers()[0].output;
      ++samples;
    }
  }
  ASSERT_GT(samples, 50);
  EXPECT_NEAR(bead / samples, 0.05, 0.01 * 0.05);
  EXPECT_NEAR(belt / samples, 0.05, 0.01 * 0.05);
  // The output of the end of a step drives the belt in the next one.
  const double output = s.protocol()->controllers()[0].output;
  s.step();
  const auto& p = s.particles();
  ASSERT_GT(p.owned(), p.mobile());
  for (std::size_t i = p.mobile(); i < p.owned(); ++i)
    ASSERT_EQ(p.velocity[i].x(), output) << "a held bead is not at the belt's speed";
}

TEST(Controller, ACheckpointWhileTheBeltIsDrivenContinuesBitForBit) {
  // The belt's controlled speed is not in the motion's state: the protocol sets it again from the controller's
  // output on restart (Protocol::reapplyControllers).
  const std::string yaml = conveyorCase();
  RunPlan straight = test::planFromYaml("conveyor_restart", yaml);
  const std::string end = test::stateAfter(*straight.simulation, 3000);
  RunPlan first = test::planFromYaml("conveyor_restart", yaml);
  const std::string middle = test::stateAfter(*first.simulation, 1500);
  ASSERT_GT(first.simulation->protocol()->controllers()[0].output, 0.0);
  RunPlan second = test::planFromYaml("conveyor_restart", yaml);
  BinaryReader in(middle, "state");
  second.simulation->restoreState(in);
  EXPECT_TRUE(test::stateAfter(*second.simulation, 3000) == end);
}

TEST(Controller, ABadConveyorActuatorIsNamed) {
  const auto message = [](const std::string& from, const std::string& to) {
    std::string yaml = conveyorCase();
    yaml.replace(yaml.find(from), from.size(), to);
    return test::buildProblem("conveyor_bad", yaml);
  };
  EXPECT_NE(message("motion: 0}", "motion: 1}").find("there is no motion 1: the case has 1 motions"), std::string::npos);
  EXPECT_NE(message("{type: conveyor, species: belt, direction: [1, 0, 0], speed: 0}", "{type: fixed, species: belt}")
                .find("motions[0] is a 'fixed' motion, not a conveyor"),
            std::string::npos);
}

}  // namespace
}  // namespace dpm
