// The event actions that switch run-time components (boundaries, inserters, outputs), start a wall's motion and
// change a named parameter; each against what the timing rule (protocol.hpp) says exactly: an event fires at
// the end of step k and acts in step k + 1 after the walls moved, so a wall change shows from step k + 2 on and
// t_start = t_{k+1}. Free fall and prescribed wall motions are integrated exactly (velocity Verlet, midpoint rule
// for walls), so the references are formulas with round-off tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "case_helpers.hpp"
#include "engine/run_loop.hpp"
#include "expr/parameters.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

constexpr double kDt = 1e-4;

std::string caseWith(const std::string& particles, const std::string& rest, const std::string& end = "0.05 s") {
  return test::boxSceneHead(end, "1e-4 s") + particles + rest;
}

const std::string kOneParticle = "  - {type: particle, species: g, position: [0, 0, 0.5], radius: 1 mm}\n";

using test::stepTo;

std::string problemOf(const std::string& yaml) { return test::buildProblem("event_action_bad", yaml); }

TEST(EventActions, ADisabledOutflowLetsAParticleThroughUntilItIsEnabledAgain) {
  // Falling at 10 m/s from z = 0.5 m, the particle is in the outflow z < 0.3 m from t = 0.02 s on; the outflow is
  // off from step 52 (fired at t = 0.005 s) to step 401 (fired at t = 0.04 s), where it removes it at once.
  const std::string yaml = caseWith(
      "  - {type: particle, species: g, position: [0, 0, 0.5], radius: 1 mm, velocity: [0, 0, -10]}\n",
      "boundaries:\n  - {type: delete_box, region: {min: [-1, -1, -0.5], max: [1, 1, 0.3]}}\n"
      "events:\n  - {name: close, at: 0.005 s, actions: [{type: disable_boundary, boundary: 0}]}\n"
      "  - {name: open, at: 0.04 s, actions: [{type: enable_boundary, boundary: 0}]}\n");
  RunPlan plan = test::planFromYaml("event_boundary", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 400);
  EXPECT_FALSE(s.boundaryEnabled(0)) << "enabled a step early";
  EXPECT_EQ(s.particles().owned(), 1u) << "a disabled outflow removed the particle";
  EXPECT_LT(s.particles().position[0].z(), 0.3);
  stepTo(s, 401);
  EXPECT_EQ(s.particles().owned(), 0u);
  EXPECT_EQ(s.removed(), 1u);
}

TEST(EventActions, ADisabledRateInserterInsertsNothingAndOwesNothing) {
  // 2000 particles/s at dt = 1e-4 s: one every 5 steps. Off from step 102 to step 301 (fired at 0.01 and 0.03 s).
  const std::string yaml = caseWith(
      "  - {type: rate_box, species: g, radius: 1 mm, rate: 2000, region: {min: [-0.8, -0.8, 0.2], max: [0.8, 0.8, 0.8]}}\n",
      "events:\n  - {name: off, at: 0.01 s, actions: [{type: disable_inserter, insertion: 0}]}\n"
      "  - {name: on, at: 0.03 s, actions: [{type: enable_inserter, insertion: 0}]}\n");
  RunPlan plan = test::planFromYaml("event_inserter", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 101);
  const std::size_t before = s.inserted();
  EXPECT_NEAR(static_cast<double>(before), 2000 * 101 * kDt, 1.0);
  stepTo(s, 301);
  EXPECT_LE(s.inserted(), before + 1) << "inserted while disabled";  // step 102 may still complete a particle
  const std::size_t atEnable = s.inserted();
  stepTo(s, 303);
  EXPECT_LE(s.inserted(), atEnable + 1) << "a burst: the time off was owed";
  stepTo(s, 500);
  EXPECT_NEAR(static_cast<double>(s.inserted() - atEnable), 2000 * 199 * kDt, 1.0);
}

// The step column of a CSV output (its first column), after the header.
std::vector<long> stepsOf(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("step", 0), 0u) << line;
  std::vector<long> steps;
  while (std::getline(in, line)) steps.push_back(std::stol(line.substr(0, line.find(','))));
  return steps;
}

