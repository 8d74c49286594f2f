// Contacts across periodic faces in a polydisperse scene: the engine images a particle only as far as
// partners no larger than itself need, and takes each pair across a face from the larger particle's image.
// Checked against a brute-force minimum-image count over all pairs, step after step, with both searches.
#include <gtest/gtest.h>

#include <cmath>

#include "case_helpers.hpp"

using namespace dpm;

namespace {
// Three spheres of 1.5 mm among 300 of 0.2 mm in a periodic box of 8 mm (just above twice the contact
// distance of two large ones, so large spheres reach across faces and meet each other's images too).
std::string scene(const std::string& search) {
  return R"(simulation:
  end_time: 1
  time_step: 1e-6
  domain: {min: [0, 0, 0], max: [8 mm, 8 mm, 8 mm]}
  neighbour_search: )" + search + R"(
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 500, damping: 1e-4}
    tangential: {type: linear_coulomb, stiffness: 140, friction: 0.3}
particles:
  - {type: random_box, species: g, count: 3, radius: 1.5 mm, region: {min: [0, 0, 0], max: [8 mm, 8 mm, 8 mm]},
     random_velocity: 0.3}
  - {type: random_box, species: g, count: 300, radius: 0.2 mm, region: {min: [0, 0, 0], max: [8 mm, 8 mm, 8 mm]},
     random_velocity: 0.8}
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}
)";
}

// Touching pairs of owned particles under the minimum-image convention (unique: the box exceeds twice any
// contact distance).
std::size_t bruteForceContacts(const ParticleStore& p, const Vec3& size) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.owned(); ++i)
    for (std::size_t j = i + 1; j < p.owned(); ++j) {
      Vec3 d = p.position[j] - p.position[i];
      for (int a = 0; a < 3; ++a) d[a] -= size[a] * std::round(d[a] / size[a]);
      if (d.norm() < p.radius[i] + p.radius[j]) ++n;
    }
  return n;
}

void expectEveryContactOnce(const std::string& search) {
  RunPlan plan = test::planFromYaml("periodic_pairs_" + search, scene(search));
  Simulation& s = *plan.simulation;
  const Vec3 size = s.settings().domain.size();
  std::size_t seen = 0, crossing = 0;
  for (int step = 1; step <= 6000; ++step) {
    s.step();
    if (step % 20) continue;
    const std::size_t expected = bruteForceContacts(s.particles(), size);
    ASSERT_EQ(s.contactCount(), expected) << "at step " << step;
    seen += expected;
    // (pairs whose centres are more than half a box apart in direct coordinates cross a face)
    const auto& p = s.particles();
    for (std::size_t i = 0; i < p.owned(); ++i)
      for (std::size_t j = i + 1; j < p.owned(); ++j) {
        const Vec3 d = p.position[j] - p.position[i];
        if ((d.array().abs() > 0.5 * size.array()).any() && d.norm() > 0.5 * size.minCoeff()) {
          Vec3 m = d;
          for (int a = 0; a < 3; ++a) m[a] -= size[a] * std::round(m[a] / size[a]);
          if (m.norm() < p.radius[i] + p.radius[j]) ++crossing;
        }
      }
  }
  EXPECT_GT(seen, 500u) << "the scene must collide for the check to mean anything";
  EXPECT_GT(crossing, 20u) << "some of the contacts must be across a face";
}
}  // namespace

TEST(PeriodicPairs, EveryContactAcrossFacesOnceWithLinkedCells) { expectEveryContactOnce("linked_cells"); }
TEST(PeriodicPairs, EveryContactAcrossFacesOnceWithHierarchicalGrid) { expectEveryContactOnce("hierarchical_grid"); }
