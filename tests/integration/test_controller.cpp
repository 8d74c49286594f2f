// Controllers (protocol/controller.hpp): a servo lid holds a target force on a packing (tests/integration/
// servo_lid.yaml). In steady state the lid's force, averaged over the last quarter of the run, is within 1% of
// the target; statics checks it independently of the measurement the controller reads: with no gravity the
// floor carries exactly what the lid presses (floor force = -lid force, within 1% of the target). A checkpoint
// taken while the lid still moves continues bit for bit (the controller's integral and output are in it).
#include <gtest/gtest.h>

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
    try {
      test::planFromYaml("servo_bad", yaml);
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("measurement: lid", "measurement: lidd").find("no measurement is named 'lidd' (declared: lid, floor)"),
            std::string::npos);
  EXPECT_NE(message("{type: wall_velocity, wall: 1,", "{type: gravity, wall: 1,").find("unknown actuator type 'gravity'"),
            std::string::npos);
  EXPECT_NE(message("{type: wall_velocity, wall: 1,", "{type: wall_velocity, wall: 5,").find("there is no wall 5"),
            std::string::npos);
}

}  // namespace
}  // namespace dpm
