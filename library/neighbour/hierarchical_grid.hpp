#pragma once
// A hierarchical grid for polydisperse packings: particles go to the level whose cells just fit them
// (cell sizes doubling from the smallest particles to the largest), so that small particles are binned
// in small cells and a size ratio of 1:100 costs about what a monodisperse packing costs.
// Pairs within a level come from that level's linked cells; a pair across levels is found once, from the
// smaller particle, in the 27 cells around it on the coarser level.
#include <vector>

#include "neighbour/linked_cells.hpp"

namespace dpm {

class HierarchicalGrid {
 public:
  // `reach` is the largest surface separation at which particles interact (adhesion), 0 otherwise.
  void build(const std::vector<Vec3>& positions, const std::vector<double>& radii, double reach);

  template <class Visit>
  void forEachPair(Visit&& visit) const;

  std::size_t levelCount() const { return levels_.size(); }

 private:
  struct Level {
    double cellSize;
    std::vector<int> members;  // global indices
    std::vector<Vec3> positions;
    LinkedCells cells;
  };
  std::vector<Level> levels_;
};

template <class Visit>
void HierarchicalGrid::forEachPair(Visit&& visit) const {
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    const Level& level = levels_[l];
    level.cells.forEachPair([&](int a, int b) { visit(level.members[a], level.members[b]); });
    for (std::size_t m = l + 1; m < levels_.size(); ++m) {
      const Level& coarse = levels_[m];
      for (std::size_t k = 0; k < level.members.size(); ++k)
        coarse.cells.forEachNear(level.positions[k], [&](int b) { visit(level.members[k], coarse.members[b]); });
    }
  }
}

}  // namespace dpm
