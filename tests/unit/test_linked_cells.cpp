#include <gtest/gtest.h>

#include <random>
#include <set>

#include "neighbour/linked_cells.hpp"

using namespace dpm;

namespace {
std::set<std::pair<int, int>> closePairsBruteForce(const std::vector<Vec3>& x, double range) {
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(x.size()); ++j)
      if ((x[i] - x[j]).norm() < range) pairs.insert({i, j});
  return pairs;
}
}  // namespace

TEST(LinkedCells, FindsEveryClosePairExactlyOnce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x(2000);
  for (auto& p : x) p = Vec3(u(rng), 0.5 * u(rng), 2 * u(rng));
  const double range = 0.05;
  LinkedCells cells;
  cells.build(x, range);
  std::set<std::pair<int, int>> found;
  int visits = 0;
  cells.forEachPair([&](int i, int j) {
    ++visits;
    EXPECT_TRUE(found.insert({std::min(i, j), std::max(i, j)}).second) << "pair visited twice";
  });
  std::set<std::pair<int, int>> close;
  for (const auto& [i, j] : found)
    if ((x[i] - x[j]).norm() < range) close.insert({i, j});
  EXPECT_EQ(close, closePairsBruteForce(x, range));
  EXPECT_LT(visits, 2000 * 60);  // it is a neighbour search, not all pairs
}

TEST(LinkedCells, OneFarAwayParticleDoesNotExplodeTheGrid) {
  std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(1e3, 1e3, 1e3)};
  LinkedCells cells;
  cells.build(x, 2e-3);
  EXPECT_LE(cells.cellCount(), 8 * 3 + 27);
  int close = 0;
  cells.forEachPair([&](int i, int j) { close += (x[i] - x[j]).norm() < 2e-3; });
  EXPECT_EQ(close, 1);
}

#include "neighbour/hierarchical_grid.hpp"

TEST(HierarchicalGrid, FindsEveryTouchingPairOnceAtSizeRatio100) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 3000; ++i) {  // many small, a few large: radii 0.001 ... 0.1 (log-uniform)
    x.emplace_back(u(rng), u(rng), u(rng));
    r.push_back(0.001 * std::pow(100.0, u(rng) * u(rng) * u(rng)));
  }
  const double reach = 0.0005;
  HierarchicalGrid grid;
  grid.build(x, r, reach);
  EXPECT_GE(grid.levelCount(), 5u);
  std::set<std::pair<int, int>> found;
  long visits = 0;
  grid.forEachPair([&](int i, int j) {
    ++visits;
    EXPECT_TRUE(found.insert({std::min(i, j), std::max(i, j)}).second) << "pair visited twice";
  });
  std::set<std::pair<int, int>> touching, expected;
  for (const auto& [i, j] : found)
    if ((x[i] - x[j]).norm() < r[i] + r[j] + reach) touching.insert({i, j});
  for (int i = 0; i < 3000; ++i)
    for (int j = i + 1; j < 3000; ++j)
      if ((x[i] - x[j]).norm() < r[i] + r[j] + reach) expected.insert({i, j});
  EXPECT_EQ(touching, expected);
  // Linked cells sized by the largest particle would visit most of the 4.5 million pairs here.
  EXPECT_LT(visits, 3000L * 300);
}
