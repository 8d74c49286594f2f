// End-to-end checks of the engine against exact results: conservation laws and a binary collision.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
Vec3 momentum(const Simulation& s) {
  Vec3 m = Vec3::Zero();
  for (std::size_t i = 0; i < s.particles().owned(); ++i) m += s.particles().mass(i) * s.particles().velocity[i];
  return m;
}

const std::string kPeriodicGas = R"(simulation:
  end_time: 1
  time_step: 2e-6
  domain: {min: [0, 0, 0], max: [8 mm, 8 mm, 8 mm]}
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 2500, damping: DAMPING}
    tangential: {type: linear_coulomb, stiffness: 714.3, friction: 0.5}
particles:
  - {type: random_box, species: g, count: 150, radius: {type: uniform, min: 0.3 mm, max: 0.6 mm},
     region: {min: [0, 0, 0], max: [8 mm, 8 mm, 8 mm]}, random_velocity: 0.5}
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}
)";
}  // namespace

TEST(EnginePhysics, PeriodicGasConservesMomentumAcrossBoundaries) {
  std::string text = kPeriodicGas;
  text.replace(text.find("DAMPING"), 7, "5e-3");
  RunPlan plan = test::planFromYaml("momentum", text);
  Simulation& s = *plan.simulation;
  const Vec3 before = momentum(s);
  const double energyBefore = s.kineticEnergy();
  double scale = 0;  // sum of |m v|: the size of the momenta that must cancel
  for (std::size_t i = 0; i < s.particles().owned(); ++i)
    scale += s.particles().mass(i) * s.particles().velocity[i].norm();
  for (int i = 0; i < 5000; ++i) s.step();
  EXPECT_LT(s.kineticEnergy(), 0.95 * energyBefore) << "the gas must have collided (and lost energy)";
  // Every contact force has its reaction, also across periodic faces: momentum stays at round-off.
  EXPECT_LT((momentum(s) - before).norm(), 1e-12 * scale);
}

TEST(EnginePhysics, ElasticFrictionlessGasConservesEnergy) {
  std::string text = kPeriodicGas;
  text.replace(text.find("DAMPING"), 7, "0");
  text.replace(text.find("    tangential"), text.find("particles:") - text.find("    tangential"), "");
  RunPlan plan = test::planFromYaml("energy", text);
  Simulation& s = *plan.simulation;
  const double before = s.kineticEnergy();
  long collisionsSeen = 0;
  for (int i = 0; i < 5000; ++i) {
    s.step();
    collisionsSeen += static_cast<long>(s.contactCount());
  }
  ASSERT_GT(collisionsSeen, 0);
  // Velocity Verlet is symplectic: away from contacts the energy returns to its value to O(dt^2).
  // At dt = 2e-6 s (t_c/25 for the lightest pair) 1% bounds the error, stored spring energy included.
  EXPECT_NEAR(s.kineticEnergy() / before, 1.0, 0.01);
}

TEST(EnginePhysics, BinaryCollisionRestitutionMatchesTheLinearSpringDashpot) {
  // Analytic: e = exp(-eta t_c), eta = gn / (2 m_red), t_c = pi / sqrt(kn/m_red - eta^2).
  const std::string text = R"(simulation:
  end_time: 2 ms
  time_step: 5e-8
  domain: {min: [-5 mm, -5 mm, -5 mm], max: [5 mm, 5 mm, 5 mm]}
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5.73e-3}
particles:
  - {type: particle, species: g, radius: 0.5 mm, position: [-0.6 mm, 0, 0], velocity: [0.1, 0, 0]}
  - {type: particle, species: g, radius: 0.5 mm, position: [0.6 mm, 0, 0], velocity: [-0.1, 0, 0]}
)";
  RunPlan plan = test::planFromYaml("restitution", text);
  Simulation& s = *plan.simulation;
  while (s.time() < 2e-3) s.step();
  const double m = s.particles().mass(0), mred = m / 2;
  const double eta = 5.73e-3 / (2 * mred);
  const double tc = std::numbers::pi / std::sqrt(2500 / mred - eta * eta);
  const double expected = std::exp(-eta * tc);
  const double measured = (s.particles().velocity[1].x() - s.particles().velocity[0].x()) / 0.2;
  EXPECT_NEAR(expected, 0.80, 0.005);  // BENCH.md's stated material
  // At dt = t_c/1000 the discretisation error in e is below 1e-3 (it is about 1% at t_c/50).
  EXPECT_NEAR(measured, expected, 1e-3);
}

TEST(EnginePhysics, HierarchicalGridAndLinkedCellsGiveTheSameForces) {
  // A bidisperse periodic packing (size ratio 5) compressed enough to have many contacts.
  auto text = [](const std::string& search) {
    return "simulation: {end_time: 1, time_step: 1e-6, neighbour_search: " + search +
           ", domain: {min: [0, 0, 0], max: [6 mm, 6 mm, 6 mm]}}\n"
           "species: [{name: g, density: 2500}]\n"
           "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000}, "
           "tangential: {type: linear_coulomb, stiffness: 300, friction: 0.5}}]\n"
           "particles:\n"
           "  - {type: random_box, species: g, count: 8, radius: 1 mm, region: {min: [0, 0, 0], max: [6 mm, 6 mm, 6 mm]}}\n"
           "  - {type: random_box, species: g, count: 600, radius: 0.2 mm, random_velocity: 0.5, "
           "region: {min: [0, 0, 0], max: [6 mm, 6 mm, 6 mm]}}\n"
           "boundaries: [{type: periodic, axis: x}, {type: periodic, axis: y}, {type: periodic, axis: z}]\n";
  };
  RunPlan cells = test::planFromYaml("search_cells", text("linked_cells"));
  RunPlan grid = test::planFromYaml("search_grid", text("hierarchical_grid"));
  for (int i = 0; i < 2000; ++i) {
    cells.simulation->step();
    grid.simulation->step();
  }
  ASSERT_GT(cells.simulation->contactCount(), 5u) << "the test must exercise contacts";
  EXPECT_EQ(cells.simulation->contactCount(), grid.simulation->contactCount());
  const auto& a = cells.simulation->particles();
  const auto& b = grid.simulation->particles();
  for (std::size_t i = 0; i < a.owned(); ++i)  // the same sums in another order: round-off only
    ASSERT_LT((a.position[i] - b.position[i]).norm(), 1e-12) << "particle " << a.id[i];
}

// A state that overflows stops the run at once, naming the particle and the step: a sphere thrown at 1.5e308 m/s
// with a 10 s step is at infinity after one drift (10 x 1.5e308 > DBL_MAX = 1.8e308).
TEST(EnginePhysics, ANonFiniteStateStopsTheRunNamingTheParticle) {
  RunPlan plan = test::planFromYaml("overflow",
                                    "simulation: {end_time: 100, time_step: 10, domain: {min: [-1, -1, -1], max: [1, 1, 1]}}\n"
                                    "species: [{name: g, density: 2500}]\n"
                                    "contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000}}]\n"
                                    "particles: [{type: particle, species: g, radius: 0.001, position: [0, 0, 0], "
                                    "velocity: [1.5e308, 0, 0]}]\n");
  try {
    plan.simulation->step();
    FAIL() << "the step went on with a particle at infinity";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 0 has a non-finite state"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(step 1)"), std::string::npos) << e.what();
  }
}