TEST(EventActions, ADisabledOutputSkipsItsScheduledRowsAndResumesOnItsGrid) {
  const auto run = [](const std::string& events) {
    const test::ScratchFolder folder("event_output");
    RunPlan plan = test::planFromYaml(
        "event_output", caseWith(kOneParticle, "outputs:\n  - {type: energy_series, interval: 0.01 s}\n"
                                               "checkpoint: {enabled: false}\n" + events));
    runToEnd(plan, folder.path(), RunOptions{});
    return stepsOf(folder.path() / "energy.csv");
  };
  // Off from t = 0.0156 s to t = 0.0356 s: the rows at 0.02 and 0.03 s are skipped, 0.04 s is written on the old grid.
  const auto gap = run("events:\n  - {name: off, at: 0.0155 s, actions: [{type: disable_output, output: 0}]}\n"
                       "  - {name: on, at: 0.0355 s, actions: [{type: enable_output, output: 0}]}\n");
  EXPECT_EQ(gap, (std::vector<long>{0, 100, 400, 500}));
  // Off at the end: no final row either.
  const auto off = run("events:\n  - {name: off, at: 0.0455 s, actions: [{type: disable_output, output: 0}]}\n");
  EXPECT_EQ(off, (std::vector<long>{0, 100, 200, 300, 400}));
}

TEST(EventActions, AWallAtRestStartsRotatingAtTheEvent) {
  // A drum (cylinder about z) declared at rest; start_wall_motion fires at the end of step 105 and acts in step
  // 106, after the walls moved: t_start = t_106, and the angle is omega (t - t_start) from then on.
  const std::string yaml = caseWith(
      kOneParticle, "walls:\n  - {type: cylinder, species: g, point: [0, 0, 0], axis: [0, 0, 1], radius: 0.9, "
                    "angular_velocity: [0, 0, \"5*min(t/0.001, 1)\"], motion_starts: by_event}\n"
                    "events:\n  - {name: go, at: 0.0105 s, actions: [{type: start_wall_motion, wall: 0}]}\n");
  RunPlan plan = test::planFromYaml("event_start_wall", yaml);
  Simulation& s = *plan.simulation;
  const Wall& drum = *s.walls()[0];
  stepTo(s, 106);
  EXPECT_EQ(drum.rotation(), Eigen::Matrix3d::Identity()) << "moved before its start";
  EXPECT_NEAR(drum.motionStart(), 106 * kDt, 1e-15);
  stepTo(s, 400);
  // The ramp 5 min((t - t_s)/1 ms, 1) integrates to 5 (t - t_s - 0.5 ms) once it is over (t - t_s > 1 ms);
  // the midpoint rule is exact here since no step straddles the ramp's kink (t_s + 1 ms is a step boundary).
  const double ts = drum.motionStart(), expected = 5 * (s.time() - ts - 0.0005);
  EXPECT_NEAR(std::atan2(drum.rotation()(1, 0), drum.rotation()(0, 0)), expected, 1e-12);
  EXPECT_NEAR(drum.angularVelocity().z(), 5.0, 1e-15);
}

TEST(EventActions, ASetParameterChangesAWallVelocityFromTheNextStep) {
  // A floor far below moving at v0 = 0.2 m/s along x; set_parameter v0 = -0.5 fires at t = 0.0105 s (end of step
  // 105) and acts in step 106 after the walls moved: x(t) = v0 t_106 + v0' (t - t_106).
  const std::string yaml = caseWith(
      kOneParticle, "parameters:\n  - {name: v0, value: 0.2}\n"
                    "walls:\n  - {type: plane, species: g, point: [0, 0, -0.9], normal: [0, 0, 1], velocity: [v0, 0, 0]}\n"
                    "events:\n  - {name: turn, at: 0.0105 s, actions: [{type: set_parameter, name: v0, value: -0.5}]}\n");
  RunPlan plan = test::planFromYaml("event_parameter", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 106);
  EXPECT_EQ(s.walls()[0]->velocity().x(), -0.5) << "the wall's velocity follows at once";
  const double t1 = s.time();
  EXPECT_NEAR(s.walls()[0]->reference().x(), 0.2 * t1, 1e-15);
  stepTo(s, 400);
  EXPECT_NEAR(s.walls()[0]->reference().x(), 0.2 * t1 - 0.5 * (s.time() - t1), 1e-14);
  EXPECT_EQ(s.parameters()->value(0), -0.5);
}

