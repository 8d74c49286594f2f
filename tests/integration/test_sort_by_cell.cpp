// Sorting by cell changes where particles are stored, never what they do: a sorted and an unsorted run of a
// randomly inserted scene agree particle by particle (by id) to round-off, and sort_every_rebuilds: 0 keeps
// the order of insertion.
#include <gtest/gtest.h>

#include <unordered_map>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
std::string scene(int sortEvery) {
  return R"(simulation:
  end_time: 1
  time_step: 1e-6
  domain: {min: [0, 0, 0], max: [10 mm, 10 mm, 10 mm]}
  gravity: [0, 0, -9.81]
  outside_domain: warn
  sort_every_rebuilds: )" + std::to_string(sortEvery) + R"(
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}
    tangential: {type: linear_coulomb, stiffness: 714, friction: 0.5}
walls:
  - {type: plane, species: g, normal: [0, 0, 1], point: [0, 0, 0]}
particles:
  - {type: random_box, species: g, count: 600, radius: 0.3 mm, region: {min: [0, 0, 0], max: [10 mm, 10 mm, 10 mm]},
     random_velocity: 0.3}
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
)";
}

bool inInsertionOrder(const ParticleStore& p) {
  for (std::size_t i = 0; i < p.owned(); ++i)
    if (p.id[i] != p.id[0] + i) return false;
  return true;
}
}  // namespace

TEST(SortByCell, SortedAndUnsortedRunsAgreeParticleByParticle) {
  RunPlan sortedPlan = test::planFromYaml("sorted", scene(1));  // a sort at every rebuild
  RunPlan unsortedPlan = test::planFromYaml("unsorted", scene(0));
  Simulation& a = *sortedPlan.simulation;
  Simulation& b = *unsortedPlan.simulation;
  ASSERT_TRUE(inInsertionOrder(a.particles()));  // random_box inserts in random places, in id order
  for (int i = 0; i < 2000; ++i) a.step(), b.step();
  EXPECT_GT(a.listRebuilds(), 3u);
  EXPECT_FALSE(inInsertionOrder(a.particles())) << "the sorted run must have reordered its particles";
  EXPECT_TRUE(inInsertionOrder(b.particles())) << "sort_every_rebuilds: 0 keeps the order";
  std::unordered_map<std::uint64_t, std::size_t> where;
  for (std::size_t i = 0; i < b.particles().owned(); ++i) where[b.particles().id[i]] = i;
  ASSERT_EQ(a.particles().owned(), b.particles().owned());
  double worst = 0;
  for (std::size_t i = 0; i < a.particles().owned(); ++i) {
    const std::size_t j = where.at(a.particles().id[i]);
    worst = std::max(worst, (a.particles().position[i] - b.particles().position[j]).norm());
  }
  // Only the order of summing the contact forces differs: round-off, far below a micrometre in 2,000 steps.
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(a.kineticEnergy(), b.kineticEnergy(), 1e-9 * b.kineticEnergy());
}
