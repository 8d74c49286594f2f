// Events and measurements (protocol/): when an event fires and what its actions do, against free fall, which
// velocity Verlet integrates exactly (v_k = -g k dt, z_k = z0 - g (k dt)^2 / 2).
// The timing rule (protocol.hpp): a trigger is evaluated at the end of step k; the actions apply in step k + 1
// after the drift, so that step's first half kick still used the forces (and gravity) of step k.
#include <gtest/gtest.h>

#include <cmath>

#include "case_helpers.hpp"
#include "io/binary_stream.hpp"

namespace dpm {
namespace {

constexpr double kG = 9.81, kDt = 1e-4;

std::string fallCase(const std::string& protocol, const std::string& walls = "") {
  return test::boxSceneHead("0.05 s", "1e-4 s") + R"(  - {type: particle, species: g, position: [0, 0, 0.5], radius: 1 mm}
)" + walls + protocol;
}

using test::stepTo;

TEST(Events, AnEventAtATimeFiresOnceAtItsStep) {
  RunPlan plan = test::planFromYaml(
      "event_at", fallCase("events:\n  - {name: float, at: 0.0105 s, actions: [{type: set_gravity, gravity: [0, 0, 0]}]}\n"));
  Simulation& s = *plan.simulation;
  stepTo(s, 300);
  // Fired at the end of step 105 (t = 0.0105 s); step 106's first half kick still pulled with g.
  EXPECT_NEAR(s.particles().velocity[0].z(), -kG * (105 + 0.5) * kDt, 1e-12);
  EXPECT_EQ(s.protocol()->events()[0].fired, 1);
  // The switch is booked (the potential energy's jump at x_106), but it happens within step 106: its first half
  // kick still pulled with g over a drift of a whole step. The balance is then off by exactly
  // m g^2 dt^2 (k/2 + 3/8) for a switch to zero gravity after step k (k = 105) of free fall from rest.
  const double mass = s.particles().mass(0);
  const double offset = mass * kG * kG * kDt * kDt * (105 / 2.0 + 3.0 / 8.0);
  EXPECT_NEAR(s.energyBalance().dissipated(), offset, 1e-9 * offset);
}

TEST(Events, AConditionOnAMeasurementFiresWhenItFirstHolds) {
  // E_kin = m (g k dt)^2 / 2 passes 1e-6 J at the first step k with k > sqrt(2e-6 / m) / (g dt).
  const double mass = 2500 * 4.0 / 3.0 * M_PI * 1e-9;
  const long first = static_cast<long>(std::floor(std::sqrt(2e-6 / mass) / (kG * kDt))) + 1;
  const std::string yaml = fallCase("measurements:\n  - {name: ke, type: kinetic_energy}\n"
                                    "events:\n  - {name: cut, when: \"ke > 1e-6\", actions: [{type: remove_particles, "
                                    "region: {min: [-1, -1, -1], max: [1, 1, 1]}}]}\n");
  RunPlan plan = test::planFromYaml("event_when", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, first);
  EXPECT_EQ(s.particles().owned(), 1u);  // fired now, acts in the next step
  EXPECT_EQ(s.protocol()->events()[0].fired, 1);
  RunPlan again = test::planFromYaml("event_when", yaml);
  stepTo(*again.simulation, first - 1);
  EXPECT_EQ(again.simulation->protocol()->events()[0].fired, 0) << "fired a step early";
  stepTo(s, first + 1);
  EXPECT_EQ(s.particles().owned(), 0u);
  EXPECT_EQ(s.removed(), 1u);
}

TEST(Events, ADisabledWallLetsGoAndTheWallForceIsMeasured) {
  // A particle resting on a floor (settled from a small gap), then the floor is disabled: free fall from there.
  const std::string floor = "walls:\n  - {type: plane, species: g, point: [0, 0, 0.499], normal: [0, 0, 1]}\n";
  RunPlan plan = test::planFromYaml(
      "event_wall", fallCase("measurements:\n  - {name: floor, type: wall_force, wall: 0, component: z}\n"
                             "events:\n  - {name: open, at: 0.03 s, actions: [{type: disable_wall, wall: 0}]}\n",
                             floor));
  Simulation& s = *plan.simulation;
  stepTo(s, 299);
  const double mass = s.particles().mass(0);
  EXPECT_NEAR(s.protocol()->measurements()[0]->value(s), -mass * kG, 1e-3 * mass * kG);  // the floor carries it
  const double z = s.particles().position[0].z(), v = s.particles().velocity[0].z();
  stepTo(s, 400);
  EXPECT_EQ(s.walls()[0]->force, Vec3::Zero());
  // From step 300 on no floor: steps 301..400 are free fall (step 300 still had the floor's force in its first
  // half kick); the state at 300 is not at rest exactly, so compare the change over the last 99 steps.
  EXPECT_NEAR(s.particles().velocity[0].z() - v, -kG * 101 * kDt, 0.02 * kG * 101 * kDt);
  EXPECT_LT(s.particles().position[0].z(), z - 0.5 * kG * std::pow(99 * kDt, 2) * 0.9);
}

TEST(Events, AWallTorqueIsTheMomentOfTheContactForceAboutItsReference) {
  // A bead resting on a floor whose reference point is the origin, 0.3 m away along x: the floor carries m g at
  // (0.3, 0, 0), a moment (0.3, 0, 0) x (0, 0, -m g) = (0, 0.3 m g, 0) about the origin.
  std::string yaml = fallCase("measurements:\n  - {name: moment, type: wall_torque, wall: 0, component: y}\n",
                              "walls:\n  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}\n");
  yaml.replace(yaml.find("position: [0, 0, 0.5]"), 21, "position: [0.3, 0, 0.000999]");
  RunPlan plan = test::planFromYaml("event_torque", yaml);
  Simulation& s = *plan.simulation;
  stepTo(s, 400);
  const double weight = s.particles().mass(0) * kG;
  EXPECT_NEAR(s.protocol()->measurements()[0]->value(s), 0.3 * weight, 1e-3 * 0.3 * weight);
}

TEST(Events, APendingEventSurvivesACheckpointBitForBit) {
  // Fires at the end of step 100, where the checkpoint is taken: its action is pending in the saved state.
  const std::string yaml = fallCase(
      "measurements:\n  - {name: zc, type: centre_of_mass, component: z}\n"
      "events:\n  - {name: float, at: 0.01 s, actions: [{type: set_gravity, gravity: [0, 0, 20]}]}\n"
      "  - {name: again, when: \"zc > 0.4999\", repeat: true, check_every: 10, actions: [{type: set_gravity, gravity: [0, 0, -9.81]}]}\n");
  RunPlan straight = test::planFromYaml("event_restart", yaml);
  const std::string at400 = test::stateAfter(*straight.simulation, 400);
  RunPlan first = test::planFromYaml("event_restart", yaml);
  const std::string at100 = test::stateAfter(*first.simulation, 100);
  ASSERT_TRUE(first.simulation->protocol()->hasPending());
  RunPlan second = test::planFromYaml("event_restart", yaml);
  BinaryReader in(at100, "state");
  second.simulation->restoreState(in);
  EXPECT_TRUE(test::stateAfter(*second.simulation, 400) == at400);
  EXPECT_GT(straight.simulation->protocol()->events()[1].fired, 1) << "the repeating event should fire again";
}

TEST(Events, BadEventsAreNamed) {
  const auto message = [](const std::string& protocol, const std::string& walls = "") {
    return test::buildProblem("event_bad", fallCase(protocol, walls));
  };
  EXPECT_NE(message("events:\n  - {name: x, when: \"fill < 3\", actions: [{type: set_gravity, gravity: [0, 0, 0]}]}\n")
                .find("does not parse: Unexpected token \"fill\" found at position 0. (it may use t, step, particles)"),
            std::string::npos);
  EXPECT_NE(message("events:\n  - {name: x, at: 1 s, when: \"t > 1\", actions: [{type: set_gravity, gravity: [0, 0, 0]}]}\n")
                .find("an event needs either 'at' (a time) or 'when' (a condition)"),
            std::string::npos);
  EXPECT_NE(message("events:\n  - {name: x, at: 1 s, actions: [{type: disable_wall, wall: 3}]}\n")
                .find("there is no wall 3: the case has 0 walls (indices from 0)"),
            std::string::npos);
  EXPECT_NE(message("measurements:\n  - {name: t, type: kinetic_energy}\n").find("the name 't' is taken"),
            std::string::npos);
}

}  // namespace
}  // namespace dpm
