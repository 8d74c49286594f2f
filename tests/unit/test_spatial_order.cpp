// Sorting particles by cell: the order is a permutation that visits the cells in row-major order, and
// reordering the store moves every particle's data together.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "neighbour/spatial_order.hpp"
#include "particles/particle_store.hpp"

using namespace dpm;

namespace {
ParticleStore randomStore(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  ParticleStore p;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = p.addOwned(Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), 0.01 + 0.01 * u(rng),
                                     1000 + 1000 * u(rng), static_cast<int>(i % 3));
    p.angularVelocity[k] = Vec3(u(rng), u(rng), u(rng));
    p.force[k] = Vec3(u(rng), u(rng), u(rng));
  }
  return p;
}
}  // namespace

TEST(SpatialOrder, VisitsCellsInRowMajorOrderAndIsAPermutation) {
  std::mt19937_64 rng(7);
  const ParticleStore p = randomStore(5000, rng);
  const Box box{Vec3::Zero(), Vec3::Ones()};
  const double cell = 0.1;  // 10 x 10 x 10 cells, about 5 particles each
  const auto order = cellOrder(p.position.data(), p.owned(), box, cell);
  ASSERT_EQ(order.size(), p.owned());
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k) << "not a permutation";
  auto key = [&](std::uint32_t i) {
    const Vec3 c = (p.position[i] / cell).array().floor();
    return std::make_pair((c.z() * 10 + c.y()) * 10 + c.x(), i);  // within a cell: the current order
  };
  for (std::size_t k = 1; k < order.size(); ++k) ASSERT_LT(key(order[k - 1]), key(order[k])) << "at " << k;
}

TEST(SpatialOrder, OutsideTheDomainAndNotFiniteGoToBorderCells) {
  // Four particles: the cells are enlarged to about one per particle, 2 x 2 x 2 here.
  const std::vector<Vec3> x = {Vec3(2, 2, 2), Vec3(-1, -1, -1), Vec3(NAN, 0.7, 0.7), Vec3(0.3, 0.7, 0.3)};
  const auto order = cellOrder(x.data(), x.size(), Box{Vec3::Zero(), Vec3::Ones()}, 0.25);
  // cells: 7 (above: the last), 0 (below: the first), 6 (NaN counts as the low side), 2
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 3, 2, 0}));
}

TEST(SpatialOrder, PermutingTheStoreKeepsEachParticleWhole) {
  std::mt19937_64 rng(11);
  ParticleStore p = randomStore(3000, rng);
  p.addImage(5, Vec3(1, 0, 0));  // ghosts are dropped by a reorder
  const ParticleStore before = p;
  std::vector<std::uint32_t> order(p.owned());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::shuffle(order.begin(), order.end(), rng);
  p.permuteOwned(order);
  ASSERT_EQ(p.owned(), before.owned());
  EXPECT_EQ(p.size(), p.owned());
  for (std::size_t k = 0; k < p.owned(); ++k) {
    const std::size_t i = order[k];
    ASSERT_EQ(p.id[k], before.id[i]);
    EXPECT_EQ(p.position[k], before.position[i]);
    EXPECT_EQ(p.velocity[k], before.velocity[i]);
    EXPECT_EQ(p.angularVelocity[k], before.angularVelocity[i]);
    EXPECT_EQ(p.force[k], before.force[i]);
    EXPECT_EQ(p.radius[k], before.radius[i]);
    EXPECT_EQ(p.invMass[k], before.invMass[i]);
    EXPECT_EQ(p.invInertia[k], before.invInertia[i]);
    EXPECT_EQ(p.species[k], before.species[i]);
  }
  EXPECT_NE(p.id, std::vector<std::uint64_t>(before.id.begin(), before.id.begin() + 3000)) << "the order changed";
}