TEST(EventActions, SwitchesParametersAndWallStartsSurviveACheckpointBitForBit) {
  // Everything these actions change, saved at step 200 while the outflow and the inserter are off, a parameter
  // set, the drum started and an output disabled; the condition reads a parameter (t > tcut).
  const std::string yaml = caseWith(
      "  - {type: rate_box, species: g, radius: 1 mm, rate: 2000, region: {min: [-0.5, -0.5, 0.2], max: [0.5, 0.5, 0.8]}}\n",
      "parameters:\n  - {name: v0, value: 0.2}\n  - {name: tcut, value: 0.012}\n"
      "walls:\n  - {type: cylinder, species: g, point: [0, 0, 0], axis: [0, 0, 1], radius: 0.9, "
      "angular_velocity: [0, 0, v0], motion_starts: by_event}\n"
      "boundaries:\n  - {type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, 0.1]}}\n"
      "outputs:\n  - {type: energy_series, interval: 0.01 s}\n"
      "events:\n  - {name: a, at: 0.005 s, actions: [{type: disable_boundary, boundary: 0}, {type: start_wall_motion, wall: 0}]}\n"
      "  - {name: b, when: \"t > tcut\", actions: [{type: disable_inserter, insertion: 0}, {type: set_parameter, "
      "name: v0, value: 3}, {type: disable_output, output: 0}]}\n"
      "  - {name: c, at: 0.03 s, actions: [{type: enable_inserter, insertion: 0}, {type: enable_boundary, boundary: 0}]}\n");
  RunPlan straight = test::planFromYaml("event_actions_restart", yaml);
  const std::string at450 = test::stateAfter(*straight.simulation, 450);
  RunPlan first = test::planFromYaml("event_actions_restart", yaml);
  const std::string at200 = test::stateAfter(*first.simulation, 200);
  ASSERT_FALSE(first.simulation->boundaryEnabled(0));
  ASSERT_FALSE(first.simulation->inserterEnabled(0));
  ASSERT_FALSE(first.simulation->outputEnabled(0));
  // Event a fires at the end of step 50; its actions apply in step 51, which starts the drum.
  ASSERT_NEAR(first.simulation->walls()[0]->motionStart(), 51 * kDt, 1e-15);
  RunPlan second = test::planFromYaml("event_actions_restart", yaml);
  BinaryReader in(at200, "state");
  second.simulation->restoreState(in);
  EXPECT_EQ(second.simulation->parameters()->value(0), 3.0);
  EXPECT_FALSE(second.simulation->inserterEnabled(0));
  EXPECT_FALSE(second.simulation->outputEnabled(0));
  EXPECT_EQ(second.simulation->walls()[0]->motionStart(), first.simulation->walls()[0]->motionStart());
  EXPECT_TRUE(test::stateAfter(*second.simulation, 450) == at450);
}

TEST(EventActions, BadActionsAreNamed) {
  const auto event = [](const std::string& action) {
    return "events:\n  - {name: x, at: 0.01 s, actions: [" + action + "]}\n";
  };
  EXPECT_NE(problemOf(caseWith(kOneParticle, "parameters:\n  - {name: speed, value: 1}\n" +
                                                 event("{type: set_parameter, name: sped, value: 2}")))
                .find("no parameter is named 'sped'; did you mean 'speed'?"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, event("{type: set_parameter, name: v, value: 2}")))
                .find("no parameter is named 'v' (the case declares none in 'parameters')"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, "parameters:\n  - {name: t, value: 1}\n")).find("the name 't' is taken"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, "parameters:\n  - {name: ke, value: 1}\n"
                                             "measurements:\n  - {name: ke, type: kinetic_energy}\n"))
                .find("the name 'ke' is taken by a parameter"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, "boundaries:\n  - {type: periodic, axis: x}\n" +
                                                 event("{type: disable_boundary, boundary: 0}")))
                .find("boundaries[0] ('periodic') cannot be switched"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, event("{type: enable_inserter, insertion: 0}")))
                .find("particles[0] ('particle') inserts before the first step only"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, event("{type: disable_output, output: 0}")))
                .find("there is no output 0: the case has 0 in 'outputs'"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, "walls:\n  - {type: plane, species: g, point: [0, 0, -0.9], normal: [0, 0, 1]}\n" +
                                                 event("{type: start_wall_motion, wall: 0}")))
                .find("walls[0] moves from the start: give it 'motion_starts: by_event'"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, "walls:\n  - {type: plane, species: g, point: [0, 0, -0.9], normal: [0, 0, 1]}\n" +
                                                 event("{type: remove_particles, region: {type: inside_wall, wall: 0}}")))
                .find("walls[0] ('plane') has no inside"),
            std::string::npos);
  EXPECT_NE(problemOf(caseWith(kOneParticle, "walls:\n  - {type: plane, species: g, point: [0, 0, -0.9], normal: [0, 0, 1], "
                                             "velocity: [vx, 0, 0]}\n"))
                .find("malformed expression 'vx'"),
            std::string::npos);
}

}  // namespace
}  // namespace dpm

// A parameter may not take a name expressions already use: muParser's own function list is asked, so that the
// functions of the installed version (atan2 in muParser 2.3.3, not in the hand-written list) are refused too.
TEST(Parameters, NamesOfMuParserFunctionsAreTaken) {
  for (const char* name : {"atan2", "sin", "t", "pi"}) EXPECT_NE(dpm::expressionNameProblem(name, "a parameter"), "") << name;
  for (const char* name : {"v0", "lid_speed", "T2"}) EXPECT_EQ(dpm::expressionNameProblem(name, "a parameter"), "") << name;
}
