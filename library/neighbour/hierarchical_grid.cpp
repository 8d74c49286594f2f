#include "neighbour/hierarchical_grid.hpp"

#include <algorithm>
#include <cmath>

namespace dpm {

void HierarchicalGrid::build(const std::vector<Vec3>& positions, const std::vector<double>& radii, double reach) {
  const std::size_t n = positions.size();
  double smallest = 0, largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    smallest = i ? std::min(smallest, radii[i]) : radii[i];
    largest = std::max(largest, radii[i]);
  }
  // Level l holds particles with 2 r + reach <= cellSize(l) = 2^l (2 r_min + reach), the last one all the rest.
  const double base = 2 * smallest + reach;
  std::size_t count = 1;
  while (base * std::pow(2.0, static_cast<double>(count - 1)) < 2 * largest + reach) ++count;
  levels_.assign(count, Level{});
  for (std::size_t l = 0; l < count; ++l) levels_[l].cellSize = base * std::pow(2.0, static_cast<double>(l));
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t l = 0;
    while (l + 1 < count && levels_[l].cellSize < 2 * radii[i] + reach) ++l;
    levels_[l].members.push_back(static_cast<int>(i));
    levels_[l].positions.push_back(positions[i]);
  }
  for (auto& level : levels_) level.cells.build(level.positions, level.cellSize);
}

}  // namespace dpm
